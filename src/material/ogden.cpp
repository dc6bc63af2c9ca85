#include "material/ogden.hpp"

#include "material/fast_cbrt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>


#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/error.hpp"

namespace myodyn::material {

// ---------------------------------------------------------------------------------------------
// Parameters

Validation OgdenParameters::validate() const {
    if (!(ro > 0) || !std::isfinite(ro))
        return ParameterError{"RO", fmt::format("density must be > 0, got {}", ro)};
    const real_t nu = std::fabs(pr);
    if (!(nu < 0.5) || !std::isfinite(pr))
        return ParameterError{"PR", fmt::format("Poisson's ratio must satisfy 0 <= |PR| < 0.5 (PR = 0.5 "
                                                "would give an infinite bulk modulus), got {}", pr)};
    if (n < 0)
        return ParameterError{"N", fmt::format("N = {} (temperature-dependent MUi/ALPHAi curves) is not "
                                               "supported; use N = 0 with constants or N = 1..8 to fit", n)};
    if (n > k_max_ogden_terms)
        return ParameterError{"N", fmt::format("the order of fit must be at most {}, got {}", k_max_ogden_terms, n)};
    if (g != 0 || sigf != 0)
        return ParameterError{g != 0 ? "G" : "SIGF",
                              "frequency-independent (frictional) damping G/SIGF is not supported; "
                              "leave G and SIGF blank"};
    if (ref != 0)
        return ParameterError{"REF", "REF = 1 (*INITIAL_FOAM_REFERENCE_GEOMETRY) is not supported"};
    if (pr < 0) {
        const std::pair<const char*, real_t> card2[] = {{"TBHYS", tbhys}, {"LCBI", lcbi}, {"LCPL", lcpl},
                                                        {"WBI", wbi},     {"WPL", wpl},   {"D1", d1},
                                                        {"D2", d2},       {"D3", d3}};
        for (const auto& [name, value] : card2)
            if (value != 0)
                return ParameterError{name, fmt::format("{} (card 2: hysteresis, biaxial/planar fit data, "
                                                        "compression compliance) is not supported; "
                                                        "leave it blank", name)};
    }
    if (n > 0) {
        if (!(sgl > 0)) return ParameterError{"SGL", fmt::format("specimen gauge length must be > 0, got {}", sgl)};
        if (!(sw > 0)) return ParameterError{"SW", fmt::format("specimen width must be > 0, got {}", sw)};
        if (!(st > 0)) return ParameterError{"ST", fmt::format("specimen thickness must be > 0, got {}", st)};
        if (lcid1 == 0) return ParameterError{"LCID1", "N > 0 needs the force-deflection curve LCID1 to fit"};
        if (data < 1 || data > 3)
            return ParameterError{"DATA", fmt::format("DATA must be 1 (uniaxial), 2 (biaxial) or 3 (pure "
                                                      "shear), got {}", data)};
        if (lcid2 != 0)
            return ParameterError{"LCID2", "fitting Prony terms to a relaxation curve (LCID2) is not "
                                           "supported; give GI/BETAI lines instead"};
    }
    bool any = false;
    real_t two_g = 0;
    for (int i = 0; i < k_max_ogden_terms; ++i) {
        if (!std::isfinite(mu[i]) || !std::isfinite(alpha[i]))
            return ParameterError{fmt::format("MU{}", i + 1), "MU/ALPHA must be finite"};
        if (mu[i] == 0) continue;
        if (alpha[i] == 0)
            return ParameterError{fmt::format("ALPHA{}", i + 1),
                                  fmt::format("ALPHA{} must be nonzero because MU{} = {} is nonzero", i + 1,
                                              i + 1, mu[i])};
        if (std::fabs(alpha[i]) > 100)
            return ParameterError{fmt::format("ALPHA{}", i + 1),
                                  fmt::format("|ALPHA{}| must be at most 100, got {}", i + 1, alpha[i])};
        any = true;
        two_g += mu[i] * alpha[i];
    }
    // With N > 0 the pairs are produced by the fit; before it, they may all be blank.
    if (n == 0) {
        if (!any)
            return ParameterError{"MU1", "all MUi are zero: at least one (MUi, ALPHAi) pair is needed"};
        if (!(two_g > 0))
            return ParameterError{"MU1", fmt::format("the small-strain shear modulus 1/2 sum MUi*ALPHAi = {} "
                                                     "must be > 0", 0.5 * two_g)};
    }
    return prony.validate();
}

// ---------------------------------------------------------------------------------------------
// Law

namespace {

// ---- Even integer exponents alpha = 2m, 1 <= |m| <= k_max_power: no eigen-solve ----
// The lb_k^alpha are the eigenvalues of bbar^m = J^(-2m/3) b^m (same eigenvectors), so the term's
// deviatoric Kirchhoff stress sum_k mu (lb_k^alpha - mean) n_k n_k^T is mu J^(-2m/3) dev(b^m).
// To keep small strains exact, b^m is carried as P_m = b^m - I (P_1 = b - I from H = F - I):
//   b^(p+q) - I = P_p + P_q + P_p P_q,  b^-1 - I = -b^-1 (b - I) = -adj(b) (b - I) / J^2,
// where the products are of commuting symmetric matrices (powers of b), hence symmetric.
// The VIVA+ muscle set (alpha = 8: m = 4) costs two symmetric squarings and one cbrt.
constexpr int k_max_power = 8;

// m with alpha = 2m when alpha is an even integer with 1 <= |m| <= k_max_power, else 0.
inline int even_power(real_t alpha) {
    const real_t m = 0.5 * alpha;
    if (!(std::fabs(m) <= k_max_power) || m != std::trunc(m)) return 0;
    return static_cast<int>(m);
}

}  // namespace

Ogden Ogden::from(const OgdenParameters& p) {
    const Validation v = p.validate();
    MYODYN_VERIFY(!v, "Ogden::from: invalid parameters: " + (v ? v->field + ": " + v->message : std::string()));
    Ogden o;
    real_t two_g = 0;
    for (int i = 0; i < k_max_ogden_terms; ++i) {
        if (p.mu[i] == 0) continue;
        o.mu[o.n_terms] = p.mu[i];
        o.alpha[o.n_terms] = p.alpha[i];
        two_g += p.mu[i] * p.alpha[i];
        ++o.n_terms;
    }
    MYODYN_VERIFY(o.n_terms > 0 && two_g > 0, "Ogden::from: no (MU, ALPHA) pair with a positive shear modulus "
                                               "(for N > 0 run fit_ogden first)");
    o.all_even = true;
    for (int i = 0; i < o.n_terms; ++i) {
        o.even_m[i] = even_power(o.alpha[i]);
        o.all_even = o.all_even && o.even_m[i] != 0;
    }
    o.shear = 0.5 * two_g;
    o.bulk = bulk_from_poisson(o.shear, std::fabs(p.pr));
    o.density = p.ro;
    o.prony = Prony::from(p.prony);
    return o;
}

namespace {

// Logarithms of the modified principal stretches, ln(lb_k) = ln(lambda_k) - ln(J)/3, from the
// eigenvalues beta_k of b - I: ln(lambda_k) = log1p(beta_k) / 2. The mean is taken over the three
// values so that sum_k ln(lb_k) = 0 to round-off (isochoric by construction). Reference form
// (std::log1p), used by strain_energy.
inline bool modified_log_stretches(const SymEigen3& e, real_t lb[3]) {
    real_t l[3];
    for (int k = 0; k < 3; ++k) {
        if (!(e.value[k] > -1.0)) return false;
        l[k] = 0.5 * std::log1p(e.value[k]);
    }
    const real_t mean = (l[0] + l[1] + l[2]) / 3.0;
    for (int k = 0; k < 3; ++k) lb[k] = l[k] - mean;
    return true;
}

// ---- expm1 and log1p of the principal stretches: glibc's ----
// Two-lane forms were tried: SLEEF's SSE4 u10 functions (libsleef-dev) cost more instructions than
// glibc's scalar calls here (2692 against 2071 per 2-term tet element-cycle), and a hand-written
// polynomial version, while faster (1902), re-implements what libm already provides. So the
// scalar library functions, two at a time to keep the call sites of the vector form.
struct v2d {
    real_t v[2];
    real_t operator[](int i) const { return v[i]; }
};

constexpr real_t k_expm1_max = 700;

inline v2d expm1_v2(v2d x) { return {{std::expm1(x.v[0]), std::expm1(x.v[1])}}; }
inline v2d log1p_half_v2(v2d x) { return {{0.5 * std::log1p(x.v[0]), 0.5 * std::log1p(x.v[1])}}; }

// x^n for an integer n >= 0 by repeated squaring (unrolled: N is a constant).
template <unsigned N>
inline real_t int_power(real_t x) {
    real_t r = 1;
    unsigned n = N;
    while (n) {
        if (n & 1u) r *= x;
        x *= x;
        n >>= 1u;
    }
    return r;
}

// c = a b for commuting symmetric a, b (Voigt xx yy zz xy yz zx): c is symmetric.
inline void sym_product(const real_t a[6], const real_t b[6], real_t c[6]) {
    c[0] = a[0] * b[0] + a[3] * b[3] + a[5] * b[5];
    c[1] = a[3] * b[3] + a[1] * b[1] + a[4] * b[4];
    c[2] = a[5] * b[5] + a[4] * b[4] + a[2] * b[2];
    c[3] = a[0] * b[3] + a[3] * b[1] + a[5] * b[4];
    c[4] = a[3] * b[5] + a[1] * b[4] + a[4] * b[2];
    c[5] = a[5] * b[0] + a[4] * b[3] + a[2] * b[5];
}

// r = P_p + P_q + P_p P_q = b^(p+q) - I (r may alias neither input).
inline void combine_powers(const real_t pp[6], const real_t pq[6], real_t r[6]) {
    sym_product(pp, pq, r);
    for (int c = 0; c < 6; ++c) r[c] += pp[c] + pq[c];
}

// P_n = b^n - I (n = N >= 1) by repeated squaring from P_1 (or P_-1 for b^-n); N is a constant so
// that the ladder is unrolled.
template <unsigned N>
inline void power_minus_identity(const real_t first[6], real_t out[6]) {
    real_t base[6], tmp[6];
    for (int c = 0; c < 6; ++c) base[c] = first[c];
    unsigned n = N;
    bool have = false;
    while (true) {
        if (n & 1u) {
            if (have) {
                combine_powers(out, base, tmp);
                for (int c = 0; c < 6; ++c) out[c] = tmp[c];
            } else {
                for (int c = 0; c < 6; ++c) out[c] = base[c];
                have = true;
            }
        }
        n >>= 1u;
        if (n == 0) break;
        combine_powers(base, base, tmp);
        for (int c = 0; c < 6; ++c) base[c] = tmp[c];
    }
}

// One term's P_m (m != 0) and its scale J^(-2m/3) = t^(-2m), from inv_t2 = t^-2 (m > 0) or t2 (m < 0).
template <unsigned N>
[[gnu::always_inline]] inline real_t term_power(const real_t first[6], real_t scale_base, real_t p[6]) {
    power_minus_identity<N>(first, p);
    return int_power<N>(scale_base);
}

[[gnu::always_inline]] inline real_t term_power(unsigned n, const real_t first[6], real_t scale_base, real_t p[6]) {
    switch (n) {
        case 1: return term_power<1>(first, scale_base, p);
        case 2: return term_power<2>(first, scale_base, p);
        case 3: return term_power<3>(first, scale_base, p);
        case 4: return term_power<4>(first, scale_base, p);
        case 5: return term_power<5>(first, scale_base, p);
        case 6: return term_power<6>(first, scale_base, p);
        case 7: return term_power<7>(first, scale_base, p);
        default: return term_power<8>(first, scale_base, p);
    }
}
static_assert(k_max_power == 8, "term_power dispatches m = 1..8");

// The whole evaluation for a set of even integer exponents (see above); J > 0.
PointResult evaluate_even_powers(const Ogden& o, const Kinematics& kin, const real_t F[9], real_t dt,
                                 const real_t* hist_n, real_t* hist_np1, real_t sigma[6]) {
    const real_t* bm = kin.bm;  // P_1 = b - I
    // P_-1 = b^-1 - I = -adj(b) (b - I) / J^2, needed only for negative exponents.
    real_t pm1[6] = {0, 0, 0, 0, 0, 0};
    bool negative = false;
    for (int i = 0; i < o.n_terms; ++i) negative = negative || o.even_m[i] < 0;
    if (negative) {
        const real_t b[6] = {1 + bm[0], 1 + bm[1], 1 + bm[2], bm[3], bm[4], bm[5]};
        const real_t adj[6] = {b[1] * b[2] - b[4] * b[4], b[0] * b[2] - b[5] * b[5], b[0] * b[1] - b[3] * b[3],
                               b[4] * b[5] - b[3] * b[2], b[3] * b[5] - b[0] * b[4], b[3] * b[4] - b[1] * b[5]};
        const real_t inv_j2 = 1.0 / (kin.j * kin.j);
        sym_product(adj, bm, pm1);
        for (real_t& c : pm1) c *= -inv_j2;
    }
    // J^(-2m/3) = t^(-2m), t = J^(1/3).
    const real_t t = cbrt_positive(kin.j);
    const real_t t2 = t * t;
    const real_t inv_t2 = 1.0 / t2;
    real_t tau[6] = {0, 0, 0, 0, 0, 0};  // deviatoric Kirchhoff stress
    real_t shear_t = 0;                  // upper estimate of the current shear tangent (Kirchhoff)
    for (int i = 0; i < o.n_terms; ++i) {
        const int m = o.even_m[i];
        real_t p[6];
        const real_t scale = m > 0 ? term_power(static_cast<unsigned>(m), bm, inv_t2, p)
                                   : term_power(static_cast<unsigned>(-m), pm1, t2, p);
        const real_t mean = (p[0] + p[1] + p[2]) / 3.0;
        const real_t dev[6] = {p[0] - mean, p[1] - mean, p[2] - mean, p[3], p[4], p[5]};
        const real_t ms = o.mu[i] * scale;
        for (int c = 0; c < 6; ++c) tau[c] += ms * dev[c];
        // Largest lb_k^alpha = scale * (1 + largest eigenvalue of P_m), bounded rotation-invariantly
        // by the mean plus sqrt(2/3 |dev P|^2) (exact when two stretches are equal, e.g. at F = I).
        const real_t dev2 = dev[0] * dev[0] + dev[1] * dev[1] + dev[2] * dev[2] +
                            2 * (dev[3] * dev[3] + dev[4] * dev[4] + dev[5] * dev[5]);
        shear_t += 0.5 * std::fabs(o.mu[i] * o.alpha[i]) * scale * (1.0 + mean + std::sqrt(2.0 / 3.0 * dev2));
    }
    const real_t inv_j = 1.0 / kin.j;
    // Volumetric: U = K (J - 1 - ln J), p = dU/dJ = K (J - 1) / J.
    const real_t pressure = o.bulk * kin.jm1 * inv_j;
    for (int c = 0; c < 6; ++c) sigma[c] = tau[c] * inv_j + (c < 3 ? pressure : 0.0);
    if (o.prony.n_terms > 0) o.prony.update(F, kin.h, inv_j, dt, hist_n, hist_np1, sigma);
    const real_t modulus = o.bulk * inv_j + 4.0 / 3.0 * (shear_t * inv_j + o.prony.instantaneous_shear());
    return {modulus, all_finite(sigma)};
}

inline PointResult failed_point(real_t sigma[6]) {
    for (int c = 0; c < 6; ++c) sigma[c] = 0;
    return {0, false};
}

}  // namespace

PointResult Ogden::evaluate(const real_t F[9], real_t dt, const real_t* hist_n, real_t* hist_np1,
                            real_t sigma[6]) const {
    Prepared p;
    prepare(F, p);
    return finish(F, p, dt, hist_n, hist_np1, sigma);
}

void Ogden::prepare(const real_t F[9], Prepared& p) const {
    p.kin = compute_kinematics(F);
    p.separated = false;
    if (all_even && p.kin.j > 0) return;  // the eigen-free path needs no spectrum
    // Eigenvalues beta_k of b - I; eigenvectors (finish) only when two stretches are close (else
    // the stress is assembled from the projectors, hyperelastic_common.hpp).
    p.separated = spectrum_sym3(p.kin.bm, p.sp);
}

void Ogden::prepare_batch(const real_t (*F)[9], Prepared* p, int n) const {
    int pending = -1;  // an element waiting for a partner in the pair solver
    for (int i = 0; i < n; ++i) {
        p[i].kin = compute_kinematics(F[i]);
        p[i].separated = false;
        if (all_even && p[i].kin.j > 0) continue;
        if (pending < 0) {
            pending = i;
        } else {
            spectrum_sym3_pair(p[pending].kin.bm, p[i].kin.bm, p[pending].sp, p[i].sp);
            p[pending].separated = p[pending].sp.separated;
            p[i].separated = p[i].sp.separated;
            pending = -1;
        }
    }
    if (pending >= 0) p[pending].separated = spectrum_sym3(p[pending].kin.bm, p[pending].sp);
}

PointResult Ogden::finish(const real_t F[9], const Prepared& pre, real_t dt, const real_t* hist_n,
                          real_t* hist_np1, real_t sigma[6]) const {
    const Kinematics& kin = pre.kin;
    if (all_even && kin.j > 0) return evaluate_even_powers(*this, kin, F, dt, hist_n, hist_np1, sigma);
    const SymSpectrum3& sp = pre.sp;
    SymEigen3 e;
    const bool separated = pre.separated;
    if (!separated) e = eigen_sym3(kin.bm);
    const real_t* beta = separated ? sp.value : e.value;
    // A NaN fails one of the tests.
    for (int k = 0; k < 3; ++k)
        if (!(beta[k] > -1.0) || !(beta[k] < 1e300)) return failed_point(sigma);
    if (!(kin.j > 0)) return failed_point(sigma);
    // ln lb_k = log1p(beta_k) / 2 - mean (see modified_log_stretches), two lanes at a time.
    const v2d l01 = log1p_half_v2(v2d{{beta[0], beta[1]}});
    const real_t l2 = 0.5 * std::log1p(beta[2]);
    const real_t lmean = (l01[0] + l01[1] + l2) / 3.0;
    const real_t lb[3] = {l01[0] - lmean, l01[1] - lmean, l2 - lmean};
    // x_ik = lb_k^alpha_i - 1 = expm1(alpha_i ln lb_k), all terms and stretches two at a time.
    real_t x[3 * k_max_ogden_terms + 1];
    const int nx = 3 * n_terms;
    real_t amax = 0;
    for (int i = 0; i < n_terms; ++i) {
        amax = std::max(amax, std::fabs(alpha[i]));
        for (int k = 0; k < 3; ++k) x[3 * i + k] = alpha[i] * lb[k];
    }
    x[nx] = 0;  // pad of an odd count
    if (amax * std::max(std::fabs(lb[0]), std::max(std::fabs(lb[1]), std::fabs(lb[2]))) <= k_expm1_max) {
        for (int j = 0; j < nx; j += 2) {
            const v2d r = expm1_v2(v2d{{x[j], x[j + 1]}});
            x[j] = r[0];
            x[j + 1] = r[1];
        }
    } else {  // beyond the range of expm1_v2 (overflowing stretches): the library function
        for (int j = 0; j < nx; ++j) x[j] = std::expm1(x[j]);
    }
    // Deviatoric principal Kirchhoff stress: sum_i mu_i (lb_k^a_i - mean_m lb_m^a_i), formed from
    // expm1 so that the O(strain) differences are exact at small strain.
    real_t tau[3] = {0, 0, 0};
    real_t shear_t = 0;  // upper estimate of the current shear tangent (Kirchhoff)
    for (int i = 0; i < n_terms; ++i) {
        const real_t x0 = x[3 * i], x1 = x[3 * i + 1], x2 = x[3 * i + 2];
        const real_t mean = (x0 + x1 + x2) / 3.0;
        tau[0] += mu[i] * (x0 - mean);
        tau[1] += mu[i] * (x1 - mean);
        tau[2] += mu[i] * (x2 - mean);
        shear_t += 0.5 * std::fabs(mu[i] * alpha[i]) * (1.0 + std::max(x0, std::max(x1, x2)));
    }
    const real_t inv_j = 1.0 / kin.j;
    const real_t s[3] = {tau[0] * inv_j, tau[1] * inv_j, tau[2] * inv_j};
    // Volumetric: U = K (J - 1 - ln J), p = dU/dJ = K (J - 1) / J.
    const real_t p = bulk * kin.jm1 * inv_j;
    if (separated) assemble_from_projectors(sp, s, p, sigma);
    else assemble_spectral(e, s, p, sigma);
    if (prony.n_terms > 0) prony.update(F, kin.h, inv_j, dt, hist_n, hist_np1, sigma);
    // Dilatational tangent of the Cauchy pressure, dp/d ln J = K / J (stiffens in compression).
    const real_t m = bulk * inv_j + 4.0 / 3.0 * (shear_t * inv_j + prony.instantaneous_shear());
    return {m, all_finite(sigma)};
}

real_t Ogden::strain_energy(const real_t F[9]) const {
    const Kinematics kin = compute_kinematics(F);
    const SymEigen3 e = eigen_sym3(kin.bm);
    real_t lb[3];
    if (!(kin.j > 0) || !modified_log_stretches(e, lb)) return std::numeric_limits<real_t>::infinity();
    real_t w = 0;
    for (int i = 0; i < n_terms; ++i)
        w += mu[i] / alpha[i] *
             (std::expm1(alpha[i] * lb[0]) + std::expm1(alpha[i] * lb[1]) + std::expm1(alpha[i] * lb[2]));
    return w + bulk * (kin.jm1 - std::log1p(kin.jm1));
}

// ---------------------------------------------------------------------------------------------
// Fitting (N > 0)

namespace {

// d P / d mu of one term: the incompressible nominal stress per unit modulus.
inline real_t nominal_basis(real_t alpha, OgdenTest test, real_t lambda) {
    const real_t l = std::log(lambda);
    switch (test) {
        case OgdenTest::uniaxial: return std::exp((alpha - 1) * l) - std::exp((-0.5 * alpha - 1) * l);
        case OgdenTest::equibiaxial: return std::exp((alpha - 1) * l) - std::exp((-2 * alpha - 1) * l);
        case OgdenTest::pure_shear: return std::exp((alpha - 1) * l) - std::exp((-alpha - 1) * l);
    }
    return 0;
}

struct Projection {
    Eigen::VectorXd mu;
    Eigen::VectorXd residual;
};

// For fixed exponents: the moduli by linear least squares (column-pivoted QR) and the residual.
Projection project(const Eigen::VectorXd& alpha, const std::vector<real_t>& lam, const Eigen::VectorXd& data,
                   OgdenTest test) {
    const auto m = static_cast<Eigen::Index>(lam.size());
    Eigen::MatrixXd a(m, alpha.size());
    for (Eigen::Index j = 0; j < m; ++j)
        for (Eigen::Index i = 0; i < alpha.size(); ++i) a(j, i) = nominal_basis(alpha(i), test, lam[static_cast<std::size_t>(j)]);
    Projection p;
    p.mu = a.colPivHouseholderQr().solve(data);
    p.residual = data - a * p.mu;
    return p;
}

// Levenberg-Marquardt on the exponents of the variable-projection residual.
Eigen::VectorXd refine_exponents(Eigen::VectorXd alpha, const std::vector<real_t>& lam, const Eigen::VectorXd& data,
                                 OgdenTest test, real_t& best_cost) {
    const Eigen::Index n = alpha.size();
    auto cost_of = [&](const Eigen::VectorXd& a) {
        const Projection p = project(a, lam, data, test);
        const real_t c = p.residual.squaredNorm();
        return std::isfinite(c) ? c : std::numeric_limits<real_t>::infinity();
    };
    Projection cur = project(alpha, lam, data, test);
    real_t cost = cur.residual.squaredNorm();
    if (!std::isfinite(cost)) cost = std::numeric_limits<real_t>::infinity();
    real_t damping = 1e-3;
    bool converged = false;
    for (int it = 0; it < 200 && !converged && std::isfinite(cost); ++it) {
        Eigen::MatrixXd jac(cur.residual.size(), n);
        for (Eigen::Index i = 0; i < n; ++i) {
            Eigen::VectorXd ap = alpha;
            const real_t h = 1e-6 * std::max(1.0, std::fabs(alpha(i)));
            ap(i) += h;
            jac.col(i) = (project(ap, lam, data, test).residual - cur.residual) / h;
        }
        const Eigen::MatrixXd jtj = jac.transpose() * jac;
        const Eigen::VectorXd jtr = jac.transpose() * cur.residual;
        bool improved = false;
        for (int tries = 0; tries < 12 && !improved; ++tries) {
            Eigen::MatrixXd lhs = jtj;
            for (Eigen::Index i = 0; i < n; ++i) lhs(i, i) += damping * std::max(jtj(i, i), 1e-30);
            const Eigen::VectorXd step = lhs.ldlt().solve(-jtr);
            Eigen::VectorXd trial = alpha + step;
            for (Eigen::Index i = 0; i < n; ++i) trial(i) = std::clamp(trial(i), -30.0, 30.0);
            const real_t c = cost_of(trial);
            if (c < cost) {
                const real_t gain = (cost - c) / std::max(cost, 1e-300);
                alpha = trial;
                cost = c;
                cur = project(alpha, lam, data, test);
                damping = std::max(damping / 3.0, 1e-12);
                improved = true;
                converged = gain < 1e-13;
            } else {
                damping *= 4.0;
            }
        }
        if (!improved) break;
    }
    best_cost = cost;
    return alpha;
}

}  // namespace

real_t ogden_nominal_stress(std::span<const real_t> mu, std::span<const real_t> alpha, OgdenTest test,
                            real_t lambda) {
    real_t p = 0;
    for (std::size_t i = 0; i < mu.size(); ++i) p += mu[i] * nominal_basis(alpha[i], test, lambda);
    return p;
}

OgdenFit fit_ogden(std::span<const real_t> stretch, std::span<const real_t> nominal_stress, int n_terms,
                   OgdenTest test) {
    if (n_terms < 1 || n_terms > k_max_ogden_terms)
        throw std::invalid_argument(fmt::format("fit_ogden: order {} outside 1..{}", n_terms, k_max_ogden_terms));
    if (stretch.size() != nominal_stress.size())
        throw std::invalid_argument("fit_ogden: stretch and stress arrays differ in length");
    std::vector<real_t> lam;
    std::vector<real_t> val;
    for (std::size_t j = 0; j < stretch.size(); ++j)
        if (stretch[j] > 0 && std::fabs(stretch[j] - 1.0) > 1e-12 && std::isfinite(nominal_stress[j])) {
            lam.push_back(stretch[j]);
            val.push_back(nominal_stress[j]);
        }
    if (lam.size() < static_cast<std::size_t>(2 * n_terms))
        throw std::invalid_argument(fmt::format("fit_ogden: {} usable points for {} terms; need at least {}",
                                                lam.size(), n_terms, 2 * n_terms));
    const Eigen::VectorXd data = Eigen::Map<const Eigen::VectorXd>(val.data(), static_cast<Eigen::Index>(val.size()));

    // Deterministic starting exponents: alternating signs and growing magnitudes at three scales,
    // plus all-positive sets (rubber and soft tissue fits typically mix both).
    std::vector<Eigen::VectorXd> starts;
    for (real_t base : {1.0, 2.0, 4.0, 8.0}) {
        Eigen::VectorXd alt(n_terms), pos(n_terms), neg(n_terms);
        for (int i = 0; i < n_terms; ++i) {
            const real_t mag = base * (1.0 + 0.7 * i);
            alt(i) = (i % 2 == 0) ? mag : -mag;
            pos(i) = mag;
            neg(i) = (i % 2 == 0) ? -mag : mag;
        }
        starts.push_back(alt);
        starts.push_back(pos);
        starts.push_back(neg);
    }
    real_t best = std::numeric_limits<real_t>::infinity();
    Eigen::VectorXd best_alpha = starts.front();
    for (const Eigen::VectorXd& s : starts) {
        real_t c = 0;
        const Eigen::VectorXd a = refine_exponents(s, lam, data, test, c);
        if (c < best) {
            best = c;
            best_alpha = a;
        }
    }
    const Projection p = project(best_alpha, lam, data, test);
    OgdenFit fit;
    for (int i = 0; i < n_terms; ++i) {
        fit.mu.push_back(p.mu(i));
        fit.alpha.push_back(best_alpha(i));
    }
    const real_t m = static_cast<real_t>(lam.size());
    fit.rms_error = std::sqrt(p.residual.squaredNorm() / m);
    fit.rms_data = std::sqrt(data.squaredNorm() / m);
    return fit;
}

void curve_to_nominal(std::span<const real_t> deflection, std::span<const real_t> force, real_t sgl,
                      real_t sw, real_t st, std::vector<real_t>& stretch, std::vector<real_t>& nominal) {
    stretch.clear();
    nominal.clear();
    const real_t area = sw * st;
    for (std::size_t j = 0; j < deflection.size() && j < force.size(); ++j) {
        const real_t lam = 1.0 + deflection[j] / sgl;
        if (!(lam > 0)) continue;
        stretch.push_back(lam);
        nominal.push_back(force[j] / area);
    }
}

}  // namespace myodyn::material
