// A piecewise-linear curve y(x) (LS-DYNA *DEFINE_CURVE after scaling and offsets).
#pragma once

#include <span>
#include <vector>

#include "core/types.hpp"

namespace myodyn {

struct Curve {
    id_t id = 0;
    std::vector<real_t> x;  // (n_points) abscissae, strictly increasing
    std::vector<real_t> y;  // (n_points) ordinates
    // *DEFINE_CURVE SIDR and DATTYP as read: only SIDR 0/2 and DATTYP 0 are simulated (the compile
    // step reports the others); kept so that io::write_deck writes the curve as the deck gave it.
    int sidr = 0, dattyp = 0;

    // Linear interpolation; outside [x.front(), x.back()] linear extrapolation with the end
    // segment's slope, as LS-DYNA does (a one-point curve is constant).
    real_t evaluate(real_t at) const;
};

}  // namespace myodyn
