// *MAT_OGDEN_RUBBER / *MAT_077_O: Ogden hyperelasticity with a deviatoric-volumetric split and
// optional Prony viscoelasticity, for total-Lagrangian solids (tet4, hex8).
//
// Sources:
//   R.W. Ogden, "Large deformation isotropic elasticity - on the correlation of theory and
//     experiment for incompressible rubberlike solids", Proc. R. Soc. Lond. A 326 (1972) 565-584,
//     doi:10.1098/rspa.1972.0026 (the stretch-based energy);
//   LS-DYNA Keyword User's Manual Vol. II, *MAT_OGDEN_RUBBER (card layout; the energy below is the
//     manual's as recalled: not available in our corpora, see docs/materials/ogden.md);
//   J.C. Simo, R.L. Taylor, "Quasi-incompressible finite elasticity in principal stretches",
//     CMAME 85 (1991) 273-310, doi:10.1016/0045-7825(91)90100-K (modified stretches, principal
//     Kirchhoff stress).
//
// Energy per reference volume (LS-DYNA convention, mu_i in stress units):
//   W = sum_i (mu_i / alpha_i) (lb_1^alpha_i + lb_2^alpha_i + lb_3^alpha_i - 3) + K (J - 1 - ln J)
//   lb_k = J^(-1/3) lambda_k   (modified principal stretches), J = det F
// Small-strain shear modulus G = 1/2 sum mu_i alpha_i; bulk modulus K = 2G(1+PR)/(3(1-2PR)).
// Cauchy stress in the principal frame n_k of b = F F^T:
//   sigma_k = J^-1 sum_i mu_i (lb_k^alpha_i - 1/3 sum_m lb_m^alpha_i) + K (J - 1) / J
// evaluated from log1p/expm1 of the eigenvalues of b - I, so small strains lose no digits.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "material/hyperelastic_common.hpp"
#include "material/lanes.hpp"
#include "material/viscoelastic.hpp"

namespace myodyn::material {

inline constexpr int k_max_ogden_terms = 8;

// Deck fields of *MAT_OGDEN_RUBBER (10-wide fields; cards per LS-DYNA R13+ and ansys/pydyna).
//
// | card | field  | unit    | valid range              | default | meaning                                  |
// |------|--------|---------|--------------------------|---------|------------------------------------------|
// | 1    | MID    | -       | id                       | -       | material id                              |
// | 1    | RO     | mass/L^3| > 0                      | -       | reference density                        |
// | 1    | PR     | -       | 0 <= |PR| < 0.5          | 0       | Poisson's ratio -> K; PR < 0: |PR| and card 2 read |
// | 1    | N      | -       | 0, or 1..8 (fit)         | 0       | 0: MUi/ALPHAi given; >0: fit order to LCID1 (-1 thermal: not supported) |
// | 1    | NV     | -       | ignored                  | 6       | Prony terms fitted to LCID2 (fit not supported) |
// | 1    | G      | stress  | 0                        | 0       | frictional damping modulus (not supported) |
// | 1    | SIGF   | stress  | 0                        | 0       | frictional damping limit stress (not supported) |
// | 1    | REF    | -       | 0                        | 0       | 1: *INITIAL_FOAM_REFERENCE_GEOMETRY (not supported) |
// | 2    | TBHYS LCBI LCPL WBI WPL D1 D2 D3 | - | 0 | 0 | only if PR < 0; none supported (all must be 0) |
// | 3a   | SGL    | length  | > 0 (N > 0)              | -       | specimen gauge length                    |
// | 3a   | SW     | length  | > 0 (N > 0)              | -       | specimen width                           |
// | 3a   | ST     | length  | > 0 (N > 0)              | -       | specimen thickness                       |
// | 3a   | LCID1  | -       | curve id (N > 0)         | -       | force vs change of gauge length          |
// | 3a   | DATA   | -       | 1, 2, 3                  | 1       | 1 uniaxial, 2 equibiaxial, 3 pure shear  |
// | 3a   | LCID2  | -       | 0                        | 0       | relaxation curve for a Prony fit (not supported) |
// | 3a   | BSTART TRAMP | -  | ignored                  | 0       | Prony-fit controls                       |
// | 3b.1 | MU1..MU8      | stress | see validate()   | 0       | Ogden moduli (terms with MUi = 0 are skipped) |
// | 3b.2 | ALPHA1..ALPHA8| -      | != 0 where MUi != 0 | 0     | Ogden exponents                          |
// | 4..  | GI BETAI (VFLAG) | see PronyParameters |     |         | Prony series, one line per term          |
// Validity of the pairs: sum MUi*ALPHAi > 0 (positive small-strain shear modulus).
struct OgdenParameters {
    real_t ro = 0;
    real_t pr = 0;
    int n = 0;
    int nv = 6;
    real_t g = 0, sigf = 0, ref = 0;
    real_t tbhys = 0, lcbi = 0, lcpl = 0, wbi = 0, wpl = 0, d1 = 0, d2 = 0, d3 = 0;
    real_t sgl = 0, sw = 0, st = 0;
    id_t lcid1 = 0;
    int data = 1;
    id_t lcid2 = 0;
    real_t bstart = 0, tramp = 0;
    real_t mu[k_max_ogden_terms] = {};
    real_t alpha[k_max_ogden_terms] = {};
    PronyParameters prony;

    // nullopt when the card set can be compiled (for N > 0 after fit_ogden filled MU/ALPHA, or
    // before it: the fit inputs are checked then).
    Validation validate() const;
};

// Stage 1 of the general path (ogden_lanes.hpp, ogden_spectrum): the spectrum of b - I, for one
// point or two lanes.
template <class T>
struct OgdenSpectrum {
    T d[6];     // deviator of b - I (Voigt)
    T t[3];     // its eigenvalues / rs: roots of t^3 - 3t - 2 cos3
    T rs;       // sqrt(J2(d) / 3)
    T beta[3];  // eigenvalues of b - I
    T j, jm1;   // J and J - 1
    lanes::mask_t<T> regular;
};

struct Ogden {
    int n_terms = 0;                        // active (mu, alpha) pairs
    real_t mu[k_max_ogden_terms] = {};      // stress
    real_t alpha[k_max_ogden_terms] = {};   // -
    real_t shear = 0;                       // small-strain shear modulus G = 1/2 sum mu alpha
    real_t bulk = 0;                        // K from G and |PR|
    real_t density = 0;                     // RO
    Prony prony;
    // Set by from(): m_i = alpha_i / 2 where alpha_i is an even integer with 1 <= |m_i| <= 8, else 0;
    // all_even when every term has one (the eigen-free path of ogden.cpp).
    int even_m[k_max_ogden_terms] = {};
    bool all_even = false;

    // Precondition: p.validate() is nullopt and, for N > 0, MU/ALPHA hold the fitted pairs.
    static Ogden from(const OgdenParameters& p);

    // Reals of history per material point (0 without Prony terms); zero-initialised.
    index_t history_size() const { return prony.history_size(); }

    // See hyperelastic_common.hpp for the calling convention.
    PointResult evaluate(const real_t F[9], real_t dt, const real_t* hist_n, real_t* hist_np1,
                         real_t sigma[6]) const;

    // evaluate in two halves, for kernels that run the first over a batch of elements before the
    // second (element/tet4_hyper.cpp): the kinematics and the closed-form spectrum of consecutive
    // elements are independent latency chains (divisions, square roots) that overlap when they
    // follow each other, not when each is buried in a whole element. finish(F, prepare(F)) is
    // evaluate(F), bit for bit.
    struct Prepared {
        Kinematics kin;
        OgdenSpectrum<real_t> sp;  // general path: the spectrum of b - I, valid when separated
        bool separated = false;    // sp.regular: the projectors are usable
    };
    void prepare(const real_t F[9], Prepared& p) const;
    // prepare of n elements, the spectra two at a time (two lanes): the same results.
    void prepare_batch(const real_t (*F)[9], Prepared* p, int n) const;
    PointResult finish(const real_t F[9], const Prepared& pre, real_t dt, const real_t* hist_n, real_t* hist_np1,
                       real_t sigma[6]) const;

    // Elastic strain energy per reference volume at F (Prony terms excluded).
    real_t strain_energy(const real_t F[9]) const;

    // K + 4/3 (G + sum GI): the P-wave modulus at F = I (instantaneous).
    real_t small_strain_wave_modulus() const { return bulk + 4.0 / 3.0 * (shear + prony.instantaneous_shear()); }
};

// ---- N > 0: least-squares fit of (mu_i, alpha_i) to test data (*MAT_077_O card 3a) ----

enum class OgdenTest { uniaxial = 1, equibiaxial = 2, pure_shear = 3 };

// Incompressible nominal (first Piola-Kirchhoff) stress of the test at stretch lambda.
real_t ogden_nominal_stress(std::span<const real_t> mu, std::span<const real_t> alpha, OgdenTest test,
                            real_t lambda);

struct OgdenFit {
    std::vector<real_t> mu, alpha;  // n_terms each
    real_t rms_error = 0;           // RMS of nominal-stress residuals (stress units)
    real_t rms_data = 0;            // RMS of the data (stress units), for a relative measure
};

// Fits n_terms (1..8) pairs to nominal stress P(lambda) by least squares: for given exponents the
// moduli follow from linear least squares (variable projection); the exponents are found by
// Levenberg-Marquardt from several starting sets. Points at lambda = 1 carry no information and
// are skipped. Throws std::invalid_argument for fewer usable points than 2 * n_terms.
OgdenFit fit_ogden(std::span<const real_t> stretch, std::span<const real_t> nominal_stress, int n_terms,
                   OgdenTest test);

// Converts a force vs change-of-gauge-length curve (SGL, SW, ST) into stretch and nominal stress:
// lambda = 1 + d / SGL, P = force / (SW * ST).
void curve_to_nominal(std::span<const real_t> deflection, std::span<const real_t> force, real_t sgl,
                      real_t sw, real_t st, std::vector<real_t>& stretch, std::vector<real_t>& nominal);

}  // namespace myodyn::material
