// 8-node hexahedra (LS-DYNA *SECTION_SOLID ELFORM 1 and 2), large deformation, and the degenerate
// pentahedron N1 N2 N3 N4 N5 N5 N6 N6 (handled by the same formulations, as LS-DYNA does: the two
// corners of a collapsed node are two corner slots of one node, the gather sums them).
//
// ELFORM 1: one-point, uniform strain (D.P. Flanagan, T. Belytschko, "A uniform strain hexahedron
// and quadrilateral with orthogonal hourglass control", IJNME 17 (1981) 679-706,
// doi:10.1002/nme.1620170504): the mean gradient b_a = (1/V) int dN_a/dx dV = (dV/dx_a) / V,
// exact volume, one stress per element, hourglass resistance (*HOURGLASS IHQ):
//   1  viscous with the base vectors Gamma (LS-DYNA "standard"; not orthogonal to linear fields of
//      distorted elements: fails the patch test there, as in LS-DYNA);
//   2, 3  Flanagan-Belytschko viscous with gamma = Gamma - (Gamma . x_i) b_i (orthogonal);
//   4, 5  Flanagan-Belytschko stiffness with gamma.
//   LS-DYNA 3 and 5 add "exact volume integration" to 2 and 4; myodyn always integrates the
//   volume exactly (FB), so 2 = 3 and 4 = 5 here (docs/elements.md: where this differs).
//   Viscous: Q_alpha = a_h qdot_alpha, a_h = QM rho c V^(2/3) / 4, qdot_alpha = sum_a v_a g_alpha,a;
//   stiffness: Q_alpha += k dq_alpha, k = (7/216) QM G V sum_a |b_a|^2 (QM = 1 gives the
//   deviatoric hourglass stiffness of a fully integrated cube, see docs/elements.md);
//   nodal force f_a += sum_alpha Q_alpha g_alpha,a; hourglass work reported separately (per range,
//   and per element in HexArrays::hourglass_energy: the same increments, so the elements add up to
//   the range's work to round-off).
// ELFORM 2: selectively reduced, 2x2x2 Gauss points for the deviatoric part, mean dilatation
// (B-bar / F-bar with J = V / V0) for the volumetric part (T.J.R. Hughes, "Generalization of
// selective integration procedures to anisotropic and nonlinear media", IJNME 15 (1980)
// 1413-1418, doi:10.1002/nme.1620150910; J.C. Simo, R.L. Taylor, K.S. Pister, CMAME 51 (1985)
// 177-208, doi:10.1016/0045-7825(85)90033-7 for the finite-strain F-bar form).
//
// Both come in two material families, as the tets do:
//   hypoelastic (*MAT_ELASTIC): rate form on the mid-step geometry x(n+1/2), Hughes-Winget
//     rotation of the stress (tet4.hpp); forces on x(n+1);
//   total-Lagrangian hyperelastic (Ogden, 077_H, 027, 181): F from the reference gradients
//     (ELFORM 1: F = sum_a x_a (x) b0_a at the centre), forces f_a = V0 P b0_a, exactly the
//     derivative of V0 W(F) (energy-consistent); TL stiffness hourglass is total,
//     Q = k sum_a x_a g0_a with reference gamma0, hence conservative and objective.
// Bulk viscosity as the tet (q = rho l (Q1 l e^2 - Q2 c e), e = tr D < 0, l = V^(1/3)).
// Stable step dt = L / (Q + sqrt(Q^2 + c^2)), L = V / A_max (largest face), Q = Q2 c + Q1 L |e|.
#pragma once

#include <span>
#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"
#include "element/kernel.hpp"
#include "material/elastic.hpp"

namespace myodyn::element {

// *HOURGLASS IHQ / QM of a part (0 resolved by the caller to the *CONTROL_HOURGLASS default).
struct HourglassControl {
    int ihq = 1;      // 1..5 (6+ are not supported: the reader rejects them)
    real_t qm = 0.1;  // hourglass coefficient
    bool stiffness() const { return ihq == 4 || ihq == 5; }
    bool orthogonal() const { return ihq != 1; }
};

// Element results; RangeResult::hourglass_work carries the work of the hourglass forces
// (viscous + stiffness), which the solver adds to Energies::hourglass.
using HexRangeResult = RangeResult;

// Arrays the hex kernels need beyond the common BlockState ones (stress, bulk_q, reference,
// history). Pointers into State-owned storage; unused ones may be nullptr.
struct HexArrays {
    const real_t* x0 = nullptr;         // (n_nodes x 3) reference coordinates (TL kernels)
    real_t* hourglass_force = nullptr;  // (n_elements x 4 x 3) hypoelastic IHQ 4/5: Q_alpha,i, zero at t = 0
    real_t* point_stress = nullptr;     // ELFORM 2: (n_elements x 8 x 6) Cauchy stress per Gauss point
    real_t* hourglass_energy = nullptr; // ELFORM 1: (n_elements) hourglass work since t = 0; the kernels add each
                                        // element's share of RangeResult::hourglass_work (nullptr: not kept)
};

// Exact reference volume of each hex (n_elements); throws InputError naming element and part for
// V <= 0 or a non-positive Jacobian at a Gauss point (inverted or badly distorted element).
std::vector<real_t> hex8_reference_volumes(const Model& model, const ElementBlock& block);

// Exact volume and the smallest Jacobian determinant over the 8 Gauss points of one hex from its
// corner positions (the input-mesh check: both must be positive).
void hex8_shape(const real_t X[8][3], real_t& volume, real_t& det_min);

// Total-Lagrangian ELFORM 1 set-up cache (n_elements x k_hex_cache): per element the reference
// volume derivatives G0_k = dV0/dc0_k (6 x 3, k = 1..6, in the polynomial basis of the trilinear
// map: B0_a = 1/8 sum_k s_ka G0_k) and the hourglass coefficients h_alpha = c0_(4+alpha) (4 x 3:
// gamma0_alpha,a = Gamma_alpha,a - 8 h_alpha . B0_a / V0). The solver keeps it in BlockState::grad0;
// hex8_hyperelastic_forces uses it when its size fits and otherwise computes the same values from
// arrays.x0 (bit-identical results either way).
inline constexpr std::size_t k_hex_cache = 30;
std::vector<real_t> hex8_reference_cache(const Model& model, const ElementBlock& block);

// Lumped mass rho V / 8 added to each corner node (a collapsed node gets both corners' share).
void hex8_add_lumped_mass(const ElementBlock& block, std::span<const real_t> ref_volume, real_t density,
                          std::span<real_t> node_mass);

// Characteristic length V / A_max of one hex from its corner positions.
real_t hex8_characteristic_length(const real_t p[8][3]);

// ELFORM 1, hypoelastic. Writes corner_force (n_elements x 8 x 3 for the block) and elem_dt for
// elements [e0, e1); bs.stress, bs.bulk_q, arrays.hourglass_force (IHQ 4/5) and
// arrays.hourglass_energy (when given) are updated.
HexRangeResult hex8_elastic_forces(const ElementBlock& block, const material::ElasticSolid& mat,
                                   const HourglassControl& hg, BlockState& bs, const HexArrays& arrays,
                                   const StepInput& in, index_t e0, index_t e1, real_t* corner_force,
                                   real_t* elem_dt);

// ELFORM 1, total Lagrangian, `Law` as in tet4_hyper.hpp (plus its `shear` modulus for IHQ 4/5).
// Needs arrays.x0 (or bs.grad0 = hex8_reference_cache); bs.history holds (n_elements x law.history_size()).
template <class Law>
HexRangeResult hex8_hyperelastic_forces(const ElementBlock& block, const Law& law, const HourglassControl& hg,
                                        BlockState& bs, const HexArrays& arrays, const StepInput& in, index_t e0,
                                        index_t e1, real_t* corner_force, real_t* elem_dt);

// ELFORM 2, hypoelastic (no hourglass). arrays.point_stress (n x 8 x 6) is the stress history;
// bs.stress receives its volume average (for output).
RangeResult hex8sri_elastic_forces(const ElementBlock& block, const material::ElasticSolid& mat, BlockState& bs,
                                   const HexArrays& arrays, const StepInput& in, index_t e0, index_t e1,
                                   real_t* corner_force, real_t* elem_dt);

// ELFORM 2, total Lagrangian with F-bar (J-bar = V / V0). Needs arrays.x0 and arrays.point_stress;
// bs.history holds (n_elements x 8 x law.history_size()).
template <class Law>
RangeResult hex8sri_hyperelastic_forces(const ElementBlock& block, const Law& law, BlockState& bs,
                                        const HexArrays& arrays, const StepInput& in, index_t e0, index_t e1,
                                        real_t* corner_force, real_t* elem_dt);

}  // namespace myodyn::element
