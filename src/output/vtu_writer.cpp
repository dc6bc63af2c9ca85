#include "output/vtu_writer.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string_view>
#include <variant>

#include <fmt/format.h>
#include <omp.h>
#include <zlib.h>

#include "element/truss_muscle.hpp"
#include "output/derived.hpp"
#include "solver/element_dispatch.hpp"

namespace myodyn::output {

namespace {

constexpr std::size_t k_block_bytes = 1 << 18;  // uncompressed bytes per zlib block
constexpr int k_vtk_line = 3, k_vtk_tetra = 10, k_vtk_hexahedron = 12, k_vtk_wedge = 13, k_vtk_pyramid = 14;

// VTK cell of an 8-slot solid: a hexahedron, or the shape of a degenerate one. The wedge
// N1 N2 N3 N4 N5 N5 N6 N6 has the triangles (N1 N2 N5) and (N4 N3 N6): VTK wedge (N1 N2 N5 N4 N3 N6),
// first triangle's normal pointing away from the second; the pyramid N1..N4 N5 N5 N5 N5: VTK
// pyramid (N1 N2 N3 N4 N5). Other degenerate forms stay hexahedra with repeated points.
int hex_cell(const index_t* n, index_t out[8], int& count) {
    if (n[4] == n[5] && n[6] == n[7] && n[4] != n[6]) {
        const index_t w[6] = {n[0], n[1], n[4], n[3], n[2], n[6]};
        std::copy_n(w, 6, out);
        count = 6;
        return k_vtk_wedge;
    }
    if (n[4] == n[5] && n[5] == n[6] && n[6] == n[7]) {
        std::copy_n(n, 5, out);
        count = 5;
        return k_vtk_pyramid;
    }
    std::copy_n(n, 8, out);
    count = 8;
    return k_vtk_hexahedron;
}
constexpr auto k_muscle_fields = static_cast<std::size_t>(element::k_muscle_fields);  // BlockState::muscle columns
constexpr std::ptrdiff_t k_parallel_elements = 16384;  // fill loops run in parallel above this size

template <class T>
void append_raw(std::string& raw, const T& v) {
    raw.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// How a block is compressed.
enum class Coding {
    lz77,    // zlib level 1: the static integer arrays (ids and connectivity repeat byte patterns)
    rle,     // Z_RLE: runs, then Huffman codes of the bytes
    stored,  // level 0: a zlib stream of stored blocks (a copy and a checksum)
};

// A zlib stream kept per thread and coding: deflateReset instead of compress2 avoids allocating
// and clearing the compressor's tables (about 400 kB) for every block.
class Deflater {
public:
    explicit Deflater(Coding c) {
        const int level = c == Coding::stored ? 0 : Z_BEST_SPEED;
        ok_ = deflateInit2(&z_, level, Z_DEFLATED, 15, 8, c == Coding::rle ? Z_RLE : Z_DEFAULT_STRATEGY) == Z_OK;
    }
    ~Deflater() { deflateEnd(&z_); }
    Deflater(const Deflater&) = delete;
    Deflater& operator=(const Deflater&) = delete;
    // Compresses in[0, n) into out[0, capacity) as one zlib stream; its size, 0 on failure.
    std::size_t compress(const char* in, std::size_t n, char* out, std::size_t capacity) {
        if (!ok_ || deflateReset(&z_) != Z_OK) return 0;
        z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in));
        z_.avail_in = static_cast<uInt>(n);
        z_.next_out = reinterpret_cast<Bytef*>(out);
        z_.avail_out = static_cast<uInt>(capacity);
        return deflate(&z_, Z_FINISH) == Z_STREAM_END ? z_.total_out : 0;
    }

private:
    z_stream z_{};
    bool ok_ = false;
};

Deflater& deflater_of(Coding c) {
    thread_local Deflater lz77(Coding::lz77), rle(Coding::rle), stored(Coding::stored);
    return c == Coding::lz77 ? lz77 : c == Coding::rle ? rle : stored;
}

// The coding of a block of state data. Measured on the stresses of a loaded 1M-tet block: LZ77
// (level 1) wrote the same size as Z_RLE (within 0.1 %) at a third of its speed, 40 MB/s against
// 120 MB/s, because floating-point data hold hardly any repeated strings; what Huffman codes save
// is given by the bytes' order-0 entropy (within 0.5 % of zlib's result), which a histogram gives
// at 3 GB/s. A block whose entropy is above 90 % of its size (noisy mantissas) is stored instead:
// at most 10 % larger, ten times faster. Runs of zeros and other skewed data go to Z_RLE.
Coding coding_of(const char* in, std::size_t n) {
    const auto* p = reinterpret_cast<const unsigned char*>(in);
    std::uint32_t h[4][256] = {};  // four histograms: independent increments
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        ++h[0][p[i]];
        ++h[1][p[i + 1]];
        ++h[2][p[i + 2]];
        ++h[3][p[i + 3]];
    }
    for (; i < n; ++i) ++h[0][p[i]];
    double bits = 0;
    for (std::size_t c = 0; c < 256; ++c) {
        const double k = double(h[0][c]) + double(h[1][c]) + double(h[2][c]) + double(h[3][c]);
        if (k > 0) bits -= k * std::log2(k / static_cast<double>(n));
    }
    return bits / 8 > 0.9 * static_cast<double>(n) ? Coding::stored : Coding::rle;
}

const std::size_t k_block_capacity = compressBound(k_block_bytes);  // room for one compressed block

// VTK's compressed layout (header_type UInt64): [n_blocks, block size, size of the last partial
// block (0 if full), compressed size of each block], then the compressed blocks.
void append_vtk_header(std::string& out, std::size_t raw_bytes, std::span<const std::size_t> sizes) {
    append_raw<std::uint64_t>(out, sizes.size());
    append_raw<std::uint64_t>(out, k_block_bytes);
    append_raw<std::uint64_t>(out, raw_bytes % k_block_bytes);
    for (std::size_t n : sizes) append_raw<std::uint64_t>(out, n);
}

// A whole array in VTK's compressed layout (the static arrays, once per run).
std::string compress_vtk(const std::string& raw, Coding coding) {
    const std::size_t n_blocks = (raw.size() + k_block_bytes - 1) / k_block_bytes;
    std::vector<std::string> blocks(n_blocks);
    std::vector<std::size_t> sizes(n_blocks);
    bool ok = true;
#pragma omp parallel for schedule(dynamic) reduction(&& : ok) if (n_blocks > 1)
    for (std::size_t b = 0; b < n_blocks; ++b) {
        const std::size_t first = b * k_block_bytes;
        blocks[b].resize(k_block_capacity);
        sizes[b] = deflater_of(coding).compress(raw.data() + first, std::min(k_block_bytes, raw.size() - first),
                                                  blocks[b].data(), blocks[b].size());
        ok = sizes[b] > 0 && ok;
    }
    if (!ok) throw std::runtime_error("zlib compression failed");
    std::string out;
    append_vtk_header(out, raw.size(), sizes);
    for (std::size_t b = 0; b < n_blocks; ++b) out.append(blocks[b].data(), sizes[b]);
    return out;
}

// Arrays that do not change during a run (ids and topology), compressed.
struct StaticArrays {
    std::string node_id, part_id, element_id, connectivity, offsets, types;
};

StaticArrays static_arrays(const Model& m) {
    std::string ids, part, eid, conn, offsets, types;
    for (id_t id : m.node_ids) append_raw<std::int64_t>(ids, id);
    for (const ElementBlock& blk : m.blocks)
        for (index_t e = 0; e < blk.n_elements; ++e) {
            append_raw<std::int64_t>(part, part_id_of(m, blk));
            append_raw<std::int64_t>(eid, blk.element_ids[us(e)]);
        }
    std::int64_t end = 0;
    for (const ElementBlock& blk : m.blocks) {
        if (blk.type == ElementType::hex8) {
            for (index_t e = 0; e < blk.n_elements; ++e) {
                index_t cell[8];
                int count = 0;
                const int type = hex_cell(&blk.nodes[8 * us(e)], cell, count);
                for (int k = 0; k < count; ++k) append_raw<std::int64_t>(conn, cell[k]);
                end += count;
                append_raw<std::int64_t>(offsets, end);
                append_raw<std::uint8_t>(types, static_cast<std::uint8_t>(type));
            }
            continue;
        }
        const auto type = static_cast<std::uint8_t>(blk.type == ElementType::truss ? k_vtk_line : k_vtk_tetra);
        for (index_t n : blk.nodes) append_raw<std::int64_t>(conn, n);
        for (index_t e = 0; e < blk.n_elements; ++e) {
            end += blk.nodes_per_element;
            append_raw<std::int64_t>(offsets, end);
            append_raw<std::uint8_t>(types, type);
        }
    }
    const Coding lz = Coding::lz77;
    return {compress_vtk(ids, lz),  compress_vtk(part, lz),    compress_vtk(eid, lz),
            compress_vtk(conn, lz), compress_vtk(offsets, lz), compress_vtk(types, lz)};
}

bool is_muscle_block(const Model& m, const ElementBlock& blk) {
    if (blk.type != ElementType::truss) return false;
    const index_t mat = m.parts[us(blk.part)].material;
    return mat != k_no_index && std::holds_alternative<MuscleMaterial>(m.materials[us(mat)].law);
}

// One DataArray of the file: a static one (its compressed bytes) or a state array (raw bytes,
// set for each state, cut into blocks).
struct ArraySpec {
    const char* parent;  // "FieldData", "PointData", "CellData", "Points", "Cells"
    const char* name;
    const char* type;    // VTK type name
    int components = 1;
    const std::string* compressed = nullptr;  // static array
    std::size_t bytes = 0;                    // state array: uncompressed size
    std::size_t first_block = 0, n_blocks = 0;
    const char* raw = nullptr;                // state array: its bytes in this state
};

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

// The arrays of a state in file order, with the buffers kept from state to state.
struct VtuEncoder::Layout {
    const Model& m;
    StaticArrays fixed;
    bool trusses = false, muscles = false;  // the model has trusses / *MAT_156 trusses
    bool hourglass = false;                 // the model has blocks with hourglass control (hex8 ELFORM 1)
    std::vector<ArraySpec> arrays;
    std::vector<double> f64;           // TimeValue (1), displacement, velocity, contact_force (n_nodes x 3 each)
    std::vector<double> accel, points; // (n_nodes x 3 each) the State's a and x, captured
    std::vector<float> f32;            // cell arrays (n_elements x components each), in file order
    std::vector<std::size_t> block_array, block_first;  // (n_blocks) array and first byte of each block
    std::vector<std::size_t> block_size;                // (n_blocks) compressed size in this state
    std::vector<char> staging;         // (n_blocks x k_block_capacity) compressed blocks
    std::string xml, meta;             // XML head; VTK headers of the state arrays
    std::vector<std::size_t> meta_at;  // (n_arrays) where an array's VTK header starts in meta
    std::vector<std::string_view> pieces;

    explicit Layout(const Model& model);
    void add_state_array(const char* parent, const char* name, const char* type, int components,
                         std::size_t bytes);
    void fill(const State& s);
    void fill_cells(const State& s);
    void compress();
    void assemble();
};

VtuEncoder::Layout::Layout(const Model& model) : m(model), fixed(static_arrays(model)) {
    for (const ElementBlock& blk : m.blocks) {
        trusses = trusses || blk.type == ElementType::truss;
        muscles = muscles || is_muscle_block(m, blk);
        hourglass = hourglass || solver::has_hourglass_control(m, blk);
    }
    const std::size_t n3 = 3 * us(m.n_nodes()), ne = us(m.n_elements());
    // In file order: field data, point data, cell data, points, cells.
    add_state_array("FieldData", "TimeValue", "Float64", 1, sizeof(double));
    arrays.push_back({"PointData", "node_id", "Int64", 1, &fixed.node_id});
    for (const char* name : {"displacement", "velocity", "acceleration", "contact_force"})
        add_state_array("PointData", name, "Float64", 3, n3 * sizeof(double));
    arrays.push_back({"CellData", "part_id", "Int64", 1, &fixed.part_id});
    arrays.push_back({"CellData", "element_id", "Int64", 1, &fixed.element_id});
    add_state_array("CellData", "von_mises", "Float32", 1, ne * sizeof(float));
    add_state_array("CellData", "pressure", "Float32", 1, ne * sizeof(float));
    add_state_array("CellData", "stress", "Float32", 6, 6 * ne * sizeof(float));
    if (trusses)
        for (const char* name : {"axial_force", "axial_stress"}) add_state_array("CellData", name, "Float32", 1, ne * sizeof(float));
    if (muscles)
        for (const char* name : {"activation", "fibre_stretch", "fibre_force"})
            add_state_array("CellData", name, "Float32", 1, ne * sizeof(float));
    if (hourglass) add_state_array("CellData", "hourglass_energy_density", "Float32", 1, ne * sizeof(float));
    add_state_array("Points", "points", "Float64", 3, n3 * sizeof(double));
    arrays.push_back({"Cells", "connectivity", "Int64", 1, &fixed.connectivity});
    arrays.push_back({"Cells", "offsets", "Int64", 1, &fixed.offsets});
    arrays.push_back({"Cells", "types", "UInt8", 1, &fixed.types});
    f64.assign(1 + 3 * n3, 0.0);
    accel.assign(n3, 0.0);
    points.assign(n3, 0.0);
    f32.assign((8 + (trusses ? 2 : 0) + (muscles ? 3 : 0) + (hourglass ? 1 : 0)) * ne, 0.0f);
    block_size.assign(block_array.size(), 0);
    staging.resize(block_array.size() * k_block_capacity);
    meta_at.assign(arrays.size(), 0);
}

void VtuEncoder::Layout::add_state_array(const char* parent, const char* name, const char* type, int components,
                                         std::size_t bytes) {
    ArraySpec a{parent, name, type, components};
    a.bytes = bytes;
    a.first_block = block_array.size();
    a.n_blocks = (bytes + k_block_bytes - 1) / k_block_bytes;
    for (std::size_t b = 0; b < a.n_blocks; ++b) {
        block_array.push_back(arrays.size());
        block_first.push_back(b * k_block_bytes);
    }
    arrays.push_back(a);
}

// The raw bytes of the state arrays: point data in f64, acceleration and points (copies of the
// State's), cell data in f32.
void VtuEncoder::Layout::fill(const State& s) {
    const std::size_t n3 = 3 * us(m.n_nodes());
    f64[0] = s.time;
    double* disp = f64.data() + 1;
    double* vel = disp + n3;
    double* fc = vel + n3;
    const bool contact = s.f_contact.size() == n3;
    const auto n3p = static_cast<std::ptrdiff_t>(n3);
#pragma omp parallel for schedule(static) if (n3p > k_parallel_elements)
    for (std::ptrdiff_t i = 0; i < n3p; ++i) {
        const auto k = static_cast<std::size_t>(i);
        disp[k] = s.x[k] - m.x0[k];
        vel[k] = velocity_at_time(s, k);
        fc[k] = contact ? s.f_contact[k] : 0.0;
        accel[k] = s.a[k];
        points[k] = s.x[k];
    }
    fill_cells(s);
    // Raw bytes of each state array, in the order the constructor added them.
    const char* f64_at = reinterpret_cast<const char*>(f64.data());
    const char* f32_at = reinterpret_cast<const char*>(f32.data());
    for (ArraySpec& a : arrays) {
        if (a.compressed) continue;
        const std::string_view name = a.name;
        if (name == "acceleration") {
            a.raw = reinterpret_cast<const char*>(accel.data());
        } else if (name == "points") {
            a.raw = reinterpret_cast<const char*>(points.data());
        } else if (a.parent == std::string_view("CellData")) {
            a.raw = f32_at;
            f32_at += a.bytes;
        } else {
            a.raw = f64_at;
            f64_at += a.bytes;
        }
    }
}

// Cell arrays in f32, element by element in block order (computed in double, then rounded).
void VtuEncoder::Layout::fill_cells(const State& s) {
    const std::size_t ne = us(m.n_elements());
    float* vm = f32.data();
    float* p = vm + ne;
    float* stress = p + ne;
    float* force = stress + 6 * ne;
    float* axial = force + ne;
    float* act = trusses ? axial + ne : force;
    float* stretch = act + ne;
    float* fibre = stretch + ne;
    float* hg_density = muscles ? fibre + ne : act;
    std::size_t first = 0;
    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        const ElementBlock& blk = m.blocks[b];
        const BlockState& bs = s.blocks[b];
        const bool truss = blk.type == ElementType::truss;
        const real_t area = truss ? m.sections[us(m.parts[us(blk.part)].section)].area : 0;
        const bool muscle = truss && bs.muscle.size() == k_muscle_fields * us(blk.n_elements);
        const real_t* hg_energy =
            bs.hourglass_energy.size() == us(blk.n_elements) ? bs.hourglass_energy.data() : nullptr;
        const std::ptrdiff_t n = blk.n_elements;
#pragma omp parallel for schedule(static) if (n > k_parallel_elements)
        for (std::ptrdiff_t ie = 0; ie < n; ++ie) {
            const auto e = static_cast<std::size_t>(ie);
            const std::size_t i = first + e;
            real_t t[6] = {0, 0, 0, 0, 0, 0}, f = 0, sa = 0;
            if (truss) {
                f = bs.stress[e];
                sa = area > 0 ? f / area : 0;
                const real_t* x1 = &s.x[3 * us(blk.nodes[2 * e])];
                const real_t* x2 = &s.x[3 * us(blk.nodes[2 * e + 1])];
                const real_t d[3] = {x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2]};
                const real_t len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                if (len > 0) {
                    const real_t u[3] = {d[0] / len, d[1] / len, d[2] / len};
                    const real_t nn[6] = {u[0] * u[0], u[1] * u[1], u[2] * u[2], u[0] * u[1], u[1] * u[2], u[2] * u[0]};
                    for (int j = 0; j < 6; ++j) t[j] = sa * nn[j];
                }
            } else {
                std::copy_n(&bs.stress[6 * e], 6, t);
            }
            vm[i] = static_cast<float>(von_mises_of(t));
            p[i] = static_cast<float>(pressure_of(t));
            for (std::size_t j = 0; j < 6; ++j) stress[6 * i + j] = static_cast<float>(t[j]);
            if (trusses) {
                force[i] = static_cast<float>(f);
                axial[i] = static_cast<float>(sa);
            }
            if (muscles) {
                // *MAT_156: activation, fibre stretch L / L0 and total force (0 for other elements).
                const real_t* mu = muscle ? &bs.muscle[k_muscle_fields * e] : nullptr;
                act[i] = mu ? static_cast<float>(mu[1]) : 0.0f;
                stretch[i] = mu && bs.reference[e] > 0 ? static_cast<float>(mu[0] / bs.reference[e]) : 0.0f;
                fibre[i] = mu ? static_cast<float>(mu[7]) : 0.0f;
            }
            if (hourglass) {
                // Hourglass work since t = 0 per reference volume (0 for elements without hourglass control).
                hg_density[i] =
                    hg_energy && bs.reference[e] > 0 ? static_cast<float>(hg_energy[e] / bs.reference[e]) : 0.0f;
            }
        }
        first += us(blk.n_elements);
    }
}

void VtuEncoder::Layout::compress() {
    const auto n_blocks = static_cast<std::ptrdiff_t>(block_array.size());
    bool ok = true;
#pragma omp parallel for schedule(dynamic) reduction(&& : ok) if (n_blocks > 1)
    for (std::ptrdiff_t ib = 0; ib < n_blocks; ++ib) {
        const auto b = static_cast<std::size_t>(ib);
        const ArraySpec& a = arrays[block_array[b]];
        const std::size_t first = block_first[b];
        const char* in = a.raw + first;
        const std::size_t n = std::min(k_block_bytes, a.bytes - first);
        block_size[b] = deflater_of(coding_of(in, n)).compress(in, n, &staging[b * k_block_capacity], k_block_capacity);
        ok = block_size[b] > 0 && ok;
    }
    if (!ok) throw std::runtime_error("zlib compression failed");
}

// The XML head (DataArray offsets into the appended section), then the arrays' bytes.
void VtuEncoder::Layout::assemble() {
    static constexpr const char* parents[5] = {"FieldData", "PointData", "CellData", "Points", "Cells"};
    std::string xml_of[5];
    meta.clear();
    std::size_t offset = 0;
    for (std::size_t i = 0; i < arrays.size(); ++i) {
        const ArraySpec& a = arrays[i];
        std::size_t size = 0;
        if (a.compressed) {
            size = a.compressed->size();
        } else {
            meta_at[i] = meta.size();
            const std::span<const std::size_t> sizes(block_size.data() + a.first_block, a.n_blocks);
            append_vtk_header(meta, a.bytes, sizes);
            size = meta.size() - meta_at[i];
            for (std::size_t n : sizes) size += n;
        }
        const auto pi = static_cast<std::size_t>(
            std::find_if(parents, parents + 5, [&](const char* p) { return std::string_view(p) == a.parent; }) -
            parents);
        std::string attrs = fmt::format("type=\"{}\" Name=\"{}\"", a.type, a.name);
        if (a.components > 1) attrs += fmt::format(" NumberOfComponents=\"{}\"", a.components);
        if (pi == 0) attrs += " NumberOfTuples=\"1\"";
        xml_of[pi] += fmt::format("        <DataArray {} format=\"appended\" offset=\"{}\"/>\n", attrs, offset);
        offset += size;
    }
    xml =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
        "compressor=\"vtkZLibDataCompressor\">\n  <UnstructuredGrid>\n";
    xml += "    <FieldData>\n" + xml_of[0] + "    </FieldData>\n";
    xml += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", m.n_nodes(), m.n_elements());
    for (std::size_t pi = 1; pi < 5; ++pi) xml += fmt::format("      <{0}>\n{1}      </{0}>\n", parents[pi], xml_of[pi]);
    xml += "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n_";
    pieces.clear();
    pieces.emplace_back(xml);
    for (std::size_t i = 0; i < arrays.size(); ++i) {
        const ArraySpec& a = arrays[i];
        if (a.compressed) {
            pieces.emplace_back(*a.compressed);
            continue;
        }
        pieces.emplace_back(meta.data() + meta_at[i], 24 + 8 * a.n_blocks);
        for (std::size_t b = a.first_block; b < a.first_block + a.n_blocks; ++b)
            pieces.emplace_back(&staging[b * k_block_capacity], block_size[b]);
    }
    pieces.emplace_back("\n  </AppendedData>\n</VTKFile>\n");
}

VtuEncoder::VtuEncoder(const Model& m) : layout_(std::make_unique<Layout>(m)) {}

VtuEncoder::~VtuEncoder() = default;

std::span<const std::string_view> VtuEncoder::encode_pieces(const State& s) {
    capture(s);
    return encode_captured();
}

void VtuEncoder::capture(const State& s) { layout_->fill(s); }

std::span<const std::string_view> VtuEncoder::encode_captured() {
    layout_->compress();
    layout_->assemble();
    return layout_->pieces;
}

std::string VtuEncoder::encode(const State& s) {
    std::string out;
    const auto pieces = encode_pieces(s);
    std::size_t n = 0;
    for (std::string_view p : pieces) n += p.size();
    out.reserve(n);
    for (std::string_view p : pieces) out += p;
    return out;
}

std::string encode_vtu(const Model& m, const State& s) { return VtuEncoder(m).encode(s); }

std::string encode_pvd(const std::vector<std::pair<real_t, std::string>>& states) {
    std::string out =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    for (const auto& [t, file] : states)
        out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, xml_escape(file));
    return out + "  </Collection>\n</VTKFile>\n";
}

// The writer thread: one job at a time (encode the captured state, write it, write the .pvd).
class VtuSeries::Worker {
public:
    Worker() : thread_([this] { loop(); }) {}
    ~Worker() {
        {
            std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;

    // Waits for the job in flight; rethrows its error (once).
    void wait() {
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] { return !busy_; });
        if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    }
    // Starts a job (the previous one must be finished: call wait() first).
    void submit(VtuEncoder* encoder, std::string vtu_path, std::string pvd_path, std::string pvd) {
        {
            std::lock_guard lock(mutex_);
            job_ = {encoder, std::move(vtu_path), std::move(pvd_path), std::move(pvd)};
            busy_ = true;
        }
        wake_.notify_all();
    }

private:
    struct Job {
        VtuEncoder* encoder = nullptr;
        std::string vtu_path, pvd_path, pvd;
    };
    void loop() {
        // One thread for the blocks' compression: the solver's threads keep their cores.
        omp_set_num_threads(1);
        for (;;) {
            Job job;
            {
                std::unique_lock lock(mutex_);
                wake_.wait(lock, [&] { return busy_ || stop_; });
                if (!busy_) return;  // stopping with nothing left to write
                job = std::move(job_);
            }
            std::exception_ptr error;
            try {
                write_file_atomically(job.vtu_path, job.encoder->encode_captured());
                write_file_atomically(job.pvd_path, job.pvd);  // only once the state is on disk
            } catch (...) {
                error = std::current_exception();
            }
            {
                std::lock_guard lock(mutex_);
                error_ = error;
                busy_ = false;
            }
            done_.notify_all();
        }
    }
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    Job job_;
    bool busy_ = false, stop_ = false;
    std::exception_ptr error_;
    std::thread thread_;  // last: started once the members above exist
};

VtuSeries::VtuSeries(std::string dir, real_t interval, bool asynchronous)
    : dir_(std::move(dir)), clock_(interval), worker_(asynchronous ? std::make_unique<Worker>() : nullptr) {}

VtuSeries::~VtuSeries() = default;  // the worker finishes the state in flight, then stops

void VtuSeries::flush() const {
    if (worker_) worker_->wait();
}

void VtuSeries::write_state(const Model& m, const State& s) {
    const std::string name = fmt::format("states/state_{:05d}.vtu", states_.size());
    if (!encoder_) encoder_ = std::make_unique<VtuEncoder>(m);
    if (!worker_) {
        write_file_atomically(dir_ + "/" + name, encoder_->encode_pieces(s));
        states_.emplace_back(s.time, name);
        write_file_atomically(dir_ + "/states.pvd", encode_pvd(states_));
        return;
    }
    worker_->wait();  // the encoder's buffers are free again
    encoder_->capture(s);
    states_.emplace_back(s.time, name);
    worker_->submit(encoder_.get(), dir_ + "/" + name, dir_ + "/states.pvd", encode_pvd(states_));
}

void VtuSeries::on_start(const Model& m, const State& s) {
    std::filesystem::create_directories(dir_ + "/states");
    if (resumed_) {
        // Resumed: the list comes from the checkpoint; states written after it are dropped.
        write_file_atomically(dir_ + "/states.pvd", encode_pvd(states_));
        return;
    }
    if (clock_.due(s.time)) write_state(m, s);
}

void VtuSeries::on_cycle(const Model& m, const State& s) {
    if (clock_.due(s.time)) write_state(m, s);
}

void VtuSeries::on_finish(const Model& m, const State& s, solver::RunStatus) {
    if (clock_.interval() > 0 && !clock_.wrote_at(s.time)) write_state(m, s);
    flush();  // every state on disk when the run ends
}

void VtuSeries::save_resume(ByteWriter& w) const {
    flush();  // the checkpoint lists only states on disk
    clock_.save(w);
    w.put<std::uint64_t>(states_.size());
    for (const auto& [t, file] : states_) {
        w.put(t);
        w.put_string(file);
    }
}

void VtuSeries::restore_resume(ByteReader& r) {
    clock_.restore(r);
    states_.resize(r.get<std::uint64_t>());
    for (auto& [t, file] : states_) {
        t = r.get<real_t>();
        file = r.get_string();
    }
    resumed_ = true;
}

}  // namespace myodyn::output
