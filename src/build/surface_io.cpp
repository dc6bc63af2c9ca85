#include "build/surface_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace myodyn::build {

namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& msg) {
    if (line == 0) throw std::runtime_error(fmt::format("{}: {}", path, msg));
    throw std::runtime_error(fmt::format("{}:{}: {}", path, line, msg));
}

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, 0, "cannot open the surface file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

real_t number(const std::string& path, std::size_t line, const std::string& tok) {
    try {
        std::size_t used = 0;
        const real_t v = std::stod(tok, &used);
        if (used == tok.size()) return v;
    } catch (const std::exception&) {
    }
    fail(path, line, fmt::format("'{}' is not a number", tok));
}

// Merges vertices with identical coordinates (STL repeats them per facet).
struct VertexPool {
    std::map<Point, index_t> index;
    TriangleSurface* out;
    index_t add(const Point& p) {
        const auto [it, fresh] = index.emplace(p, static_cast<index_t>(out->vertices.size()));
        if (fresh) out->vertices.push_back(p);
        return it->second;
    }
};

void add_triangle(TriangleSurface& s, index_t a, index_t b, index_t c) {
    if (a == b || b == c || a == c) return;  // degenerate facet (e.g. merged coincident corners)
    s.triangles.push_back({a, b, c});
}

TriangleSurface read_stl_binary(const std::string& path, const std::string& bytes) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() != 84 + 50 * static_cast<std::size_t>(n))
        fail(path, 0, fmt::format("binary STL with {} facets should have {} bytes, has {}", n, 84 + 50 * std::size_t{n},
                                  bytes.size()));
    TriangleSurface s;
    VertexPool pool{{}, &s};
    for (std::uint32_t f = 0; f < n; ++f) {
        const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(f) + 12;  // skip the normal
        index_t v[3];
        for (int k = 0; k < 3; ++k) {
            float c[3];
            std::memcpy(c, rec + 12 * k, 12);
            v[k] = pool.add({c[0], c[1], c[2]});
        }
        add_triangle(s, v[0], v[1], v[2]);
    }
    return s;
}

TriangleSurface read_stl_ascii(const std::string& path, const std::string& text) {
    TriangleSurface s;
    VertexPool pool{{}, &s};
    std::istringstream in(text);
    std::string line;
    std::size_t ln = 0;
    std::vector<index_t> loop;
    bool in_loop = false;
    while (std::getline(in, line)) {
        ++ln;
        std::istringstream ls(line);
        std::string word;
        if (!(ls >> word)) continue;
        word = lower(word);
        if (word == "outer") {
            in_loop = true;
            loop.clear();
        } else if (word == "vertex") {
            if (!in_loop) fail(path, ln, "'vertex' outside an 'outer loop'");
            std::string t[3];
            if (!(ls >> t[0] >> t[1] >> t[2])) fail(path, ln, "a vertex needs three coordinates");
            loop.push_back(pool.add({number(path, ln, t[0]), number(path, ln, t[1]), number(path, ln, t[2])}));
        } else if (word == "endloop") {
            if (loop.size() < 3) fail(path, ln, fmt::format("a facet with {} vertices", loop.size()));
            for (std::size_t k = 1; k + 1 < loop.size(); ++k) add_triangle(s, loop[0], loop[k], loop[k + 1]);
            in_loop = false;
        }
    }
    if (in_loop) fail(path, ln, "the file ends inside a facet");
    return s;
}

// Whether the bytes are a binary STL: the size matches the facet count (ASCII files that begin
// with "solid" and binary files whose header happens to begin with it are both common).
bool is_binary_stl(const std::string& bytes) {
    if (bytes.size() < 84) return false;
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    return bytes.size() == 84 + 50 * static_cast<std::size_t>(n);
}

// Whitespace-separated numbers of an XML element's text.
std::vector<real_t> numbers_in(const std::string& path, const std::string& text) {
    std::vector<real_t> out;
    std::istringstream in(text);
    std::string tok;
    while (in >> tok) out.push_back(number(path, 0, tok));
    return out;
}

// The text of the first <DataArray ... Name="name"> inside `scope`, or of the first DataArray
// when name is empty. Only format="ascii" arrays are read.
std::string data_array(const std::string& path, const std::string& scope, const std::string& name) {
    std::size_t pos = 0;
    while ((pos = scope.find("<DataArray", pos)) != std::string::npos) {
        const std::size_t close = scope.find('>', pos);
        if (close == std::string::npos) fail(path, 0, "unterminated <DataArray");
        const std::string tag = scope.substr(pos, close - pos);
        if (name.empty() || tag.find("Name=\"" + name + "\"") != std::string::npos) {
            if (tag.find("format=\"ascii\"") == std::string::npos)
                fail(path, 0, fmt::format("DataArray {} is not format=\"ascii\" (binary and appended VTP data are not "
                                          "read; save the file with ASCII data)",
                                          name.empty() ? "Points" : name));
            const std::size_t end = scope.find("</DataArray>", close);
            if (end == std::string::npos) fail(path, 0, "unterminated DataArray");
            return scope.substr(close + 1, end - close - 1);
        }
        pos = close;
    }
    fail(path, 0, fmt::format("no DataArray {}", name));
}

std::string element(const std::string& path, const std::string& xml, const std::string& tag) {
    const std::size_t a = xml.find("<" + tag);
    const std::size_t b = xml.find("</" + tag + ">");
    if (a == std::string::npos || b == std::string::npos || b < a) fail(path, 0, fmt::format("no <{}> element", tag));
    return xml.substr(a, b - a);
}

void add_polygons(const std::string& path, TriangleSurface& s, const std::vector<real_t>& conn,
                  const std::vector<real_t>& offsets) {
    std::size_t start = 0;
    for (real_t off : offsets) {
        const auto end = static_cast<std::size_t>(off);
        if (end > conn.size() || end < start + 3) fail(path, 0, "a polygon with fewer than 3 points or bad offsets");
        for (std::size_t k = start; k < end; ++k)
            if (conn[k] < 0 || conn[k] >= static_cast<real_t>(s.vertices.size()))
                fail(path, 0, fmt::format("point index {} is out of range", conn[k]));
        for (std::size_t k = start + 1; k + 1 < end; ++k)
            add_triangle(s, static_cast<index_t>(conn[start]), static_cast<index_t>(conn[k]),
                         static_cast<index_t>(conn[k + 1]));
        start = end;
    }
}

}  // namespace

TriangleSurface read_stl(const std::string& path) {
    const std::string bytes = read_all(path);
    TriangleSurface s = is_binary_stl(bytes) ? read_stl_binary(path, bytes) : read_stl_ascii(path, bytes);
    if (s.triangles.empty()) fail(path, 0, "no facets");
    return s;
}

TriangleSurface read_obj(const std::string& path) {
    std::ifstream in(path);
    if (!in) fail(path, 0, "cannot open the surface file");
    TriangleSurface s;
    std::string line;
    std::size_t ln = 0;
    while (std::getline(in, line)) {
        ++ln;
        std::istringstream ls(line);
        std::string word;
        if (!(ls >> word)) continue;
        if (word == "v") {
            std::string t[3];
            if (!(ls >> t[0] >> t[1] >> t[2])) fail(path, ln, "a vertex needs three coordinates");
            s.vertices.push_back({number(path, ln, t[0]), number(path, ln, t[1]), number(path, ln, t[2])});
        } else if (word == "f") {
            std::vector<index_t> poly;
            std::string tok;
            while (ls >> tok) {
                const std::string idx = tok.substr(0, tok.find('/'));  // v, v/vt, v//vn, v/vt/vn
                const real_t v = number(path, ln, idx);
                const long n = static_cast<long>(v);
                const long count = static_cast<long>(s.vertices.size());
                const long k = n > 0 ? n - 1 : count + n;  // negative: relative to the end
                if (n == 0 || k < 0 || k >= count) fail(path, ln, fmt::format("vertex index {} is out of range", tok));
                poly.push_back(static_cast<index_t>(k));
            }
            if (poly.size() < 3) fail(path, ln, "a face needs at least three vertices");
            for (std::size_t k = 1; k + 1 < poly.size(); ++k) add_triangle(s, poly[0], poly[k], poly[k + 1]);
        }
    }
    if (s.triangles.empty()) fail(path, 0, "no faces");
    return s;
}

TriangleSurface read_vtp(const std::string& path) {
    const std::string xml = read_all(path);
    if (xml.find("type=\"PolyData\"") == std::string::npos) fail(path, 0, "not a VTK PolyData file (type=\"PolyData\")");
    if (xml.find("<AppendedData") != std::string::npos && xml.find("format=\"appended\"") != std::string::npos)
        fail(path, 0, "appended (binary) VTP data are not read; save the file with ASCII data arrays");
    TriangleSurface s;
    const std::vector<real_t> p = numbers_in(path, data_array(path, element(path, xml, "Points"), ""));
    if (p.size() % 3 != 0) fail(path, 0, "the Points array does not hold 3 coordinates per point");
    for (std::size_t i = 0; i < p.size(); i += 3) s.vertices.push_back({p[i], p[i + 1], p[i + 2]});
    const std::string polys = element(path, xml, "Polys");
    add_polygons(path, s, numbers_in(path, data_array(path, polys, "connectivity")),
                 numbers_in(path, data_array(path, polys, "offsets")));
    if (s.triangles.empty()) fail(path, 0, "no polygons");
    return s;
}

TriangleSurface read_legacy_vtk(const std::string& path) {
    std::ifstream in(path);
    if (!in) fail(path, 0, "cannot open the surface file");
    TriangleSurface s;
    std::string line;
    std::size_t ln = 0;
    bool ascii = false, polydata = false;
    std::vector<std::string> words;
    std::vector<std::size_t> word_line;
    while (std::getline(in, line)) {
        ++ln;
        if (ln <= 2) continue;  // version line, title
        std::istringstream ls(line);
        std::string w;
        while (ls >> w) {
            words.push_back(w);
            word_line.push_back(ln);
        }
    }
    std::size_t i = 0;
    auto next = [&](const char* what) -> const std::string& {
        if (i >= words.size()) fail(path, ln, fmt::format("the file ends before {}", what));
        return words[i++];
    };
    auto integer = [&](const char* what) {
        const std::string& t = next(what);
        return static_cast<long>(number(path, word_line[i - 1], t));
    };
    while (i < words.size()) {
        const std::string w = lower(words[i++]);
        if (w == "ascii") ascii = true;
        else if (w == "binary") fail(path, word_line[i - 1], "binary legacy VTK is not read; save it as ASCII");
        else if (w == "dataset") polydata = lower(next("the dataset type")) == "polydata";
        else if (w == "points") {
            const long n = integer("the point count");
            next("the point type");
            for (long k = 0; k < n; ++k) {
                Point p{};
                for (auto& c : p) c = number(path, word_line[i], next("a coordinate"));
                s.vertices.push_back(p);
            }
        } else if (w == "polygons" || w == "triangle_strips") {
            const bool strips = w == "triangle_strips";
            const long n = integer("the polygon count");
            integer("the list size");
            for (long k = 0; k < n; ++k) {
                const long m = integer("a polygon size");
                std::vector<index_t> poly;
                for (long j = 0; j < m; ++j) {
                    const long v = integer("a point index");
                    if (v < 0 || v >= static_cast<long>(s.vertices.size()))
                        fail(path, word_line[i - 1], fmt::format("point index {} is out of range", v));
                    poly.push_back(static_cast<index_t>(v));
                }
                if (strips) {
                    for (std::size_t j = 0; j + 2 < poly.size(); ++j)
                        j % 2 == 0 ? add_triangle(s, poly[j], poly[j + 1], poly[j + 2])
                                   : add_triangle(s, poly[j + 1], poly[j], poly[j + 2]);
                } else {
                    for (std::size_t j = 1; j + 1 < poly.size(); ++j) add_triangle(s, poly[0], poly[j], poly[j + 1]);
                }
            }
        } else if (w == "point_data" || w == "cell_data") {
            break;  // attributes are not needed
        }
    }
    if (!ascii) fail(path, 2, "not an ASCII legacy VTK file");
    if (!polydata) fail(path, 0, "not a POLYDATA dataset");
    if (s.triangles.empty()) fail(path, 0, "no polygons");
    return s;
}

TriangleSurface read_surface(const std::string& path) {
    const std::size_t dot = path.find_last_of('.');
    const std::string ext = dot == std::string::npos ? "" : lower(path.substr(dot + 1));
    if (ext == "stl") return read_stl(path);
    if (ext == "obj") return read_obj(path);
    if (ext == "vtp") return read_vtp(path);
    if (ext == "vtk") return read_legacy_vtk(path);
    fail(path, 0, "unknown surface format: use .stl, .obj, .vtp or .vtk");
}

std::string check_closed(const TriangleSurface& s) {
    std::map<std::pair<index_t, index_t>, int> directed;
    for (const auto& t : s.triangles)
        for (int k = 0; k < 3; ++k) ++directed[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
    std::size_t open = 0, flipped = 0;
    for (const auto& [e, n] : directed) {
        const auto it = directed.find({e.second, e.first});
        const int back = it == directed.end() ? 0 : it->second;
        if (n > 1) ++flipped;
        else if (back == 0) ++open;
    }
    if (open > 0) return fmt::format("the surface is not closed: {} edge(s) belong to one triangle only", open);
    if (flipped > 0)
        return fmt::format("the surface is not consistently oriented or not manifold: {} edge(s) are traversed twice in "
                           "the same direction",
                           flipped);
    return check_self_intersection(s);
}

namespace {

using Vec = std::array<real_t, 3>;
Vec sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
real_t dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Does the open segment p-q cross the interior of triangle (a, b, c)? Möller-Trumbore with the
// end points and the triangle's boundary excluded by a relative margin, so that triangles that
// only touch along a shared vertex or edge, or within round-off of each other, do not count.
bool segment_crosses_triangle(const Point& p, const Point& q, const Point& a, const Point& b, const Point& c,
                              Point& hit) {
    constexpr real_t eps = 1e-9;
    const Vec d = sub(q, p), e1 = sub(b, a), e2 = sub(c, a);
    const Vec h = cross(d, e2);
    const real_t det = dot(e1, h);
    const real_t scale = std::sqrt(dot(d, d) * dot(e1, e1) * dot(e2, e2));
    if (!(std::fabs(det) > eps * scale)) return false;  // parallel or coplanar: not a crossing
    const Vec s = sub(p, a);
    const real_t u = dot(s, h) / det;
    if (u <= eps || u >= 1 - eps) return false;
    const Vec qv = cross(s, e1);
    const real_t v = dot(d, qv) / det;
    if (v <= eps || u + v >= 1 - eps) return false;
    const real_t t = dot(e2, qv) / det;
    if (t <= eps || t >= 1 - eps) return false;
    hit = {p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]};
    return true;
}

}  // namespace

std::string check_self_intersection(const TriangleSurface& s) {
    const std::size_t n = s.triangles.size();
    if (n < 2) return {};
    // Broad phase: a uniform grid of the triangles' bounding boxes, cell = mean box size.
    std::vector<std::array<real_t, 6>> box(n);
    Point lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    real_t mean_size = 0;
    for (std::size_t t = 0; t < n; ++t) {
        auto& b = box[t];
        b = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
        for (index_t v : s.triangles[t])
            for (std::size_t j = 0; j < 3; ++j) {
                const real_t x = s.vertices[static_cast<std::size_t>(v)][j];
                b[j] = std::min(b[j], x);
                b[j + 3] = std::max(b[j + 3], x);
            }
        for (std::size_t j = 0; j < 3; ++j) {
            lo[j] = std::min(lo[j], b[j]);
            hi[j] = std::max(hi[j], b[j + 3]);
            mean_size += (b[j + 3] - b[j]) / (3.0 * static_cast<real_t>(n));
        }
    }
    const real_t cell = std::max(mean_size, 1e-12 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300}));
    std::array<std::int64_t, 3> dims{};
    for (std::size_t j = 0; j < 3; ++j)
        dims[j] = std::clamp<std::int64_t>(static_cast<std::int64_t>((hi[j] - lo[j]) / cell) + 1, 1, 512);
    auto cell_of = [&](real_t x, std::size_t j) {
        const auto k = static_cast<std::int64_t>((x - lo[j]) / (hi[j] - lo[j] + 1e-300) * static_cast<real_t>(dims[j]));
        return std::clamp<std::int64_t>(k, 0, dims[j] - 1);
    };
    std::vector<std::pair<std::int64_t, std::uint32_t>> entries;  // (cell, triangle)
    for (std::size_t t = 0; t < n; ++t) {
        const auto& b = box[t];
        for (std::int64_t i = cell_of(b[0], 0); i <= cell_of(b[3], 0); ++i)
            for (std::int64_t j = cell_of(b[1], 1); j <= cell_of(b[4], 1); ++j)
                for (std::int64_t k = cell_of(b[2], 2); k <= cell_of(b[5], 2); ++k)
                    entries.emplace_back((i * dims[1] + j) * dims[2] + k, static_cast<std::uint32_t>(t));
    }
    std::sort(entries.begin(), entries.end());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::size_t i = 0; i < entries.size();) {
        std::size_t j = i;
        while (j < entries.size() && entries[j].first == entries[i].first) ++j;
        for (std::size_t a = i; a < j; ++a)
            for (std::size_t b = a + 1; b < j; ++b) {
                const auto ta = entries[a].second, tb = entries[b].second;
                const auto& ba = box[ta];
                const auto& bb = box[tb];
                bool overlap = true;
                for (std::size_t k = 0; k < 3; ++k) overlap = overlap && ba[k] <= bb[k + 3] && bb[k] <= ba[k + 3];
                if (overlap) pairs.emplace_back(std::min(ta, tb), std::max(ta, tb));
            }
        i = j;
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    // Narrow phase. Triangles sharing an edge are neighbours; sharing one vertex, they can only
    // cross through the edges opposite that vertex; otherwise any edge of one may cross the other.
    std::size_t crossing = 0;
    std::uint32_t first_a = 0, first_b = 0;
    Point first_hit{};
    for (const auto& [ta, tb] : pairs) {
        const auto& A = s.triangles[ta];
        const auto& B = s.triangles[tb];
        int shared = 0;
        for (index_t va : A)
            for (index_t vb : B) shared += va == vb ? 1 : 0;
        if (shared >= 2) continue;
        const auto P = [&](index_t v) -> const Point& { return s.vertices[static_cast<std::size_t>(v)]; };
        bool hit = false;
        Point where{};
        auto edges_of_cross = [&](const std::array<index_t, 3>& X, const std::array<index_t, 3>& Y) {
            for (std::size_t k = 0; k < 3 && !hit; ++k) {
                const index_t p = X[k], q = X[(k + 1) % 3];
                if (shared == 1 && (std::find(Y.begin(), Y.end(), p) != Y.end() || std::find(Y.begin(), Y.end(), q) != Y.end()))
                    continue;  // an edge from the shared vertex meets Y's plane only there
                hit = segment_crosses_triangle(P(p), P(q), P(Y[0]), P(Y[1]), P(Y[2]), where);
            }
        };
        edges_of_cross(A, B);
        edges_of_cross(B, A);
        if (hit) {
            if (crossing == 0) {
                first_a = ta;
                first_b = tb;
                first_hit = where;
            }
            ++crossing;
        }
    }
    if (crossing == 0) return {};
    return fmt::format("the surface intersects itself: {} pair(s) of triangles cross, e.g. triangles {} and {} (1-based, "
                       "in file order) near ({:.6g}, {:.6g}, {:.6g})",
                       crossing, first_a + 1, first_b + 1, first_hit[0], first_hit[1], first_hit[2]);
}

}  // namespace myodyn::build
