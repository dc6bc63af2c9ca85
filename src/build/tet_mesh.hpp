// A tetrahedral mesh as the builders produce it, before it becomes keyword cards.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace myodyn::build {

using Point = std::array<real_t, 3>;

// Which tissue a tet of a meshed muscle belongs to.
enum class TetRegion : unsigned char { belly = 0, origin_tendon = 1, insertion_tendon = 2 };

struct TetMesh {
    std::vector<Point> nodes;                 // (n_nodes) coordinates
    std::vector<std::array<index_t, 4>> tets; // (n_tets) corner node indices, positive volume
    std::vector<TetRegion> region;            // (n_tets) tissue of each tet; empty: all one region (belly)
};

// Signed volume of a tet (positive when n4 is on the right-hand side of n1 n2 n3).
real_t tet_volume(const Point& a, const Point& b, const Point& c, const Point& d);

// Mean-ratio quality in (0, 1]: 1 for the regular tet, -> 0 for slivers (12 (3V)^(2/3) / sum l^2).
real_t tet_quality(const Point& a, const Point& b, const Point& c, const Point& d);

// Boundary triangles (faces used by exactly one tet), outward oriented.
std::vector<std::array<index_t, 3>> boundary_faces(const TetMesh& mesh);

struct MeshQuality {
    real_t min_quality = 0, max_quality = 0, mean_quality = 0;
    real_t min_volume = 0, total_volume = 0;
};
MeshQuality measure_quality(const TetMesh& mesh);

}  // namespace myodyn::build
