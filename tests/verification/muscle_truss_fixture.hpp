// The SI test muscle shared by the MAT_156 truss verification tests (muscle_truss_test.cpp,
// muscle_step_activation_test.cpp): a 5 cm muscle of 1 cm^2 with 300 kPa, V0 = 10 Lopt/s, the
// paper's Hill shape written as fine *DEFINE_CURVE tables (SVS curve 10, SVR curve 11;
// interpolation error <= 1e-6).
#pragma once

#include "build/hill_curve_tables.hpp"
#include "material/hill_curves.hpp"

namespace myodyn::muscle_fixture {

inline constexpr double k_lopt = 0.05, k_area = 1e-4, k_pis = 3e5, k_srm = 10.0, k_ssm = 0.6, k_cer = 4.0;
inline constexpr double k_rho = 100.0;  // small: node inertia negligible against the muscle force
inline const material::hill::HillShape k_shape{};

// The *MAT_156 card (MID 1) of the test muscle at pre-stretch SNO and activation ALM.
inline build::HillMat156Card muscle_card(double sno, double alm) {
    build::HillMat156Card c;
    c.mid = 1;
    c.ro = k_rho;
    c.sno = sno;
    c.sigma0 = k_pis;
    c.max_strain_rate = k_srm;
    c.ssm = k_ssm;
    c.cer = k_cer;
    c.alm = alm;
    c.svs_curve = 10;
    c.svr_curve = 11;
    c.shape = k_shape;
    c.sampling.tolerance = 1e-6;
    c.sampling.max_points = 20000;
    return c;
}

}  // namespace myodyn::muscle_fixture
