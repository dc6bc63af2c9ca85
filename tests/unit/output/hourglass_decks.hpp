// A hexahedron block for the hourglass-energy output tests (unit and verification): nx x ny x nz
// cubes of *SECTION_SOLID ELFORM elform with *HOURGLASS IHQ/QM, its base (k = 0) fixed, the rest
// moving at t = 0 with vz = -v (an impact on the fixed base) plus a shear vx growing with height,
// so that the compression wave and the bending of the columns excite the hourglass modes.
#pragma once

#include <array>
#include <string>

#include <fmt/format.h>

namespace myodyn::test {

struct HexBlock {
    int nx = 6, ny = 6, nz = 6;
    double size = 5;                           // cube edge
    std::array<double, 3> origin{0, 0, 0};
    int pid = 1;                               // part, section, material and hourglass ids
    int node_offset = 0, element_offset = 0;   // ids: offset + 1 ...
    int elform = 1, ihq = 4;
    double qm = 0.1;
    // Material card(s) with "{0}" for the id. Default: soft *MAT_ELASTIC (E = 1 MPa, nu 0.3,
    // RO 1e-6 kg/mm^3: P-wave speed 37 mm/ms), as the hex impact of solid_elements_solver_test.
    std::string material = "*MAT_ELASTIC\n{0},1.0e-6,1.0e-3,0.3\n";
    double v = 1.0;                            // impact speed (mm/ms)

    int node_id(int i, int j, int k) const { return node_offset + 1 + i + (nx + 1) * (j + (ny + 1) * k); }
};

// *MAT_OGDEN_RUBBER (two terms with a negative pair) and *MAT_MOONEY-RIVLIN_RUBBER of the same
// stiffness range, nu 0.45 (as solid_elements_solver_test's laws).
inline const char* k_ogden_material = "*MAT_OGDEN_RUBBER\n{0},1.0e-6,0.45\n2.0e-4,-2.0e-5\n2.0,-2.0\n";
inline const char* k_mooney_material = "*MAT_MOONEY-RIVLIN_RUBBER\n{0},1.0e-6,0.45,2.0e-4,5.0e-5\n";

// The block the verification output tests put next to their deck's beam: part 3, 3 x 3 x 3
// steel cubes of 10 mm at y = 50, ids from 5001, hourglass form ihq.
inline HexBlock steel_block_beside_the_beam(int ihq) {
    HexBlock hex;
    hex.nx = hex.ny = hex.nz = 3;
    hex.size = 10;
    hex.origin = {0, 50, 0};
    hex.pid = 3;
    hex.node_offset = hex.element_offset = 5000;
    hex.ihq = ihq;
    hex.material = "*MAT_ELASTIC\n{0},7.85e-6,210.0,0.3\n";
    return hex;
}

inline std::string hex_block_cards(const HexBlock& b) {
    std::string s = "*NODE\n";
    for (int k = 0; k <= b.nz; ++k)
        for (int j = 0; j <= b.ny; ++j)
            for (int i = 0; i <= b.nx; ++i)
                s += fmt::format("{},{:.17g},{:.17g},{:.17g}\n", b.node_id(i, j, k), b.origin[0] + b.size * i,
                                 b.origin[1] + b.size * j, b.origin[2] + b.size * k);
    s += "*ELEMENT_SOLID\n";
    int eid = b.element_offset + 1;
    for (int k = 0; k < b.nz; ++k)
        for (int j = 0; j < b.ny; ++j)
            for (int i = 0; i < b.nx; ++i)
                s += fmt::format("{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}\n", eid++, b.pid,
                                 b.node_id(i, j, k), b.node_id(i + 1, j, k), b.node_id(i + 1, j + 1, k),
                                 b.node_id(i, j + 1, k), b.node_id(i, j, k + 1), b.node_id(i + 1, j, k + 1),
                                 b.node_id(i + 1, j + 1, k + 1), b.node_id(i, j + 1, k + 1));
    s += fmt::format("*PART\nhex block\n{0},{0},{0},0,{0}\n*SECTION_SOLID\n{0},{1}\n*HOURGLASS\n{0},{2},{3}\n", b.pid,
                     b.elform, b.ihq, b.qm);
    s += fmt::format(fmt::runtime(b.material), b.pid);
    s += "*BOUNDARY_SPC_NODE\n";
    for (int j = 0; j <= b.ny; ++j)
        for (int i = 0; i <= b.nx; ++i) s += fmt::format("{},0,1,1,1\n", b.node_id(i, j, 0));
    s += "*INITIAL_VELOCITY_NODE\n";
    for (int k = 1; k <= b.nz; ++k)
        for (int j = 0; j <= b.ny; ++j)
            for (int i = 0; i <= b.nx; ++i)
                s += fmt::format("{},{:.9g},0,{:.9g}\n", b.node_id(i, j, k), 0.3 * b.v * k / b.nz, -b.v);
    return s;
}

}  // namespace myodyn::test
