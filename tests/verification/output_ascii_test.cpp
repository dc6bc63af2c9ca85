// LS-DYNA ASCII histories read back by a small reader written from the format description in
// ../shared/reference/lsdyna-keywords.md section 9 (marker lines, dotted glstat labels with the
// value in columns 33-46, "key=value" matsum fields, fixed-width node ids) and compared with the
// CSV twins of the same run: same output times, values equal to the printed precision. The
// contact regression deck (a rigid wall and a penalty contact) checks rcforc, rwforc and glstat's
// stonewall line the same way.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "support/decks.hpp"
#include "unit/output/output_decks.hpp"

namespace myodyn::verification {
namespace {

std::vector<std::string> read_lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::vector<double> numbers(const std::string& s) {
    std::stringstream ss(s);
    std::vector<double> v;
    for (std::string w; ss >> w;) v.push_back(std::stod(w));
    return v;
}

double after(const std::string& line, const std::string& key) {
    return std::stod(line.substr(line.find(key) + key.size()));
}

// |a - b| within the rounding of a printed value with `digits` significant digits.
void expect_printed(double printed, double exact, int digits, const std::string& what) {
    const double tol = 0.51 * std::pow(10.0, 1 - digits) * std::fabs(exact) + 1e-98;
    EXPECT_NEAR(printed, exact, tol) << what;
}

class OutputAscii : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // One folder per process: ctest runs each test of the suite in its own process, in parallel.
        dir_ = test::temp_dir("output_ascii_" + std::to_string(::getpid()));
        test::write_file(dir_ + "/deck.k", test::output_deck({}));
        const auto r = test::run_cli({"run", dir_ + "/deck.k", "-o", dir_ + "/out", "--threads", "1", "-q"});
        ASSERT_EQ(r.exit_code, 0) << r.output;
        dir_ += "/out";
    }
    static std::string dir_;
};
std::string OutputAscii::dir_;

TEST_F(OutputAscii, NodoutEqualsNodoutCsv) {
    // Blocks: "n o d a l   p r i n t   o u t ... s t e p N ... ( at time T )", the column
    // header, then one line per node: id in columns 1-9, then 12 values.
    struct Row { double time; long node; std::vector<double> v; };
    std::vector<Row> rows;
    double time = -1;
    for (const std::string& l : read_lines(dir_ + "/nodout")) {
        if (l.find("n o d a l   p r i n t   o u t") != std::string::npos) time = after(l, "( at time");
        else if (time >= 0 && l.size() > 9 && l.find("nodal point") == std::string::npos && l.find('E') != std::string::npos)
            rows.push_back({time, std::stol(l.substr(0, 9)), numbers(l.substr(9))});
    }
    const auto csv = test::read_csv(dir_ + "/nodout.csv");
    ASSERT_EQ(rows.size(), csv.rows.size());
    const char* cols[12] = {"ux", "uy", "uz", "vx", "vy", "vz", "ax", "ay", "az", "x", "y", "z"};
    for (std::size_t i = 0; i < rows.size(); ++i) {
        expect_printed(rows[i].time, csv.rows[i][0], 8, "time");
        EXPECT_EQ(rows[i].node, static_cast<long>(csv.rows[i][1]));
        ASSERT_EQ(rows[i].v.size(), 12u);
        for (int k = 0; k < 12; ++k) expect_printed(rows[i].v[k], csv.rows[i][csv.column(cols[k])], 5, cols[k]);
    }
}

// glstat's blocks: " label.........value", the label padded with dots to column 32, the value
// (%14.5E) in columns 33-46; a block starts at " dt of cycle". `on_line` sees each label and what
// follows the value (e.g. " wall# 1").
std::vector<std::map<std::string, double>> glstat_blocks(
    const std::string& path, const std::function<void(const std::string&, const std::string&)>& on_line = {}) {
    std::vector<std::map<std::string, double>> blocks;
    for (const std::string& l : read_lines(path)) {
        if (l.find(" dt of cycle") == 0) blocks.emplace_back();
        else if (!blocks.empty() && l.size() >= 46 && l[31] == '.') {
            std::string label = l.substr(1, 31);
            while (!label.empty() && (label.back() == '.' || label.back() == ' ')) label.pop_back();
            blocks.back()[label] = std::stod(l.substr(32, 14));
            if (on_line) on_line(label, l.substr(46));
        }
    }
    return blocks;
}

TEST_F(OutputAscii, GlstatEqualsGlstatCsv) {
    std::vector<std::map<std::string, double>> blocks = glstat_blocks(dir_ + "/glstat");  // operator[] below
    const auto csv = test::read_csv(dir_ + "/glstat.csv");
    ASSERT_EQ(blocks.size(), csv.rows.size());
    const std::map<std::string, std::string> twin = {
        {"time", "time"}, {"time step", "dt"}, {"kinetic energy", "kinetic"}, {"internal energy", "internal"},
        {"hourglass energy", "hourglass"}, {"system damping energy", "damping"}, {"sliding interface energy", "contact"},
        {"external work", "external_work"}, {"total energy", "total"}, {"total energy / initial energy", "energy_ratio"}};
    // No rigid wall in this deck: no stonewall line, the sliding interface energy is all of
    // glstat.csv's contact column (OutputAsciiWalls checks the split).
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        for (const auto& [label, column] : twin) {
            ASSERT_EQ(blocks[i].count(label), 1u) << label;
            expect_printed(blocks[i][label], csv.rows[i][csv.column(column)], 6, label);
        }
        EXPECT_EQ(blocks[i].count("stonewall energy"), 0u);
        EXPECT_EQ(blocks[i]["number of nodes"], 25);
        EXPECT_EQ(blocks[i]["number of elements"], 28);
    }
}

TEST_F(OutputAscii, EloutEqualsEloutCsv) {
    // Trusses: "beam/truss # = id ... part ID = p ... material type= m", the resultants header,
    // then the values (axial first). Solids: "id-part", then "ipt state 6 stresses effsg yield".
    std::vector<std::pair<long, std::vector<double>>> beams, solids;
    const auto lines = read_lines(dir_ + "/elout");
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.find("beam/truss # =") != std::string::npos) {
            EXPECT_EQ(after(l, "part ID  ="), 2);
            EXPECT_EQ(after(l, "material type="), 1);
            ASSERT_NE(lines[i + 2].find("resultants      axial"), std::string::npos);
            beams.emplace_back(static_cast<long>(after(l, "beam/truss # =")), numbers(lines[i + 3]));
        } else if (l.size() == 16 && l[8] == '-') {
            std::stringstream ipt(lines[i + 1]);
            int point = 0;
            std::string state;
            ipt >> point >> state;
            EXPECT_EQ(point, 1);
            EXPECT_EQ(state, "elastic");
            EXPECT_EQ(std::stol(l.substr(9)), 1);  // part of the solids
            std::string rest;
            std::getline(ipt, rest);
            solids.emplace_back(std::stol(l.substr(0, 8)), numbers(rest));
        }
    }
    const auto csv = test::read_csv(dir_ + "/elout.csv");
    std::size_t b = 0, s = 0;
    for (const auto& row : csv.rows) {
        const long id = static_cast<long>(row[1]);
        if (id > 1000) {
            ASSERT_LT(b, beams.size());
            EXPECT_EQ(beams[b].first, id);
            ASSERT_EQ(beams[b].second.size(), 6u);
            expect_printed(beams[b].second[0], row[csv.column("axial_force")], 4, "axial");
            ++b;
        } else {
            ASSERT_LT(s, solids.size());
            EXPECT_EQ(solids[s].first, id);
            ASSERT_EQ(solids[s].second.size(), 8u);
            const char* cols[7] = {"sxx", "syy", "szz", "sxy", "syz", "szx", "von_mises"};
            for (int k = 0; k < 7; ++k) expect_printed(solids[s].second[k], row[csv.column(cols[k])], 5, cols[k]);
            ++s;
        }
    }
    EXPECT_EQ(b, beams.size());
    EXPECT_EQ(s, solids.size());
    EXPECT_EQ(b, 2u * 11);
}

TEST_F(OutputAscii, SpcforcEqualsSpcforcCsv) {
    const auto csv = test::read_csv(dir_ + "/spcforc.csv");
    std::size_t k = 0;
    double time = -1, sum[3] = {0, 0, 0};
    for (const std::string& l : read_lines(dir_ + "/spcforc")) {
        if (l.find(" output at time =") == 0) {
            time = after(l, "=");
            sum[0] = sum[1] = sum[2] = 0;
        } else if (l.find(" node=") == 0) {
            ASSERT_LT(k, csv.rows.size());
            const auto& row = csv.rows[k++];
            expect_printed(time, row[0], 6, "time");
            EXPECT_EQ(after(l, "node="), row[1]);
            const auto f = numbers(l.substr(l.find("forces =") + 8, 42));
            ASSERT_EQ(f.size(), 3u);
            for (int j = 0; j < 3; ++j) {
                expect_printed(f[static_cast<std::size_t>(j)], row[2 + static_cast<std::size_t>(j)], 5, "force");
                sum[j] += row[2 + static_cast<std::size_t>(j)];
            }
        } else if (l.find("force resultants") != std::string::npos) {
            const auto f = numbers(l.substr(l.find('=') + 1));
            for (int j = 0; j < 3; ++j) expect_printed(f[static_cast<std::size_t>(j)], sum[j], 5, "resultant");
        }
    }
    EXPECT_EQ(k, csv.rows.size());
}

TEST_F(OutputAscii, MatsumPartsAddUpToGlstat) {
    // "mat.#= id   inten= ..  kinen= ..", "x-mom= ..", "hgeng= .. +mass= ..", per "time =" block.
    std::vector<std::pair<double, double>> per_time;  // kinetic, internal summed over parts
    int parts = 0;
    for (const std::string& l : read_lines(dir_ + "/matsum")) {
        if (l.find(" time =") == 0) per_time.emplace_back(0, 0), parts = 0;
        else if (l.find("mat.#=") != std::string::npos) {
            per_time.back().first += after(l, "kinen=");
            per_time.back().second += after(l, "inten=");
            ++parts;
            EXPECT_EQ(after(l, "mat.#="), parts);
        }
    }
    const auto csv = test::read_csv(dir_ + "/glstat.csv");
    ASSERT_EQ(per_time.size(), csv.rows.size());
    for (std::size_t i = 0; i < per_time.size(); ++i) {
        expect_printed(per_time[i].first, csv.rows[i][csv.column("kinetic")], 4, "kinetic");
        // The parts' inten is their share of the stress work the solver integrates (matsum sums the
        // per-task work by part), so the parts add up to glstat's internal energy to the printed
        // precision: 4 digits per part, two parts, plus round-off of the two sums (1e-15).
        const double internal = csv.rows[i][csv.column("internal")];
        EXPECT_NEAR(per_time[i].second, internal, 2 * 0.51e-3 * std::fabs(internal) + 1e-98) << "internal at row " << i;
    }
}

TEST_F(OutputAscii, GlstatNamesTheElementControllingTheStep) {
    // " dt of cycle%8d is controlled by <type>%10d of part%10d" (the type left-aligned in 10).
    int lines = 0;
    for (const std::string& l : read_lines(dir_ + "/glstat")) {
        if (l.find(" dt of cycle") != 0) continue;
        ++lines;
        ASSERT_NE(l.find(" is controlled by "), std::string::npos) << l;
        const std::string rest = l.substr(l.find(" is controlled by ") + 18);
        ASSERT_EQ(rest.size(), 10u + 10 + 8 + 10) << l;
        const std::string type = rest.substr(0, rest.find(' '));
        const long element = std::stol(rest.substr(10, 10));
        const long part = std::stol(rest.substr(28));
        EXPECT_EQ(rest.substr(20, 8), " of part");
        // Either a tet of the beam (part 1, ids 1..24) or a truss (LS-DYNA: beam) of the chain.
        if (type == "solid") {
            EXPECT_EQ(part, 1);
            EXPECT_TRUE(element >= 1 && element <= 24) << l;
        } else {
            EXPECT_EQ(type, "beam") << l;
            EXPECT_EQ(part, 2);
            EXPECT_TRUE(element >= 1001 && element <= 1004) << l;
        }
    }
    EXPECT_EQ(lines, 11);
}

// The regression deck with penalty contact and a rigid wall: rcforc, rwforc and glstat's
// stonewall line against rcforc.csv, rwforc.csv and glstat.csv of the same run.
class OutputAsciiWalls : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = test::temp_dir("output_ascii_walls_" + std::to_string(::getpid()));
        const std::string deck = std::string(MYODYN_SOURCE_DIR) + "/tests/regression/cube_slide_contact/deck.k";
        const auto r = test::run_cli({"run", deck, "-o", dir_, "--threads", "1", "-q"});
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    static std::string dir_;
};
std::string OutputAsciiWalls::dir_;

// CSV rows split at commas, words kept (rcforc.csv's side column).
std::vector<std::vector<std::string>> csv_fields(const std::string& path) {
    std::vector<std::vector<std::string>> out;
    const auto lines = read_lines(path);
    for (std::size_t i = 1; i < lines.size(); ++i) {
        std::vector<std::string> f;
        std::stringstream ss(lines[i]);
        for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
        out.push_back(f);
    }
    return out;
}

TEST_F(OutputAsciiWalls, RcforcEqualsRcforcCsv) {
    // "  slave %11d time%12.5E  x %12.5E  y %12.5E  z %12.5E mass %12.5E", then the master line:
    // side in columns 3-8, interface id in 9-19, " time" in 20-24, then key/value pairs.
    const auto csv = csv_fields(dir_ + "/rcforc.csv");
    std::size_t k = 0, touched = 0;
    for (const std::string& l : read_lines(dir_ + "/rcforc")) {
        if (l.rfind("  slave ", 0) != 0 && l.rfind("  master", 0) != 0) continue;
        ASSERT_LT(k, csv.size());
        const auto& row = csv[k++];
        std::string side = l.substr(2, 6);
        while (side.back() == ' ') side.pop_back();
        EXPECT_EQ(side, row[2]);
        EXPECT_EQ(std::stol(l.substr(8, 11)), std::stol(row[1]));
        EXPECT_EQ(l.substr(19, 5), " time");
        expect_printed(std::stod(l.substr(24, 12)), std::stod(row[0]), 6, "time");
        const char* keys[3] = {"  x ", "  y ", "  z "};
        for (int j = 0; j < 3; ++j) {
            const std::size_t at = l.find(keys[j]);
            ASSERT_NE(at, std::string::npos) << l;
            expect_printed(std::stod(l.substr(at + 4, 12)), std::stod(row[3 + static_cast<std::size_t>(j)]), 6, keys[j]);
        }
        // The mass of the side's nodes in contact: positive while the side carries a force, 0 when not.
        const std::size_t at = l.find(" mass ");
        ASSERT_NE(at, std::string::npos) << l;
        const double mass = std::stod(l.substr(at + 6, 12));
        bool loaded = false;
        for (std::size_t j = 0; j < 3; ++j) loaded = loaded || std::stod(row[3 + j]) != 0;
        if (loaded) EXPECT_GT(mass, 0.0) << l;
        else EXPECT_EQ(mass, 0.0) << l;
        touched += loaded;
        EXPECT_EQ(l.size(), 2u + 6 + 11 + 5 + 12 + 3 * (4 + 12) + 6 + 12) << l;
    }
    EXPECT_EQ(k, csv.size());
    EXPECT_GT(k, 10u);
    EXPECT_GT(touched, 0u) << "the contact never carried a force";
}

TEST_F(OutputAsciiWalls, RwforcEqualsRwforcCsv) {
    // After the "time wall# normal-force x-force y-force z-force" header, one line per wall and
    // time: %12.5E%8d%15.6E%15.6E%15.6E%15.6E.
    const auto csv = test::read_csv(dir_ + "/rwforc.csv");
    std::size_t k = 0;
    bool header = false, pushed = false;
    for (const std::string& l : read_lines(dir_ + "/rwforc")) {
        if (l.find("wall#") != std::string::npos && l.find("normal-force") != std::string::npos) {
            header = true;
            continue;
        }
        if (!header || l.size() != 12 + 8 + 4 * 15) continue;
        ASSERT_LT(k, csv.rows.size());
        const auto& row = csv.rows[k++];
        expect_printed(std::stod(l.substr(0, 12)), row[0], 6, "time");
        EXPECT_EQ(std::stol(l.substr(12, 8)), static_cast<long>(row[1]));
        for (std::size_t j = 0; j < 3; ++j) expect_printed(std::stod(l.substr(35 + 15 * j, 15)), row[2 + j], 7, "force");
        // The wall's normal is -x (tail x = 16, head x = 15): the normal force is -fx.
        expect_printed(std::stod(l.substr(20, 15)), -row[2], 7, "normal force");
        pushed = pushed || row[2] < 0;
    }
    EXPECT_EQ(k, csv.rows.size());
    EXPECT_TRUE(pushed) << "the cube never reached the wall";
}

TEST_F(OutputAsciiWalls, GlstatStonewallAndSlidingEnergyAddUpToTheCsvContactEnergy) {
    int wall_suffix = 0;
    std::vector<std::map<std::string, double>> blocks =
        glstat_blocks(dir_ + "/glstat", [&](const std::string& label, const std::string& rest) {
            if (label == "stonewall energy") wall_suffix += rest == " wall# 1";
        });
    const auto csv = test::read_csv(dir_ + "/glstat.csv");
    ASSERT_EQ(blocks.size(), csv.rows.size());
    EXPECT_EQ(wall_suffix, static_cast<int>(blocks.size()));
    double wall_max = 0;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        ASSERT_EQ(blocks[i].count("stonewall energy"), 1u);
        const double contact = csv.rows[i][csv.column("contact")];
        const double sum = blocks[i]["stonewall energy"] + blocks[i]["sliding interface energy"];
        // Two values of 6 digits each.
        EXPECT_NEAR(sum, contact, 0.51e-5 * (std::fabs(blocks[i]["stonewall energy"]) +
                                             std::fabs(blocks[i]["sliding interface energy"])) + 1e-98);
        wall_max = std::max(wall_max, blocks[i]["stonewall energy"]);
    }
    EXPECT_GT(wall_max, 0) << "the wall took no energy";
}

}  // namespace
}  // namespace myodyn::verification
