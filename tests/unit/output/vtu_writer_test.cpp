// Unit tests of output/vtu_writer.cpp: the appended, zlib-compressed arrays are decoded here from
// the VTK XML format description (header_type UInt64: n_blocks, block size, last partial size,
// compressed sizes; then raw deflate streams) and compared with the State.
#include "output/vtu_writer.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>
#include <zlib.h>

#include "support/decks.hpp"
#include "output/derived.hpp"
#include "unit/output/output_decks.hpp"

namespace myodyn::output {
namespace {

struct Decoded {
    std::map<std::string, std::string> attrs;  // Name -> the DataArray's XML
    std::map<std::string, std::string> data;   // Name -> uncompressed bytes
};

Decoded decode(const std::string& vtu) {
    Decoded d;
    const std::size_t start = vtu.find("<AppendedData encoding=\"raw\">");
    const std::size_t underscore = vtu.find('_', start);
    const std::string_view app(vtu.data() + underscore + 1, vtu.size() - underscore - 1);
    const std::regex array("<DataArray type=\"(\\w+)\" Name=\"(\\w+)\"[^>]*offset=\"(\\d+)\"/>");
    for (std::sregex_iterator it(vtu.begin(), vtu.begin() + static_cast<long>(start), array), end; it != end; ++it) {
        const std::string name = (*it)[2];
        std::size_t off = std::stoul((*it)[3]);
        d.attrs[name] = it->str();
        std::uint64_t head[3];
        std::memcpy(head, app.data() + off, sizeof head);
        std::vector<std::uint64_t> sizes(head[0]);
        std::memcpy(sizes.data(), app.data() + off + 24, 8 * head[0]);
        off += 24 + 8 * head[0];
        std::string raw;
        for (std::uint64_t b = 0; b < head[0]; ++b) {
            const bool last = b + 1 == head[0];
            uLongf n = static_cast<uLongf>(last && head[2] != 0 ? head[2] : head[1]);
            std::string block(n, '\0');
            EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(block.data()), &n,
                                 reinterpret_cast<const Bytef*>(app.data() + off), static_cast<uLong>(sizes[b])),
                      Z_OK);
            block.resize(n);
            raw += block;
            off += sizes[b];
        }
        d.data[name] = raw;
    }
    return d;
}

template <class T>
std::vector<T> values(const Decoded& d, const std::string& name) {
    const std::string& raw = d.data.at(name);
    std::vector<T> v(raw.size() / sizeof(T));
    std::memcpy(v.data(), raw.data(), raw.size());
    return v;
}

TEST(VtuWriter, ArraysDecodeToTheStateValues) {
    const Model m = test::compile_text(test::output_deck({}));
    solver::RunOptions opt;
    opt.threads = 1;
    const auto rec = test::run_model(m, opt);
    const State& s = rec.state;
    const std::string vtu = encode_vtu(m, s);
    EXPECT_NE(vtu.find("<Piece NumberOfPoints=\"25\" NumberOfCells=\"28\">"), std::string::npos);
    EXPECT_NE(vtu.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    const Decoded d = decode(vtu);
    for (const char* name : {"node_id", "displacement", "velocity", "acceleration", "contact_force", "part_id",
                             "element_id", "von_mises", "pressure", "stress", "axial_force", "axial_stress",
                             "connectivity", "offsets", "types", "TimeValue", "points"})
        EXPECT_EQ(d.data.count(name), 1u) << name;
    // No *MAT_156 truss: no muscle arrays.
    for (const char* name : {"activation", "fibre_stretch", "fibre_force"}) EXPECT_EQ(d.data.count(name), 0u) << name;
    EXPECT_EQ(values<std::int64_t>(d, "node_id"), std::vector<std::int64_t>(m.node_ids.begin(), m.node_ids.end()));
    EXPECT_EQ(values<double>(d, "TimeValue"), std::vector<double>{s.time});
    // Points and point data in double precision: the State's values exactly.
    EXPECT_NE(d.attrs.at("displacement").find("type=\"Float64\""), std::string::npos);
    const auto disp = values<double>(d, "displacement");
    ASSERT_EQ(disp.size(), s.x.size());
    for (std::size_t k = 0; k < disp.size(); ++k) EXPECT_EQ(disp[k], s.x[k] - m.x0[k]);
    EXPECT_EQ(values<double>(d, "points"), s.x);
    EXPECT_EQ(values<double>(d, "acceleration"), s.a);
    const auto types = values<std::uint8_t>(d, "types");
    EXPECT_EQ(types.front(), 10);  // tets first (block 0), then the trusses as lines
    EXPECT_EQ(types.back(), 3);
    const auto offsets = values<std::int64_t>(d, "offsets");
    EXPECT_EQ(offsets.back(), 24 * 4 + 4 * 2);
    // Cell data in single precision (as d3plot): the State's stresses rounded to float.
    for (const char* name : {"von_mises", "pressure", "stress", "axial_force", "axial_stress"})
        EXPECT_NE(d.attrs.at(name).find("type=\"Float32\""), std::string::npos) << name;
    const auto stress = values<float>(d, "stress");
    ASSERT_EQ(stress.size(), 6u * 28);
    for (int j = 0; j < 6; ++j) EXPECT_EQ(stress[6 * 3 + j], static_cast<float>(s.blocks[0].stress[6 * 3 + j]));
    EXPECT_EQ(values<float>(d, "von_mises")[3], static_cast<float>(von_mises_of(&s.blocks[0].stress[6 * 3])));
    EXPECT_EQ(values<float>(d, "pressure")[3], static_cast<float>(pressure_of(&s.blocks[0].stress[6 * 3])));
    EXPECT_EQ(values<float>(d, "axial_force")[3], 0.0f);  // a tet
    // A truss carries s n (x) n along its axis (x here).
    const auto force = values<float>(d, "axial_force");
    const double f = s.blocks[1].stress[2];
    EXPECT_EQ(force[24 + 2], static_cast<float>(f));
    EXPECT_NE(f, 0.0);
    EXPECT_NEAR(stress[6 * (24 + 2)], f / 1.0, 1e-6 * std::fabs(f));  // area 1, axis x
    EXPECT_NEAR(values<float>(d, "von_mises")[24 + 2], std::fabs(f), 1e-6 * std::fabs(f));
    EXPECT_NE(d.attrs.at("stress").find("NumberOfComponents=\"6\""), std::string::npos);
}

TEST(VtuWriter, MuscleTrussesAddActivationStretchAndFibreForce) {
    // One *MAT_156 truss at full activation (ALM 1) next to an elastic one.
    const std::string deck =
        "*KEYWORD\n*CONTROL_TERMINATION\n0.5\n"
        "*NODE\n1,0,0,0\n2,100,0,0\n3,0,10,0\n4,100,10,0\n*ELEMENT_BEAM\n1,1,1,2\n2,2,3,4\n"
        "*PART\nmuscle\n1,1,1\n*PART\nsteel\n2,1,2\n*SECTION_BEAM\n1,3\n10.0\n"
        "*MAT_MUSCLE\n1,1e-6,1.0,0.0,0.3,0.6,4.0,0.0\n1.0,1.0,1.0,1.0,0.0\n*MAT_ELASTIC\n2,7.85e-6,210.0,0.3\n"
        "*BOUNDARY_SPC_NODE\n1,0,1,1,1\n3,0,1,1,1\n*INITIAL_VELOCITY_NODE\n2,5.0,0,0\n4,0.1,0,0\n*END\n";
    const Model m = test::compile_text(deck);
    solver::RunOptions opt;
    opt.threads = 1;
    const State s = test::run_model(m, opt).state;
    const Decoded d = decode(encode_vtu(m, s));
    const auto act = values<float>(d, "activation");
    const auto stretch = values<float>(d, "fibre_stretch");
    const auto fibre = values<float>(d, "fibre_force");
    ASSERT_EQ(act.size(), 2u);
    const auto& mu = s.blocks[0].muscle;
    EXPECT_EQ(act[0], static_cast<float>(mu[1]));
    EXPECT_EQ(stretch[0], static_cast<float>(mu[0] / s.blocks[0].reference[0]));
    EXPECT_EQ(fibre[0], static_cast<float>(mu[7]));
    EXPECT_GT(fibre[0], 0.0f);
    EXPECT_EQ(act[1], 0.0f);  // the elastic truss
    EXPECT_EQ(fibre[1], 0.0f);
}

TEST(VtuWriter, LargeArraysSpanSeveralCompressedBlocks) {
    test::TetBox box{24, 8, 8, 1, 1, 1};  // 9216 tets: connectivity 295 kB > one 256 kB block
    const Model m = test::compile_text("*KEYWORD\n" + box.mesh_cards(1) + test::elastic_solid_part(1, 1e-6, 1, 0.3) + "*END\n");
    State s;
    Workspace ws;
    ws.end_time = 1;
    solver::initialise(m, s, ws);
    const std::string vtu = encode_vtu(m, s);
    const Decoded d = decode(vtu);
    const auto conn = values<std::int64_t>(d, "connectivity");
    ASSERT_EQ(conn.size(), m.blocks[0].nodes.size());
    for (std::size_t k = 0; k < conn.size(); ++k) ASSERT_EQ(conn[k], m.blocks[0].nodes[k]);
    // No trusses: no truss arrays. The stresses (221 kB) span one block, the connectivity several.
    EXPECT_EQ(d.data.count("axial_force"), 0u);
    EXPECT_EQ(values<float>(d, "stress").size(), 6 * m.blocks[0].element_ids.size());
}

TEST(VtuWriter, BytesDoNotDependOnTheThreadCount) {
    test::TetBox box{24, 16, 8, 1, 1, 1};  // 18432 tets: several blocks per state array, parallel fill
    const Model m = test::compile_text("*KEYWORD\n" + box.mesh_cards(1) + test::elastic_solid_part(1, 1e-6, 1, 0.3) + "*END\n");
    State s;
    Workspace ws;
    ws.end_time = 1;
    solver::initialise(m, s, ws);
    // A state with values everywhere: moved nodes, stresses from them.
    for (std::size_t k = 0; k < s.x.size(); ++k) {
        s.x[k] += 1e-3 * std::sin(0.37 * static_cast<double>(k));
        s.v[k] = std::cos(0.11 * static_cast<double>(k));
        s.a[k] = 1e-2 * std::sin(0.05 * static_cast<double>(k));
    }
    for (std::size_t k = 0; k < s.blocks[0].stress.size(); ++k) s.blocks[0].stress[k] = std::sin(0.013 * static_cast<double>(k));
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    VtuEncoder one(m);
    const std::string serial = one.encode(s);
    const std::string again = one.encode(s);  // a reused encoder gives the same bytes
    omp_set_num_threads(2);
    VtuEncoder two(m);
    const std::string parallel = two.encode(s);
    omp_set_num_threads(threads);
    EXPECT_EQ(serial, again);
    EXPECT_EQ(serial, parallel);
    const Decoded d = decode(parallel);
    EXPECT_EQ(values<double>(d, "velocity")[5], s.v[5] + 0.5 * s.dt_prev * s.a[5]);
    EXPECT_EQ(values<float>(d, "stress")[12345], static_cast<float>(s.blocks[0].stress[12345]));
}

TEST(VtuWriter, PvdListsStatesWithTheirTimes) {
    const std::string pvd = encode_pvd({{0.0, "states/state_00000.vtu"}, {0.25, "states/state_00001.vtu"}});
    EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);
    EXPECT_NE(pvd.find("<DataSet timestep=\"0.25\" group=\"\" part=\"0\" file=\"states/state_00001.vtu\"/>"),
              std::string::npos);
}

// A small moving, stressed model run with a VtuSeries (asynchronous or not) into `dir`.
void run_with_series(const std::string& dir, bool asynchronous, real_t interval) {
    test::TetBox box{6, 4, 3, 1, 1, 1};
    std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n0.02\n" + box.mesh_cards(1) +
                       test::elastic_solid_part(1, 1e-6, 1, 0.3) + "*INITIAL_VELOCITY_NODE\n";
    for (int i = 0; i <= box.nx; ++i)
        for (int j = 0; j <= box.ny; ++j) deck += fmt::format("{},0.1,0.05,{}\n", box.node_id(i, j, box.nz), 0.01 * i);
    const Model m = test::compile_text(deck + "*END\n");
    VtuSeries series(dir, interval, asynchronous);
    solver::Observer* obs[1] = {&series};
    solver::RunOptions options;
    options.threads = 1;
    State s;
    Workspace ws;
    const solver::RunResult r = solver::run(m, s, ws, std::span<solver::Observer* const>(obs, 1), options);
    ASSERT_EQ(r.status, solver::RunStatus::normal) << r.message;
    EXPECT_GT(series.states().size(), 10u);
}

TEST(VtuSeries, AsynchronousWritingGivesTheSameFilesAsSynchronous) {
    const std::string sync_dir = test::temp_dir("vtu_series_sync"), async_dir = test::temp_dir("vtu_series_async");
    run_with_series(sync_dir, false, 0.001);
    run_with_series(async_dir, true, 0.001);
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(sync_dir)) {
        if (!entry.is_regular_file()) continue;
        const std::string rel = std::filesystem::relative(entry.path(), sync_dir).string();
        EXPECT_EQ(rel.find(".tmp"), std::string::npos) << rel;
        ASSERT_TRUE(std::filesystem::exists(async_dir + "/" + rel)) << rel;
        EXPECT_EQ(test::read_file(entry.path().string()), test::read_file(async_dir + "/" + rel)) << rel;
        ++files;
    }
    std::size_t async_files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(async_dir)) async_files += entry.is_regular_file();
    EXPECT_EQ(files, async_files);
    EXPECT_GT(files, 11u);  // states.pvd and the states
}

TEST(VtuSeries, WriterErrorsReachTheSolversThread) {
    test::TetBox box{2, 2, 2, 1, 1, 1};
    const Model m = test::compile_text("*KEYWORD\n" + box.mesh_cards(1) + test::elastic_solid_part(1, 1e-6, 1, 0.3) + "*END\n");
    State s;
    Workspace ws;
    ws.end_time = 1;
    solver::initialise(m, s, ws);
    const std::string dir = test::temp_dir("vtu_series_error");
    VtuSeries series(dir, 0.1, true);
    series.on_start(m, s);  // state 0, written by the writer thread
    series.flush();
    EXPECT_TRUE(std::filesystem::exists(dir + "/states/state_00000.vtu"));
    std::filesystem::remove_all(dir + "/states");  // the next state cannot be written
    s.time = 0.1;
    series.on_cycle(m, s);  // captured and handed over: no error yet
    try {
        series.flush();
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("state_00001.vtu.tmp"), std::string::npos) << e.what();
    }
    series.flush();  // reported once
}

}  // namespace
}  // namespace myodyn::output
