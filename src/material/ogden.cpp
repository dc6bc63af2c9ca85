#include "material/ogden.hpp"

#include "material/fast_cbrt.hpp"
#include "material/ogden_lanes.hpp"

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

// m with alpha = 2m when alpha is an even integer with 1 <= |m| <= 8 (ogden_lanes.hpp), else 0.
inline int even_power(real_t alpha) {
    const real_t m = 0.5 * alpha;
    if (!(std::fabs(m) <= 8) || m != std::trunc(m)) return 0;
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

inline PointResult failed_point(real_t sigma[6]) {
    for (int c = 0; c < 6; ++c) sigma[c] = 0;
    return {0, false};
}

}  // namespace

// The regular paths are the templates of ogden_lanes.hpp (the tet kernel runs them two elements at
// a time); here for one point, with the eigenvector path for the rest.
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
    ogden_spectrum(F, p.sp);
    p.separated = p.sp.regular;
}

void Ogden::prepare_batch(const real_t (*F)[9], Prepared* p, int n) const {
    int pending = -1;  // an element waiting for a partner: two spectra at a time, the same bits
    for (int i = 0; i < n; ++i) {
        p[i].kin = compute_kinematics(F[i]);
        p[i].separated = false;
        if (all_even && p[i].kin.j > 0) continue;
        if (pending < 0) {
            pending = i;
            continue;
        }
        lanes::d2 f2[9];
        for (int k = 0; k < 9; ++k) f2[k] = lanes::pack(F[pending][k], F[i][k]);
        OgdenSpectrum<lanes::d2> s2;
        ogden_spectrum(f2, s2);
        const int who[2] = {pending, i};
        for (int l = 0; l < 2; ++l) {
            OgdenSpectrum<real_t>& s = p[who[l]].sp;
            for (int c = 0; c < 6; ++c) s.d[c] = s2.d[c][l];
            for (int k = 0; k < 3; ++k) {
                s.t[k] = s2.t[k][l];
                s.beta[k] = s2.beta[k][l];
            }
            s.rs = s2.rs[l];
            s.j = s2.j[l];
            s.jm1 = s2.jm1[l];
            s.regular = s2.regular[l] != 0;
            p[who[l]].separated = s.regular;
        }
        pending = -1;
    }
    if (pending >= 0) prepare(F[pending], p[pending]);
}

PointResult Ogden::finish(const real_t F[9], const Prepared& pre, real_t dt, const real_t* hist_n,
                          real_t* hist_np1, real_t sigma[6]) const {
    const Kinematics& kin = pre.kin;
    real_t modulus = 0;
    real_t x[3 * k_max_ogden_terms];
    if (all_even && kin.j > 0) {
        ogden_even_stress(*this, kin.bm, kin.jm1, kin.j, sigma, modulus);
    } else if (pre.separated && ogden_stretch_powers(*this, pre.sp.beta, x)) {
        ogden_stress(*this, pre.sp, x, sigma, modulus);
    } else {
        // Two stretches close (or equal), none at all, or stretch powers beyond the regular range:
        // the eigenvectors (eigen_sym3), the same stretch powers and principal stresses.
        const SymEigen3 e = eigen_sym3(kin.bm);
        for (int k = 0; k < 3; ++k)  // a NaN fails one of the tests
            if (!(e.value[k] > -1.0) || !(e.value[k] < 1e300)) return failed_point(sigma);
        if (!(kin.j > 0)) return failed_point(sigma);
        ogden_stretch_powers(*this, e.value, x, /*checked=*/false);  // beyond e^700: inf, not finite below
        real_t tau[3], shear_t;
        ogden_principal_kirchhoff(*this, x, tau, shear_t);
        const real_t inv_j = 1.0 / kin.j;
        const real_t s[3] = {tau[0] * inv_j, tau[1] * inv_j, tau[2] * inv_j};
        // Volumetric: U = K (J - 1 - ln J), p = dU/dJ = K (J - 1) / J.
        assemble_spectral(e, s, bulk * kin.jm1 * inv_j, sigma);
        // Dilatational tangent of the Cauchy pressure, dp/d ln J = K / J (stiffens in compression).
        modulus = bulk * inv_j + 4.0 / 3.0 * (shear_t * inv_j + prony.instantaneous_shear());
    }
    if (prony.n_terms > 0) prony.update(F, kin.h, 1.0 / kin.j, dt, hist_n, hist_np1, sigma);
    return {modulus, all_finite(sigma)};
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
