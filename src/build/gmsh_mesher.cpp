#include "build/gmsh_mesher.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <gmsh.h>

namespace myodyn::build {

namespace {

// Gmsh keeps global state: one session per meshing call, finalised on every exit path.
class GmshSession {
public:
    explicit GmshSession(const std::string& name) {
        gmsh::initialize();
        gmsh::option::setNumber("General.Terminal", std::getenv("MYODYN_GMSH_VERBOSE") ? 1 : 0);
        gmsh::option::setNumber("General.Verbosity", 1);
        gmsh::model::add(name);
    }
    ~GmshSession() { gmsh::finalize(); }
    GmshSession(const GmshSession&) = delete;
    GmshSession& operator=(const GmshSession&) = delete;
};

void set_mesh_options(real_t size) {
    gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    gmsh::option::setNumber("Mesh.MeshSizeMin", 0.3 * size);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 12);  // elements per 2 pi of curvature
    gmsh::option::setNumber("Mesh.Algorithm3D", 1);               // Delaunay
    gmsh::option::setNumber("Mesh.Optimize", 1);
    gmsh::option::setNumber("Mesh.RandomSeed", 1);  // reproducible meshes
}

// Reads the linear tets of the current model into a TetMesh, renumbering nodes densely and
// orienting every tet positively. With `volumes` (Gmsh volume tag, region), the tets are read
// volume by volume and TetMesh::region says which volume each came from; without, all at once.
TetMesh extract_tets(const std::vector<std::pair<int, TetRegion>>& volumes = {}) {
    std::vector<std::size_t> node_tags;
    std::vector<double> coords, params;
    gmsh::model::mesh::getNodes(node_tags, coords, params, -1, -1, false, false);
    std::map<std::size_t, index_t> dense;
    TetMesh mesh;
    for (std::size_t i = 0; i < node_tags.size(); ++i) {
        dense[node_tags[i]] = static_cast<index_t>(mesh.nodes.size());
        mesh.nodes.push_back({coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]});
    }
    auto read_tets = [&](int volume) {
        std::vector<std::size_t> elem_tags, elem_nodes;
        gmsh::model::mesh::getElementsByType(4, elem_tags, elem_nodes, volume);  // 4 = 4-node tetrahedron
        for (std::size_t e = 0; e < elem_tags.size(); ++e) {
            std::array<index_t, 4> t{};
            for (int k = 0; k < 4; ++k) t[k] = dense.at(elem_nodes[4 * e + k]);
            if (tet_volume(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]], mesh.nodes[t[3]]) < 0)
                std::swap(t[1], t[2]);
            mesh.tets.push_back(t);
        }
        return elem_tags.size();
    };
    if (volumes.empty()) read_tets(-1);
    for (const auto& [volume, region] : volumes) mesh.region.insert(mesh.region.end(), read_tets(volume), region);
    // Drop nodes no tet uses (geometry points), keeping the order of the rest.
    std::vector<index_t> used(mesh.nodes.size(), -1);
    for (const auto& t : mesh.tets)
        for (index_t n : t) used[n] = 0;
    TetMesh out;
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
        if (used[i] == 0) {
            used[i] = static_cast<index_t>(out.nodes.size());
            out.nodes.push_back(mesh.nodes[i]);
        }
    for (auto t : mesh.tets) {
        for (auto& n : t) n = used[n];
        out.tets.push_back(t);
    }
    out.region = std::move(mesh.region);
    if (out.tets.empty()) throw std::runtime_error("Gmsh produced no tetrahedra");
    return out;
}

// Gmsh reports errors by throwing a non-standard exception; turn it into std::runtime_error
// with Gmsh's own message.
template <class F>
TetMesh with_gmsh(const char* what, F&& body) {
    GmshSession session(what);
    try {
        return body();
    } catch (const std::exception&) {
        throw;
    } catch (...) {
        std::string msg;
        try {
            gmsh::logger::getLastError(msg);
        } catch (...) {
        }
        throw std::runtime_error(fmt::format("Gmsh failed while {}: {}", what, msg.empty() ? "no message" : msg));
    }
}

}  // namespace

real_t fusiform_radius(const FusiformShape& s, real_t z) {
    const real_t u = std::sin(std::numbers::pi * std::clamp(z / s.length, 0.0, 1.0));
    return s.end_radius + (s.max_radius - s.end_radius) * std::pow(u, s.shape);
}

TetMesh mesh_fusiform(const FusiformShape& s, real_t size) {
    if (!(s.length > 0)) throw std::runtime_error(fmt::format("muscle length must be positive, got {}", s.length));
    if (!(s.end_radius > 0) || !(s.max_radius > s.end_radius))
        throw std::runtime_error(fmt::format("need 0 < end radius ({}) < maximum radius ({})", s.end_radius,
                                             s.max_radius));
    if (!(size > 0)) throw std::runtime_error(fmt::format("element size must be positive, got {}", size));
    if (!(s.tendon_origin >= 0) || !(s.tendon_insertion >= 0))
        throw std::runtime_error(fmt::format("tendon lengths must be zero or positive, got {} (origin) and {} (insertion)",
                                             s.tendon_origin, s.tendon_insertion));
    return with_gmsh("meshing the fusiform muscle", [&] {
    // Lofted through circular sections: smooth, capped by planar end discs.
    const int n_sections = 17;
    const real_t z0 = s.tendon_origin;  // the belly's origin-end disc
    std::vector<int> wires;
    for (int i = 0; i < n_sections; ++i) {
        const real_t z = s.length * i / (n_sections - 1);
        const int circle = gmsh::model::occ::addCircle(0, 0, z0 + z, fusiform_radius(s, z));
        wires.push_back(gmsh::model::occ::addCurveLoop({circle}));
    }
    gmsh::vectorpair solid;
    gmsh::model::occ::addThruSections(wires, solid, -1, true, false);
    if (!s.has_tendons()) {
        gmsh::model::occ::synchronize();
        set_mesh_options(size);
        gmsh::model::mesh::generate(3);
        return extract_tets();
    }
    // Tendon cylinders on the end discs, fragmented with the belly so that the junction discs
    // are shared faces: one conforming mesh, the fibres' end nodes shared with the tendon tets.
    gmsh::vectorpair belly;
    for (const auto& dt : solid)
        if (dt.first == 3) belly.push_back(dt);
    if (belly.size() != 1) throw std::runtime_error("the lofted belly is not one volume");
    gmsh::vectorpair tendons;
    std::vector<TetRegion> tendon_regions;
    if (s.tendon_origin > 0) {
        tendons.push_back({3, gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, s.tendon_origin, s.end_radius)});
        tendon_regions.push_back(TetRegion::origin_tendon);
    }
    if (s.tendon_insertion > 0) {
        tendons.push_back(
            {3, gmsh::model::occ::addCylinder(0, 0, z0 + s.length, 0, 0, s.tendon_insertion, s.end_radius)});
        tendon_regions.push_back(TetRegion::insertion_tendon);
    }
    gmsh::vectorpair fragments;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::fragment(belly, tendons, fragments, map);
    gmsh::model::occ::synchronize();
    // map[i]: what input i (the belly, then each tendon) became; each stays one volume.
    std::vector<std::pair<int, TetRegion>> volumes;
    for (std::size_t i = 0; i < map.size(); ++i) {
        const TetRegion region = i == 0 ? TetRegion::belly : tendon_regions.at(i - 1);
        if (map[i].size() != 1 || map[i][0].first != 3)
            throw std::runtime_error("joining the tendons to the belly did not give one volume per tissue");
        volumes.emplace_back(map[i][0].second, region);
    }
    set_mesh_options(size);
    gmsh::model::mesh::generate(3);
    return extract_tets(volumes);
    });
}

TetMesh mesh_closed_surface(const std::vector<Point>& vertices,
                            const std::vector<std::array<index_t, 3>>& triangles, real_t size) {
    if (triangles.empty()) throw std::runtime_error("the surface has no triangles");
    // Closed and manifold: every edge is shared by exactly two triangles, with opposite directions.
    std::map<std::pair<index_t, index_t>, int> edges;
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) edges[{t[k], t[(k + 1) % 3]}] += 1;
    for (const auto& [e, n] : edges) {
        const auto it = edges.find({e.second, e.first});
        if (n != 1 || it == edges.end() || it->second != 1)
            throw std::runtime_error(fmt::format(
                "the surface is not closed and consistently oriented: edge between vertices {} and {} is used "
                "{} time(s) in this direction and {} in the other",
                e.first, e.second, n, it == edges.end() ? 0 : it->second));
    }
    return with_gmsh("meshing the closed surface", [&] {
    const int surf = gmsh::model::addDiscreteEntity(2);
    std::vector<std::size_t> tags(vertices.size());
    std::vector<double> coords;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        tags[i] = i + 1;
        coords.insert(coords.end(), vertices[i].begin(), vertices[i].end());
    }
    gmsh::model::mesh::addNodes(2, surf, tags, coords);
    std::vector<std::size_t> tri_tags(triangles.size()), tri_nodes;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        tri_tags[i] = i + 1;
        for (int k = 0; k < 3; ++k) tri_nodes.push_back(static_cast<std::size_t>(triangles[i][k]) + 1);
    }
    gmsh::model::mesh::addElementsByType(surf, 2, tri_tags, tri_nodes);  // 2 = 3-node triangle
    // Reparametrise the discrete surface so it can be remeshed at the requested size.
    gmsh::model::mesh::classifySurfaces(40 * std::numbers::pi / 180, true, true, std::numbers::pi);
    gmsh::model::mesh::createGeometry();
    std::vector<std::pair<int, int>> surfaces;
    gmsh::model::getEntities(surfaces, 2);
    std::vector<int> surface_tags;
    for (const auto& [dim, tag] : surfaces) surface_tags.push_back(tag);
    const int loop = gmsh::model::geo::addSurfaceLoop(surface_tags);
    gmsh::model::geo::addVolume({loop});
    gmsh::model::geo::synchronize();
    set_mesh_options(size);
    try {
        gmsh::model::mesh::generate(3);
    } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("Gmsh could not mesh the volume (self-intersecting surface?): {}", e.what()));
    }
    return extract_tets();
    });
}

}  // namespace myodyn::build

namespace myodyn::build {

TetMesh mesh_sphere(const Point& c, real_t radius, real_t size) {
    if (!(radius > 0)) throw std::runtime_error(fmt::format("sphere radius must be positive, got {}", radius));
    return with_gmsh("meshing a sphere", [&] {
        gmsh::model::occ::addSphere(c[0], c[1], c[2], radius);
        gmsh::model::occ::synchronize();
        set_mesh_options(size);
        gmsh::model::mesh::generate(3);
        return extract_tets();
    });
}

}  // namespace myodyn::build
