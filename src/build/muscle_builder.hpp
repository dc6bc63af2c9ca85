// Builds an FE muscle from geometry and architecture data: Gmsh tetrahedra for the passive tissue
// (*MAT_OGDEN_RUBBER), fibre chains of trusses sharing their nodes for the active part (*MAT_156
// with the paper's Hill curves), named node sets at origin and insertion. The result is written
// as plain keyword cards (a deck LS-DYNA could also run).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "build/fibres.hpp"
#include "build/gmsh_mesher.hpp"
#include "build/hill_curve_tables.hpp"
#include "build/tet_mesh.hpp"
#include "material/hill_curves.hpp"

namespace myodyn::build {

// How the passive set is written: *MAT_OGDEN_RUBBER with its (mu, alpha) pairs, or
// *MAT_SIMPLIFIED_RUBBER/FOAM (*MAT_181) with the Ogden set's incompressible uniaxial response
// P(lambda) = sum mu_j (lambda^(alpha_j - 1) - lambda^(-alpha_j/2 - 1)) as its force-deflection
// curve (SGL = SW = ST = 1, so force = nominal stress, deflection = lambda - 1) on lambda in
// [0.5, 2] (201 points, spaced quadratically in ln lambda about 1 so that the curve's slope at 1
// is the Ogden one to ~1e-6), KM = the Ogden bulk modulus from PR, MU = 0 (no damping, as the
// Ogden card). Same small-strain stiffness; between samples the curve is linear (within 1 % of
// the Ogden stress for alpha <= 21.4 on [0.6, 1.6]); beyond [0.5, 2] MAT_181 extends it linearly.
enum class PassiveLaw { ogden, mat181 };

// Passive tissue: one-term (or more) Ogden set; default = the muscle set of the VIVA+ open human
// body model (Zhai et al. 2019 fit, strain rate 1e-2/s: mu = 8e-7 GPa, alpha = 8), mm-ms-kg-GPa.
struct PassiveTissue {
    real_t density = 1.056e-6;  // kg/mm^3 (1056 kg/m^3, Table 1)
    real_t poisson = 0.49;      // PR of *MAT_OGDEN_RUBBER (VIVA+ muscle)
    std::vector<real_t> mu{8.0e-7};
    std::vector<real_t> alpha{8.0};
    int tet_elform = 10;        // *SECTION_SOLID ELFORM (10, or 13 for nodal-pressure tets)
    std::string source = "VIVA+ muscle Ogden set";  // written into the material title
    PassiveLaw law = PassiveLaw::ogden;
};

// Named passive sets (docs/studies/biceps.md, "Passive tissue"):
//   viva    - VIVA+ open HBM muscle (Zhai et al. 2019, uniaxial tension fit at 1e-2/s):
//             MU1 = 8e-7 GPa, ALPHA1 = 8, PR 0.49 (G0 = 3.2 kPa);
//   bosboom - Bosboom et al. 2001, J Biomech 34:1365, rat tibialis anterior under in-vivo
//             transverse compression: shear modulus 15.6 kPa, alpha 21.4, i.e. LS-DYNA
//             MU1 = 2 mu / alpha = 1.458e-6 GPa, ALPHA1 = 21.4, PR 0.49 (G0 = 15.6 kPa).
// Throws std::runtime_error naming the valid sets for any other name.
PassiveTissue passive_tissue_preset(std::string_view name);

// Tendons of the fusiform shape (FusiformShape::tendon_origin/_insertion), *MAT_ELASTIC tets.
// Young's modulus 1.2 GPa: human tibialis anterior tendon in vivo at maximal isometric load
// (Maganaris & Paul 1999, J Physiol 521:307; 1.16 GPa for the gastrocnemius tendon, Maganaris &
// Paul 2002, J Biomech 35:1639). Isotropic: only the axial modulus is measured; real tendon is
// far softer across its fibres, which a tendon loaded along its axis hardly feels. Density
// 1120 kg/m^3, a usual value for tendon (later studies citing Ker 1981, J Exp Biol 93:283, quote
// 1120 or 1220 kg/m^3; the tendons' mass hardly matters here). The tendon's cross-section is the
// end disc (tendon_radius_for_force gives a sensible one).
struct TendonTissue {
    real_t density = 1.12e-6;  // kg/mm^3
    real_t young = 1.2;        // GPa
    real_t poisson = 0.4;      // isotropic approximation (see above)
    std::string source = "Maganaris & Paul 1999 in-vivo tendon modulus";  // written into the material title
};

// Tendon stress at the muscle's peak isometric force: 25 MPa, the human tibialis anterior
// tendon at maximal isometric load in vivo (Maganaris & Paul 1999: 530 N, 25 MPa, 2.5 % strain).
inline constexpr real_t k_tendon_stress_at_peak_force = 0.025;  // GPa

// Radius of a circular tendon that carries `peak_force` (kN) at k_tendon_stress_at_peak_force:
// sqrt(F0 / (pi sigma_T)), mm (e.g. 2.82 mm for the biceps long head's 624 N).
real_t tendon_radius_for_force(real_t peak_force);

// The fusiform shape from its whole origin-to-insertion length (belly plus tendons): the belly is
// what the tendons leave, length - tendon_origin - tendon_insertion. Throws std::runtime_error
// naming the numbers for a negative tendon length or tendons as long as the muscle or longer.
FusiformShape fusiform_with_tendons(real_t length, real_t max_radius, real_t end_radius, real_t tendon_origin,
                                    real_t tendon_insertion);

// Active part, *MAT_156 (units: GPa, ms).
struct ActiveFibres {
    real_t sigma0 = 6.24e-4;           // PIS, GPa: 62.4 N/cm^2, mean specific tension of Table 1
    real_t max_strain_rate = 0.01;     // SRM, 1/ms: V0 = 10 optimal fibre lengths per second
    real_t ssm = 0.375;                // passive strain at PIS (VIVA+ / Oesth et al. 2017)
    real_t cer = 6.0;                  // exponential rise of the passive law (VIVA+)
    real_t dmp = 0.0;                  // damping constant, GPa ms
    real_t density = 1.0e-9;           // RO: fibres carry no mass of their own (the tets do)
    // Activation, first that applies: excitation_curve (u(t) through first-order dynamics),
    // activation_curve (a(t) itself), the constant `activation`.
    real_t activation = 0.0;           // constant a in [0, 1]
    std::vector<std::pair<real_t, real_t>> activation_curve;  // (time, a) points, optional
    // (time, u) points, optional: da/dt = (u - a)/tau, tau = tau_act when u >= a else tau_deact,
    // from a(0) = 0 (Winters 1995; ActivationModel::first_order without the neural stage). Written
    // as a *DEFINE_FUNCTION with persistent locals called by the ALM *DEFINE_CURVE_FUNCTION,
    // forward Euler at the solver's step, as the MAT_156 benchmark decks do (docs/materials/mat156.md).
    std::vector<std::pair<real_t, real_t>> excitation_curve;
    real_t tau_act = 10.0, tau_deact = 40.0;  // ms (OpenSim's base activation model)
    material::hill::HillShape shape;
};

struct MuscleSpec {
    std::string name = "muscle";
    FusiformShape fusiform;            // used when surface is empty
    std::vector<Point> surface_vertices;  // closed triangulated surface (optional)
    std::vector<std::array<index_t, 3>> surface_triangles;
    Point origin{0, 0, 0}, insertion{0, 0, 0};  // line of action (fusiform: set by the builder)
    real_t element_size = 5.0;         // mm; 5 mm as the paper (after Burkhart et al.)
    FibreOptions fibres;
    real_t peak_force = 0;             // kN: the muscle's peak isometric force
    PassiveTissue passive;
    ActiveFibres active;
    TendonTissue tendon;               // used when fusiform.has_tendons()
};

struct BuiltMuscle {
    TetMesh mesh;
    std::vector<Fibre> fibres;
    MuscleEnds ends;
    real_t fibre_area = 0;            // mm^2 per fibre: peak_force / (n_fibres sigma0 cos(pennation))
    MeshQuality quality;
    real_t fibre_volume = 0;          // sum of truss lengths x area
    std::size_t n_trusses = 0;
    // Tendons (fusiform shape with tendons; zero without): tets and volume of each.
    std::size_t n_tendon_tets[2] = {0, 0};  // origin, insertion
    real_t tendon_volume[2] = {0, 0};       // mm^3
    std::vector<index_t> junctions[2];      // nodes on the origin / insertion muscle-tendon junction disc
};

// Meshes and traces. Throws std::runtime_error with a clear message for bad input (zero force,
// origin = insertion, impossible shape, negative tendon length, open surface).
//
// Tendons: the fibres run along the belly only, from the origin junction disc to the insertion
// one; their end nodes are nodes of the tendon tets (one conforming mesh), so the fibres' force
// reaches the origin and insertion node sets through the tendons, in series with them as in the
// muscle-tendon unit (docs/studies/muscle_builder.md, "Tendons").
BuiltMuscle build_muscle(MuscleSpec& spec);

// Id ranges used in the written cards, so that several muscles can share one deck.
struct IdBase {
    id_t node = 0, element = 0, part = 0, section = 0, material = 0, curve = 0, set = 0;
};

// Keyword cards of the muscle (no *KEYWORD/*END): *NODE, *PART x2, *SECTION_SOLID/_BEAM,
// *MAT_OGDEN_RUBBER, *MAT_156 + curves, *ELEMENT_SOLID, *ELEMENT_BEAM, *SET_NODE_LIST_TITLE for
// origin (set base+1) and insertion (base+2); with tendons also part, section and *MAT_ELASTIC
// base + 3 for both tendons. Ids are base + 1, 2, ...; curve ids base.curve + 1, 2
// (SVS, SVR), + 3 (activation curve) or + 3..6 (excitation, filter function, filter, clamp),
// + 7 (the *MAT_181 force-deflection curve).
std::string muscle_keywords(const MuscleSpec& spec, const BuiltMuscle& built, const IdBase& base);

// A human-readable quality report (element count, quality range, fibre count, volume fraction).
std::string muscle_report(const MuscleSpec& spec, const BuiltMuscle& built);

}  // namespace myodyn::build
