// Unit tests of output/lsdyna_ascii.cpp: the fixed columns of the LS-DYNA layouts (reference
// section 9) and the per-part sums of matsum.
#include "output/lsdyna_ascii.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "output/derived.hpp"
#include "support/decks.hpp"
#include "unit/output/output_decks.hpp"

namespace myodyn::output {
namespace {

struct Ran {
    Model model;
    State state;
    std::string dir;
};

// Runs the small deck with the ASCII writers into a fresh folder.
Ran run_small(const std::string& name) {
    Ran r{test::compile_text(test::output_deck({})), {}, test::temp_dir(name)};
    Workspace ws;
    auto writers = make_ascii_histories(r.model, r.dir, r.model.control.end_time, &ws);
    std::vector<solver::Observer*> obs;
    for (auto& w : writers) obs.push_back(w.get());
    solver::RunOptions opt;
    opt.threads = 1;
    solver::run(r.model, r.state, ws, obs, opt);
    return r;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
}

TEST(LsdynaAscii, ValuesBelowTwoDigitExponentsAreZero) {
    EXPECT_EQ(ascii_value(1e-120), 0.0);
    EXPECT_EQ(ascii_value(-3e-100), 0.0);
    EXPECT_EQ(ascii_value(2e-99), 2e-99);
}

TEST(LsdynaAscii, NodoutColumnsFollowTheL2aFormat) {
    const Ran r = run_small("ascii_nodout_columns");
    const auto lines = lines_of(test::read_file(r.dir + "/nodout"));
    ASSERT_GT(lines.size(), 8u);
    EXPECT_EQ(lines[0], " output test deck");
    std::size_t node_lines = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.find(" n o d a l   p r i n t   o u t   f o r   t i m e  s t e p") == 0) {
            EXPECT_EQ(l.size(), 57u + 8 + 30 + 25);  // ...s t e p%8d<30 blanks>( at time%14.7E )
            EXPECT_EQ(l.substr(95, 9), "( at time");
        }
        // %9d%13.4E%12.4E%12.4E %12.4E%12.4E%12.4E %12.4E%12.4E%12.4E %12.4E%12.4E%12.4E
        if (l.size() == 9 + 13 + 3 * 12 * 4 - 12 + 3 && l.find('E') != std::string::npos && l[0] == ' ') {
            ++node_lines;
            EXPECT_NO_THROW((void)std::stol(l.substr(0, 9)));
            EXPECT_EQ(l[9 + 13 + 24], ' ');             // the blank before x-vel
            EXPECT_EQ(l[9 + 13 + 24 + 1 + 36], ' ');    // before x-accl
            EXPECT_EQ(l.substr(9 + 13 - 4, 1), "E");    // E of x-disp at columns 19 (1-based)
        }
    }
    EXPECT_EQ(node_lines, 4u * 11);  // 4 history nodes at t = 0, 0.005 ... 0.05
}

TEST(LsdynaAscii, GlstatLabelsEndInColumn32) {
    const Ran r = run_small("ascii_glstat_columns");
    const auto lines = lines_of(test::read_file(r.dir + "/glstat"));
    int time_lines = 0;
    for (const std::string& l : lines) {
        if (l.rfind(" time...", 0) == 0) ++time_lines;
        if (l.size() == 46 && l[31] == '.') {
            EXPECT_NE(l[32], '.');
            EXPECT_NO_THROW((void)std::stod(l.substr(32)));
        }
    }
    EXPECT_EQ(time_lines, 11);
    EXPECT_NE(test::read_file(r.dir + "/glstat").find(" total energy / initial energy..   "), std::string::npos);
}

TEST(LsdynaAscii, PartSumsAddUpToTheModel) {
    const Model m = test::compile_text(test::output_deck({}));
    solver::RunOptions opt;
    opt.threads = 1;
    const auto rec = test::run_model(m, opt);
    const State& s = rec.state;
    const auto sums = compute_part_sums(m, s);
    ASSERT_EQ(sums.size(), 2u);
    double ke = 0, internal = 0, mom[3] = {0, 0, 0}, ref[3] = {0, 0, 0};
    for (const auto& p : sums) {
        ke += p.kinetic;
        internal += p.internal;
        for (int j = 0; j < 3; ++j) mom[j] += p.momentum[j];
    }
    for (std::size_t n = 0; n < s.mass.size(); ++n)
        for (std::size_t j = 0; j < 3; ++j) ref[j] += s.mass[n] * (s.v[3 * n + j] + 0.5 * s.dt_prev * s.a[3 * n + j]);
    EXPECT_NEAR(ke, s.energy.kinetic, 1e-12 * s.energy.kinetic);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(mom[j], ref[j], 1e-12 * (std::fabs(ref[0]) + std::fabs(ref[2])));
    // Strain energy from the stresses against the stress work the solver integrated (small
    // strain elastic: equal to first order).
    EXPECT_NEAR(internal, s.energy.internal, 0.02 * s.energy.internal);
    // The truss chain's energy is F^2 L0 / (2 E A) summed: check one element by hand.
    const double f = s.blocks[1].stress[0];
    EXPECT_GT(sums[1].internal, f * f * 10.0 / (2 * 210.0 * 1.0) * 0.999);
}

TEST(LsdynaAscii, MuscleTrussesWriteTheMuscleDataLine) {
    // One *MAT_156 truss at constant full activation (ALM 1), fixed at one end.
    const std::string deck =
        "*KEYWORD\n*CONTROL_TERMINATION\n0.5\n*DATABASE_ELOUT\n0.25\n*DATABASE_HISTORY_BEAM\n1\n"
        "*NODE\n1,0,0,0\n2,100,0,0\n*ELEMENT_BEAM\n1,1,1,2\n*PART\nmuscle\n1,1,1\n*SECTION_BEAM\n1,3\n10.0\n"
        "*MAT_MUSCLE\n1,1e-6,1.0,0.0,0.3,0.6,4.0,0.0\n1.0,1.0,1.0,1.0,0.0\n*BOUNDARY_SPC_NODE\n1,0,1,1,1\n*END\n";
    const Model m = test::compile_text(deck);
    const std::string dir = test::temp_dir("ascii_muscle");
    auto writers = make_ascii_histories(m, dir, 0.5);
    std::vector<solver::Observer*> obs;
    for (auto& w : writers) obs.push_back(w.get());
    State s;
    Workspace ws;
    solver::RunOptions opt;
    opt.threads = 1;
    solver::run(m, s, ws, obs, opt);
    const auto lines = lines_of(test::read_file(dir + "/elout"));
    ASSERT_GE(lines.size(), 9u);
    EXPECT_NE(lines[5].find("material type=     156"), std::string::npos) << lines[5];
    // The last block: the state the run ended in.
    const std::string& header = lines[lines.size() - 2];
    EXPECT_EQ(header, " muscle data    length   actlevel  lgth coef    epsrate   pass frc   visc frc  activ frc  total frc");
    std::stringstream values(lines.back());
    for (std::size_t k = 0; k < 8; ++k) {
        double v = 0;
        values >> v;
        const double exact = s.blocks[0].muscle[k];
        EXPECT_NEAR(v, exact, 5e-4 * std::fabs(exact) + 1e-99) << "column " << k;
    }
    EXPECT_NEAR(s.blocks[0].muscle[7], 3.0, 1e-12);  // PIS x A x activation: 0.3 x 10 x 1
}

// The inten values of matsum's last block, per part.
std::vector<double> last_inten(const std::string& path) {
    std::vector<double> out;
    for (const std::string& l : lines_of(test::read_file(path))) {
        if (l.find(" time =") == 0) out.clear();
        if (const auto at = l.find("inten="); at != std::string::npos) out.push_back(std::stod(l.substr(at + 6)));
    }
    return out;
}

TEST(LsdynaAscii, MatsumInternalEnergyIsThePartsStressWorkForEveryLaw) {
    // A *MAT_156 truss pulled by an initial velocity next to an elastic one: matsum's inten comes
    // from the per-task stress work (not the elastic formula, 0 for a muscle), so the parts add up
    // to glstat's internal energy at the printed 4 digits.
    const std::string deck =
        "*KEYWORD\n*CONTROL_TERMINATION\n0.5\n*DATABASE_MATSUM\n0.25\n"
        "*NODE\n1,0,0,0\n2,100,0,0\n3,0,10,0\n4,100,10,0\n*ELEMENT_BEAM\n1,1,1,2\n2,2,3,4\n"
        "*PART\nmuscle\n1,1,1\n*PART\nsteel\n2,1,2\n*SECTION_BEAM\n1,3\n10.0\n"
        "*MAT_MUSCLE\n1,1e-6,1.0,0.0,0.3,0.6,4.0,0.0\n1.0,1.0,1.0,1.0,0.0\n*MAT_ELASTIC\n2,7.85e-6,210.0,0.3\n"
        "*BOUNDARY_SPC_NODE\n1,0,1,1,1\n3,0,1,1,1\n*INITIAL_VELOCITY_NODE\n2,5.0,0,0\n4,0.1,0,0\n*END\n";
    const Model m = test::compile_text(deck);
    const std::string dir = test::temp_dir("ascii_matsum_work");
    State s;
    Workspace ws;
    auto writers = make_ascii_histories(m, dir, 0.5, &ws);
    std::vector<solver::Observer*> obs;
    for (auto& w : writers) obs.push_back(w.get());
    solver::RunOptions opt;
    opt.threads = 1;
    solver::run(m, s, ws, obs, opt);
    const std::vector<double> inten = last_inten(dir + "/matsum");
    ASSERT_EQ(inten.size(), 2u);
    EXPECT_NE(inten[0], 0.0);  // the muscle part has internal energy (the elastic formula gave 0)
    EXPECT_NEAR(inten[0] + inten[1], s.energy.internal,
                0.51e-3 * (std::fabs(inten[0]) + std::fabs(inten[1])) + 1e-98);
    // Without the Workspace: the elastic strain energy from the stresses (0 for the muscle).
    const auto fallback = compute_part_sums(m, s);
    EXPECT_EQ(fallback[0].internal, 0.0);
    EXPECT_GT(fallback[1].internal, 0.0);
}

TEST(LsdynaAscii, GlstatNamesTheElementWithTheSmallestStep) {
    const Model m = test::compile_text(test::output_deck({}));
    State s;
    Workspace ws;
    ws.end_time = m.control.end_time;
    solver::initialise(m, s, ws);
    const DtControl c = find_dt_control(m, s, ws);
    ASSERT_NE(c.block, k_no_index);
    EXPECT_FALSE(c.curve);
    for (std::size_t b = 0; b < ws.elem_dt.size(); ++b)
        for (real_t d : ws.elem_dt[b]) EXPECT_LE(ws.elem_dt[us(c.block)][us(c.element)], d);
    // dt = TSSFAC x the smallest element step.
    EXPECT_NEAR(s.dt, m.control.tssfac * ws.elem_dt[us(c.block)][us(c.element)], 1e-12 * s.dt);
    const ElementBlock& blk = m.blocks[us(c.block)];
    const std::string line = glstat_dt_line(m, s, &c);
    EXPECT_EQ(line, fmt::format("\n\n dt of cycle       0 is controlled by {:<10}{:10d} of part{:10d}\n\n",
                                blk.type == ElementType::truss ? "beam" : "solid", blk.element_ids[us(c.element)],
                                m.parts[us(blk.part)].id));
    EXPECT_EQ(glstat_dt_line(m, s, nullptr), "\n\n dt of cycle       0\n\n");
    DtControl curve;
    curve.curve = true;
    EXPECT_EQ(glstat_dt_line(m, s, &curve), "\n\n dt of cycle       0 is controlled by load curve\n\n");
}

}  // namespace
}  // namespace myodyn::output
