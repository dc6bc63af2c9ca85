// Closed triangulated surfaces from files, for `myodyn build muscle --surface FILE`: STL (ASCII and
// binary), Wavefront OBJ, VTK PolyData (XML .vtp with ASCII data arrays, and legacy ASCII .vtk).
// Polygons are split into triangle fans; vertices repeated by STL are merged when their
// coordinates are identical. Errors (std::runtime_error) name the file and, for text formats,
// the line.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "build/tet_mesh.hpp"

namespace myodyn::build {

struct TriangleSurface {
    std::vector<Point> vertices;
    std::vector<std::array<index_t, 3>> triangles;
};

// Chooses the format from the extension (.stl, .obj, .vtp, .vtk; case-insensitive).
TriangleSurface read_surface(const std::string& path);

TriangleSurface read_stl(const std::string& path);
TriangleSurface read_obj(const std::string& path);
TriangleSurface read_vtp(const std::string& path);
TriangleSurface read_legacy_vtk(const std::string& path);

// Every edge shared by exactly two triangles, traversed in opposite directions (closed and
// consistently oriented), and no two triangles crossing (check_self_intersection); returns an
// empty string when it is, else what is wrong.
std::string check_closed(const TriangleSurface& s);

// No two triangles cross each other's interior (touching along shared vertices and edges is
// allowed). A bucket grid finds the candidate pairs, so the cost is about linear in the triangles.
std::string check_self_intersection(const TriangleSurface& s);

}  // namespace myodyn::build
