// Cube root without a libm call, for the per-element kernels (J^(1/3) of the Ogden law with even
// integer exponents, V^(1/3) of the bulk viscosity): glibc's cbrt goes through frexp/ldexp and
// costs ~200 instructions per call; this one ~30.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/types.hpp"
#include "material/lanes.hpp"

namespace myodyn::material {

// x^(1/3) for x > 0, within 3 ulp of std::cbrt (measured on 2e6 values over e^-30 .. e^30 and
// near 1); std::cbrt itself for x outside [2^-1000, 2^1000], NaN, zero and negative x.
// Initial guess from a third of the exponent bits (fdlibm's constant: ~5 correct bits), two Halley
// steps y <- y (y^3 + 2x) / (2 y^3 + x), each of which triples the number of correct bits (to ~45),
// then one Newton step written as a small correction, y + (x / y^2 - y) / 3, so that its own
// rounding error stays small.
inline real_t cbrt_positive(real_t x) {
    if (!(x >= 0x1p-1000 && x <= 0x1p1000)) return std::cbrt(x);  // also NaN, zero, negative
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    real_t y = std::bit_cast<real_t>(bits / 3 + (std::uint64_t{715094163} << 32));
    for (int it = 0; it < 2; ++it) {
        const real_t y3 = y * y * y;
        y *= (y3 + 2 * x) / (2 * y3 + x);
    }
    return y + (x / (y * y) - y) * (1.0 / 3.0);
}

// cbrt_positive of two lanes (lanes.hpp): each lane bit for bit cbrt_positive of it (the same
// operations, packed); a lane outside [2^-1000, 2^1000] sends both to the scalar function.
inline real_t cbrt_positive_lanes(real_t x) { return cbrt_positive(x); }
inline lanes::d2 cbrt_positive_lanes(lanes::d2 x) {
    if (!(x[0] >= 0x1p-1000 && x[0] <= 0x1p1000 && x[1] >= 0x1p-1000 && x[1] <= 0x1p1000))
        return lanes::d2{cbrt_positive(x[0]), cbrt_positive(x[1])};
    using u2 = std::uint64_t __attribute__((vector_size(16)));
    const u2 bits = reinterpret_cast<u2>(x);
    lanes::d2 y = reinterpret_cast<lanes::d2>(u2{bits[0] / 3, bits[1] / 3} + (std::uint64_t{715094163} << 32));
    for (int it = 0; it < 2; ++it) {
        const lanes::d2 y3 = y * y * y;
        y *= (y3 + 2 * x) / (2 * y3 + x);
    }
    return y + (x / (y * y) - y) * (1.0 / 3.0);
}

}  // namespace myodyn::material
