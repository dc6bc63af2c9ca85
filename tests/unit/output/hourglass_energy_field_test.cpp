// Per-element hourglass energy (BlockState::hourglass_energy) and its VTU cell array
// hourglass_energy_density: the hex8 ELFORM 1 kernels add to each element the same increments whose
// sum is the task's hourglass work, so the elements add up to State::energy.hourglass (glstat's
// hourglass energy) to round-off for every hourglass form (IHQ 1 viscous, 2 orthogonal viscous,
// 4/5 stiffness) and both material families (hypoelastic, total-Lagrangian); the VTU array is that
// energy over the reference volume, rounded to float; it exists only with hourglass control, is
// the same at 1 and 2 threads and survives a checkpoint.
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "output/checkpoint.hpp"
#include "output/vtu_writer.hpp"
#include "support/decks.hpp"
#include "unit/output/hourglass_decks.hpp"

namespace myodyn::output {
namespace {

// The bytes of the appended, zlib-compressed DataArray `name` of a .vtu (header_type UInt64:
// n_blocks, block size, last partial size, compressed sizes, then the zlib streams); empty when
// the file has no such array.
std::string vtu_array(const std::string& vtu, const std::string& name, std::string* xml = nullptr) {
    const std::size_t tag = vtu.find("Name=\"" + name + "\"");
    if (tag == std::string::npos) return {};
    const std::size_t open = vtu.rfind("<DataArray", tag), close = vtu.find("/>", tag);
    if (xml) *xml = vtu.substr(open, close - open);
    const std::size_t at = vtu.find("offset=\"", tag) + 8;
    std::size_t off = std::stoul(vtu.substr(at, vtu.find('"', at) - at));
    const std::size_t base = vtu.find('_', vtu.find("<AppendedData encoding=\"raw\">")) + 1;
    std::uint64_t head[3];
    std::memcpy(head, vtu.data() + base + off, sizeof head);
    std::vector<std::uint64_t> sizes(head[0]);
    std::memcpy(sizes.data(), vtu.data() + base + off + 24, 8 * head[0]);
    off += 24 + 8 * head[0];
    std::string raw;
    for (std::uint64_t b = 0; b < head[0]; ++b) {
        uLongf n = static_cast<uLongf>(b + 1 == head[0] && head[2] != 0 ? head[2] : head[1]);
        std::string block(n, '\0');
        EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(block.data()), &n,
                             reinterpret_cast<const Bytef*>(vtu.data() + base + off), static_cast<uLong>(sizes[b])),
                  Z_OK);
        raw.append(block.data(), n);
        off += sizes[b];
    }
    return raw;
}

template <class T>
std::vector<T> as_vector(const std::string& raw) {
    std::vector<T> v(raw.size() / sizeof(T));
    std::memcpy(v.data(), raw.data(), v.size() * sizeof(T));
    return v;
}

std::string impact_deck(const test::HexBlock& b, double end_time, const std::string& extra = "") {
    return "*KEYWORD\n" + test::hex_block_cards(b) + extra + fmt::format("*CONTROL_TERMINATION\n{:.9g}\n", end_time) +
           "*END\n";
}

// Sum over every element of every block (in block and element order).
double element_sum(const State& s) {
    double sum = 0;
    for (const BlockState& bs : s.blocks)
        for (real_t e : bs.hourglass_energy) sum += e;
    return sum;
}

double abs_element_sum(const State& s) {
    double sum = 0;
    for (const BlockState& bs : s.blocks)
        for (real_t e : bs.hourglass_energy) sum += std::fabs(e);
    return sum;
}

solver::RunOptions threads(int n) {
    solver::RunOptions opt;
    opt.threads = n;
    return opt;
}

struct FormCase {
    const char* name;
    int ihq;
    const char* material;  // nullptr: the block's soft *MAT_ELASTIC
};

TEST(HourglassEnergyField, ElementsAddUpToTheHourglassEnergyForEveryForm) {
    for (const FormCase& c : {FormCase{"IHQ 4 elastic (hypoelastic stiffness)", 4, nullptr},
                              FormCase{"IHQ 5 Ogden (total-Lagrangian stiffness)", 5, test::k_ogden_material},
                              FormCase{"IHQ 1 elastic (viscous, base vectors)", 1, nullptr},
                              FormCase{"IHQ 2 Mooney-Rivlin (TL, orthogonal viscous)", 2, test::k_mooney_material}}) {
        SCOPED_TRACE(c.name);
        test::HexBlock b;
        b.ihq = c.ihq;
        if (c.material) b.material = c.material;
        const Model m = test::compile_text(impact_deck(b, 4.0));
        std::size_t cycles = 0;
        double worst = 0;
        const auto rec = test::run_model_observed(m, threads(1), [&](const Model&, const State& s) {
            // At every cycle: the same increments summed per element, then over the elements, instead
            // of per task and cycle. Round-off of sums of n terms is at most n eps times the sum of
            // their magnitudes; for ~216 elements x ~40 cycles x 12 terms that is below 1e-11 of
            // sum |e_i| in the worst case and ~1e-14 typically: 1e-12 catches any missing or
            // doubled increment (one element-cycle is ~1e-4 of the total).
            const double scale = abs_element_sum(s);
            const double err = std::fabs(element_sum(s) - s.energy.hourglass);
            if (scale > 0) worst = std::max(worst, err / scale);
            EXPECT_LE(err, 1e-12 * scale) << "cycle " << s.cycle;
            ++cycles;
        });
        ASSERT_EQ(rec.result.status, solver::RunStatus::normal) << rec.result.message;
        const State& s = rec.state;
        ASSERT_EQ(s.blocks[0].hourglass_energy.size(), static_cast<std::size_t>(m.blocks[0].n_elements));
        const double total = s.energy.hourglass;
        EXPECT_GT(total, 0);  // the impact excites the hourglass modes
        // The brief's criterion: relative 1e-12 of the State's (glstat's) hourglass energy, the same
        // increments added in another order (the energy here is a sum of mostly positive terms, so
        // |total| and sum |e_i| are of one size: checked).
        EXPECT_LE(std::fabs(element_sum(s) - total), 1e-12 * std::fabs(total));
        EXPECT_LT(abs_element_sum(s), 1.5 * total);
        // Where it goes is not uniform: the field says something an energy total does not.
        const auto [lo, hi] = std::minmax_element(s.blocks[0].hourglass_energy.begin(), s.blocks[0].hourglass_energy.end());
        EXPECT_GT(*hi, 2 * std::max(*lo, 0.0));
        EXPECT_GT(cycles, 20u);
        std::printf("%s: %zu cycles, hourglass energy %.6e, internal %.6e, worst relative difference %.2e\n", c.name,
                    cycles, total, s.energy.internal, worst);
    }
}

TEST(HourglassEnergyField, SameBitsAtOneAndTwoThreads) {
    // 2304 elements: two tasks of up to 2048 elements, so two threads share the block.
    test::HexBlock b;
    b.nx = 16, b.ny = 16, b.nz = 9;
    b.size = 2.5;
    const std::string deck = "*KEYWORD\n" + test::hex_block_cards(b) + "*CONTROL_TERMINATION\n100.0,30\n*END\n";
    const Model m = test::compile_text(deck);
    const auto one = test::run_model(m, threads(1));
    const auto two = test::run_model(m, threads(2));
    ASSERT_EQ(one.result.status, solver::RunStatus::normal) << one.result.message;
    EXPECT_EQ(one.result.cycles, 30);
    EXPECT_GT(one.state.energy.hourglass, 0);
    EXPECT_EQ(one.state.blocks[0].hourglass_energy, two.state.blocks[0].hourglass_energy);
    EXPECT_EQ(one.state.energy.hourglass, two.state.energy.hourglass);
    EXPECT_EQ(encode_vtu(m, one.state), encode_vtu(m, two.state));
}

TEST(HourglassEnergyField, VtuCellArrayIsEnergyPerReferenceVolume) {
    // The hex block (part 1), a tet box (part 2) and a truss chain (part 3) in one model: the cell
    // array follows the truss arrays and is 0 for the tets and trusses.
    test::HexBlock b;
    b.ihq = 5;
    b.material = test::k_ogden_material;
    test::TetBox box{2, 1, 1, 20, 10, 10};
    std::string extra = test::tet_box_cards_at(box, 2, 1000, 1000, {60, 0, 0}) +
                        test::elastic_solid_part(2, 1.0e-6, 1.0e-3, 0.3) + "*NODE\n";
    for (int i = 0; i <= 3; ++i) extra += fmt::format("{},{},0,-20\n", 2001 + i, 10.0 * i);
    extra += "*ELEMENT_BEAM\n2001,3,2001,2002\n2002,3,2002,2003\n2003,3,2003,2004\n";
    extra += "*PART\nchain\n3,3,3\n*SECTION_BEAM\n3,3\n1.0\n*MAT_ELASTIC\n3,1.0e-6,1.0e-3,0.3\n";
    extra += "*BOUNDARY_SPC_NODE\n2001,0,1,1,1\n*INITIAL_VELOCITY_NODE\n2004,1.0,0,0\n1003,0,0,0.5\n";
    const Model m = test::compile_text(impact_deck(b, 3.0, extra));
    ASSERT_EQ(m.blocks.size(), 3u);
    const auto rec = test::run_model(m, threads(1));
    ASSERT_EQ(rec.result.status, solver::RunStatus::normal) << rec.result.message;
    const State& s = rec.state;
    const std::string vtu = encode_vtu(m, s);
    std::string xml;
    const auto density = as_vector<float>(vtu_array(vtu, "hourglass_energy_density", &xml));
    EXPECT_NE(xml.find("type=\"Float32\""), std::string::npos) << xml;  // cell data are Float32 (as d3plot)
    ASSERT_EQ(density.size(), static_cast<std::size_t>(m.n_elements()));
    // Cells in block order: the hexes (block 0) first. Computed in double, then rounded: exact.
    std::size_t i = 0, nonzero = 0;
    for (std::size_t b_i = 0; b_i < m.blocks.size(); ++b_i) {
        const BlockState& bs = s.blocks[b_i];
        for (index_t e = 0; e < m.blocks[b_i].n_elements; ++e, ++i) {
            const auto ue = static_cast<std::size_t>(e);
            if (m.blocks[b_i].type != ElementType::hex8) {
                EXPECT_EQ(density[i], 0.0f);
                continue;
            }
            EXPECT_EQ(density[i], static_cast<float>(bs.hourglass_energy[ue] / bs.reference[ue])) << "element " << e;
            EXPECT_NEAR(bs.reference[ue], 125.0, 1e-10);  // 5 mm cubes
            nonzero += density[i] != 0.0f;
        }
    }
    EXPECT_GT(nonzero, 0u);
    // The arrays before it are where they were (the truss's axial force, after its own offset).
    const auto force = as_vector<float>(vtu_array(vtu, "axial_force"));
    ASSERT_EQ(force.size(), density.size());
    const std::size_t first_truss = static_cast<std::size_t>(m.blocks[0].n_elements + m.blocks[1].n_elements);
    EXPECT_EQ(force[first_truss + 2], static_cast<float>(s.blocks[2].stress[2]));
    EXPECT_NE(s.blocks[2].stress[2], 0.0);
}

TEST(HourglassEnergyField, NoArrayWithoutHourglassControl) {
    // A tet-only model: no per-element array, no cell array.
    test::TetBox box{3, 1, 1, 30, 10, 10};
    const Model tets = test::compile_text("*KEYWORD\n" + box.mesh_cards(1) + test::elastic_solid_part(1, 1e-6, 1e-3, 0.3) +
                                          "*INITIAL_VELOCITY\n0\n0,0,1\n*CONTROL_TERMINATION\n0.5\n*END\n");
    const auto rec = test::run_model(tets, threads(1));
    EXPECT_TRUE(rec.state.blocks[0].hourglass_energy.empty());
    const std::string vtu = encode_vtu(tets, rec.state);
    EXPECT_EQ(vtu.find("hourglass_energy_density"), std::string::npos);
    EXPECT_NE(vtu.find("Name=\"von_mises\""), std::string::npos);  // the file is there
    // ELFORM 2 hexahedra have no hourglass modes: neither.
    test::HexBlock b;
    b.elform = 2;
    const Model sri = test::compile_text(impact_deck(b, 0.5));
    const auto r2 = test::run_model(sri, threads(1));
    EXPECT_TRUE(r2.state.blocks[0].hourglass_energy.empty());
    EXPECT_EQ(r2.state.energy.hourglass, 0.0);
    EXPECT_EQ(encode_vtu(sri, r2.state).find("hourglass_energy_density"), std::string::npos);
}

// The checkpoint keeps the array: a run stopped at t = 1.5 ms and continued from the decoded
// checkpoint ends with the same bits as the uninterrupted run; a format-4 checkpoint (before the
// array) is refused with the format message; an array that does not fit the deck is refused.
TEST(HourglassEnergyField, CheckpointKeepsTheArray) {
    test::HexBlock b;
    const Model m = test::compile_text(impact_deck(b, 3.0));
    struct Grab final : solver::Observer {
        std::string bytes;
        void on_start(const Model&, const State&) override {}
        void on_cycle(const Model& mm, const State& st) override {
            if (bytes.empty() && st.time >= 1.5) bytes = encode_checkpoint(mm, st, 3.0, {});
        }
        void on_finish(const Model&, const State&, solver::RunStatus) override {}
    } grab;
    State full;
    Workspace ws;
    std::vector<solver::Observer*> obs{&grab};
    ASSERT_EQ(solver::run(m, full, ws, obs, threads(1)).status, solver::RunStatus::normal);
    ASSERT_FALSE(grab.bytes.empty());
    const Checkpoint cp = decode_checkpoint(m, grab.bytes, "cp.bin");
    ASSERT_EQ(cp.state.blocks[0].hourglass_energy.size(), static_cast<std::size_t>(m.blocks[0].n_elements));
    EXPECT_GT(element_sum(cp.state), 0);
    EXPECT_LT(cp.state.time, full.time);
    State resumed = cp.state;
    Workspace ws2;
    solver::RunOptions opt = threads(1);
    opt.resume = true;
    ASSERT_EQ(solver::run(m, resumed, ws2, {}, opt).status, solver::RunStatus::normal);
    EXPECT_EQ(resumed.blocks[0].hourglass_energy, full.blocks[0].hourglass_energy);
    EXPECT_EQ(resumed.energy.hourglass, full.energy.hourglass);
    EXPECT_EQ(encode_checkpoint(m, resumed, 3.0, {}), encode_checkpoint(m, full, 3.0, {}));

    // An older format: refused by its number, with the one this myodyn reads.
    std::string old = grab.bytes;
    const std::uint32_t four = 4;
    std::memcpy(old.data() + 8, &four, sizeof four);  // the format, right after the magic
    try {
        decode_checkpoint(m, old, "old.bin");
        ADD_FAILURE() << "format 4 accepted";
    } catch (const CheckpointError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("has format 4"), std::string::npos) << msg;
        EXPECT_NE(msg.find(fmt::format("reads format {}", k_checkpoint_format)), std::string::npos) << msg;
    }
    // A state whose array does not fit the block (the kernels index it without a check).
    State cut = cp.state;
    cut.blocks[0].hourglass_energy.pop_back();
    try {
        decode_checkpoint(m, encode_checkpoint(m, cut, 3.0, {}), "cut.bin");
        ADD_FAILURE() << "misfit array accepted";
    } catch (const CheckpointError& e) {
        EXPECT_NE(std::string(e.what()).find("does not fit this deck's mesh"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace myodyn::output
