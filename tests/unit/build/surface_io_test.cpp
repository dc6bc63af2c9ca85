// Unit tests of build/surface_io: the same closed, outward-oriented box read from STL (ASCII and
// binary), OBJ, VTP and legacy VTK gives the same 8 vertices and 12 triangles; bad files are
// clear errors naming the file (and line for text formats); open surfaces are detected.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "build/surface_io.hpp"
#include "support/decks.hpp"

namespace myodyn::build {
namespace {

// A 10 x 20 x 30 box: 8 corners, 6 quads (outward, counter-clockwise seen from outside).
const Point k_corner[8] = {{0, 0, 0}, {10, 0, 0}, {10, 20, 0}, {0, 20, 0}, {0, 0, 30}, {10, 0, 30}, {10, 20, 30}, {0, 20, 30}};
const int k_quad[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

std::string dir() {
    static const std::string d = test::temp_dir("surface_io");
    return d;
}

void expect_box(const TriangleSurface& s) {
    EXPECT_EQ(s.vertices.size(), 8u);
    EXPECT_EQ(s.triangles.size(), 12u);
    EXPECT_EQ(check_closed(s), "");
    // Enclosed volume by the divergence theorem: 10 x 20 x 30 (positive: outward orientation).
    double v = 0;
    for (const auto& t : s.triangles) {
        const Point& a = s.vertices[t[0]];
        const Point& b = s.vertices[t[1]];
        const Point& c = s.vertices[t[2]];
        v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
    }
    EXPECT_NEAR(v, 6000.0, 1e-9);
}

TEST(SurfaceIo, ObjWithQuadsAndSlashes) {
    std::string obj = "# box\n";
    for (const auto& p : k_corner) obj += fmt::format("v {} {} {}\n", p[0], p[1], p[2]);
    obj += "vn 0 0 1\n";
    for (const auto& q : k_quad) obj += fmt::format("f {}//1 {}//1 {}//1 {}//1\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
    test::write_file(dir() + "/box.obj", obj);
    expect_box(read_surface(dir() + "/box.obj"));
}

TEST(SurfaceIo, AsciiAndBinaryStlMergeRepeatedVertices) {
    std::string stl = "solid box\n";
    std::string bin(80, ' ');
    const std::uint32_t n = 12;
    bin.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& q : k_quad) {
        const int tris[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
        for (const auto& t : tris) {
            stl += " facet normal 0 0 0\n  outer loop\n";
            const float normal[3] = {0, 0, 0};
            bin.append(reinterpret_cast<const char*>(normal), 12);
            for (int k : t) {
                stl += fmt::format("   vertex {} {} {}\n", k_corner[k][0], k_corner[k][1], k_corner[k][2]);
                const float c[3] = {static_cast<float>(k_corner[k][0]), static_cast<float>(k_corner[k][1]),
                                    static_cast<float>(k_corner[k][2])};
                bin.append(reinterpret_cast<const char*>(c), 12);
            }
            stl += "  endloop\n endfacet\n";
            bin.append(2, '\0');
        }
    }
    stl += "endsolid box\n";
    test::write_file(dir() + "/box.stl", stl);
    test::write_file(dir() + "/box_bin.STL", bin);
    expect_box(read_surface(dir() + "/box.stl"));
    expect_box(read_surface(dir() + "/box_bin.STL"));
}

TEST(SurfaceIo, VtpAndLegacyVtkPolyData) {
    std::string pts, conn, offs, legacy_polys;
    for (const auto& p : k_corner) pts += fmt::format("{} {} {} ", p[0], p[1], p[2]);
    int off = 0;
    for (const auto& q : k_quad) {
        conn += fmt::format("{} {} {} {} ", q[0], q[1], q[2], q[3]);
        offs += fmt::format("{} ", off += 4);
        legacy_polys += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
    }
    test::write_file(dir() + "/box.vtp",
                     "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
                     "<Piece NumberOfPoints=\"8\" NumberOfPolys=\"6\">\n<Points>\n"
                     "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">" +
                         pts +
                         "</DataArray>\n</Points>\n<Polys>\n"
                         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" +
                         conn + "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offs +
                         "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    expect_box(read_surface(dir() + "/box.vtp"));
    test::write_file(dir() + "/box.vtk", "# vtk DataFile Version 3.0\nbox\nASCII\nDATASET POLYDATA\nPOINTS 8 double\n" + pts +
                                             "\nPOLYGONS 6 30\n" + legacy_polys);
    expect_box(read_surface(dir() + "/box.vtk"));
}

std::string error_of(const std::string& path) {
    try {
        read_surface(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(SurfaceIo, BadFilesNameTheFileAndLine) {
    test::write_file(dir() + "/bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    const std::string obj = error_of(dir() + "/bad.obj");
    EXPECT_NE(obj.find("bad.obj:4"), std::string::npos) << obj;
    EXPECT_NE(obj.find("out of range"), std::string::npos) << obj;
    test::write_file(dir() + "/bad.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zero\n");
    const std::string stl = error_of(dir() + "/bad.stl");
    EXPECT_NE(stl.find("bad.stl:4"), std::string::npos) << stl;
    EXPECT_NE(stl.find("'zero' is not a number"), std::string::npos) << stl;
    test::write_file(dir() + "/x.ply", "ply\n");
    EXPECT_NE(error_of(dir() + "/x.ply").find("unknown surface format"), std::string::npos);
    EXPECT_NE(error_of(dir() + "/missing.stl").find("cannot open"), std::string::npos);
    test::write_file(dir() + "/appended.vtp", "<VTKFile type=\"PolyData\"><PolyData><Piece><Points><DataArray "
                                              "type=\"Float32\" format=\"appended\" offset=\"0\"/></Points>"
                                              "</Piece></PolyData></VTKFile>");
    EXPECT_NE(error_of(dir() + "/appended.vtp").find("ascii"), std::string::npos) << error_of(dir() + "/appended.vtp");
}

TEST(SurfaceIo, OpenAndInconsistentSurfacesAreDetected) {
    TriangleSurface s;
    s.vertices.assign(std::begin(k_corner), std::end(k_corner));
    for (const auto& q : k_quad) {
        s.triangles.push_back({static_cast<index_t>(q[0]), static_cast<index_t>(q[1]), static_cast<index_t>(q[2])});
        s.triangles.push_back({static_cast<index_t>(q[0]), static_cast<index_t>(q[2]), static_cast<index_t>(q[3])});
    }
    EXPECT_EQ(check_closed(s), "");
    TriangleSurface open = s;
    open.triangles.pop_back();
    EXPECT_NE(check_closed(open).find("not closed"), std::string::npos);
    TriangleSurface flipped = s;
    std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
    EXPECT_NE(check_closed(flipped), "");
}

TriangleSurface box_surface(Point shift) {
    TriangleSurface s;
    for (const Point& c : k_corner) s.vertices.push_back({c[0] + shift[0], c[1] + shift[1], c[2] + shift[2]});
    for (const auto& q : k_quad) {
        s.triangles.push_back({static_cast<index_t>(q[0]), static_cast<index_t>(q[1]), static_cast<index_t>(q[2])});
        s.triangles.push_back({static_cast<index_t>(q[0]), static_cast<index_t>(q[2]), static_cast<index_t>(q[3])});
    }
    return s;
}

TriangleSurface merged(const TriangleSurface& a, const TriangleSurface& b) {
    TriangleSurface s = a;
    const auto off = static_cast<index_t>(a.vertices.size());
    s.vertices.insert(s.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (const auto& t : b.triangles) s.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
    return s;
}

// A UV sphere of radius r: closed, outward, no crossings; n_lat x n_lon quads split in two.
TriangleSurface sphere(real_t r, int n_lat, int n_lon) {
    TriangleSurface s;
    s.vertices.push_back({0, 0, r});
    for (int i = 1; i < n_lat; ++i)
        for (int j = 0; j < n_lon; ++j) {
            const double th = M_PI * i / n_lat, ph = 2 * M_PI * j / n_lon;
            s.vertices.push_back({r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)});
        }
    s.vertices.push_back({0, 0, -r});
    const auto ring = [&](int i, int j) { return static_cast<index_t>(1 + (i - 1) * n_lon + (j % n_lon)); };
    const auto south = static_cast<index_t>(s.vertices.size() - 1);
    for (int j = 0; j < n_lon; ++j) s.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < n_lat; ++i)
        for (int j = 0; j < n_lon; ++j) {
            s.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            s.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    for (int j = 0; j < n_lon; ++j) s.triangles.push_back({south, ring(n_lat - 1, j + 1), ring(n_lat - 1, j)});
    return s;
}

TEST(SurfaceIo, SelfIntersectingSurfacesAreDetected) {
    // A fine sphere (3,200 triangles) is closed and does not cross itself.
    const TriangleSurface ball = sphere(20, 40, 40);
    EXPECT_EQ(check_closed(ball), "");
    // Two disjoint boxes: each closed, no crossing.
    EXPECT_EQ(check_closed(merged(box_surface({0, 0, 0}), box_surface({50, 0, 0}))), "");
    // Two boxes that overlap: every edge is still shared by two opposite triangles, so only the
    // crossing test can tell. The first box's x = 10 face is cut by the second's faces.
    const std::string both = check_closed(merged(box_surface({0, 0, 0}), box_surface({5, 5, 5})));
    EXPECT_NE(both.find("intersects itself"), std::string::npos) << both;
    // A sphere with one vertex pulled through the far side: its fan pierces the opposite cap.
    TriangleSurface dented = ball;
    dented.vertices[0] = {0.5, 0.3, -25};
    const std::string dent = check_self_intersection(dented);
    EXPECT_NE(dent.find("intersects itself"), std::string::npos) << dent;
    // Touching along a shared vertex only (two tetrahedra joined tip to tip) is not a crossing.
    TriangleSurface tips;
    tips.vertices = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}, {0, 0, 20}, {10, 0, 20}, {0, 10, 20}};
    tips.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {4, 5, 6}, {4, 3, 5}, {5, 3, 6}, {6, 3, 4}};
    EXPECT_EQ(check_self_intersection(tips), "");
}

}  // namespace
}  // namespace myodyn::build
