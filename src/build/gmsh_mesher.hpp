// Tetrahedral meshing with Gmsh's C++ API (C. Geuzaine, J.-F. Remacle, IJNME 79 (2009) 1309-1331).
#pragma once

#include <string>
#include <vector>

#include "build/tet_mesh.hpp"

namespace myodyn::build {

// A fusiform (spindle) muscle belly along +z, radius r(z) = r_end + (r_max - r_end)
// sin(pi z / length)^shape (z from the belly's origin end), flat end discs of radius r_end where
// the tendons attach. Optional tendons: cylinders of radius r_end (the end disc is the
// muscle-tendon junction) and lengths tendon_origin, tendon_insertion beyond each disc. Along +z
// the muscle is then: origin tendon [0, t_o], belly [t_o, t_o + length], insertion tendon
// [t_o + length, t_o + length + t_i]; the origin is at z = 0 and the insertion at the far end.
struct FusiformShape {
    real_t length = 0;      // belly length between the end discs
    real_t max_radius = 0;  // radius at mid-length
    real_t end_radius = 0;  // radius of the attachment discs (and of the tendons)
    real_t shape = 0.75;    // exponent of the sine profile (1: sine, < 1: fuller)
    real_t tendon_origin = 0;     // length of the origin tendon (0: none)
    real_t tendon_insertion = 0;  // length of the insertion tendon (0: none)
    bool has_tendons() const { return tendon_origin > 0 || tendon_insertion > 0; }
    real_t total_length() const { return tendon_origin + length + tendon_insertion; }
};

// Radius of the belly at axial position z measured from its origin-end disc (0 <= z <= length).
real_t fusiform_radius(const FusiformShape& s, real_t z);

// Meshes the solid with target element size `size` (same length unit); with tendons, the belly
// and the tendons are one conforming mesh (shared nodes on the junction discs) whose
// TetMesh::region says which tet is which (TetRegion). Throws std::runtime_error naming the
// problem for an impossible shape (negative tendon length included) or a Gmsh failure.
TetMesh mesh_fusiform(const FusiformShape& shape, real_t size);

// Meshes the volume inside a closed triangulated surface (STL, OBJ, or VTK/VTP PolyData read by
// read_surface), remeshing the surface at `size`. Throws for open or self-intersecting surfaces.
TetMesh mesh_closed_surface(const std::vector<Point>& vertices,
                            const std::vector<std::array<index_t, 3>>& triangles, real_t size);

}  // namespace myodyn::build

namespace myodyn::build {

// A solid sphere of radius r centred at c, meshed at `size`.
TetMesh mesh_sphere(const Point& centre, real_t radius, real_t size);

}  // namespace myodyn::build
