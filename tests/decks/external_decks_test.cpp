// Real decks written by others (../shared/decks, see its MANIFEST.md): myodyn must read every
// entry deck without an input error and name what it does not support. Skipped where the shared
// folder is absent (a plain clone of the project).
#include <algorithm>
#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include "io/compile.hpp"
#include "support/decks.hpp"

namespace myodyn {
namespace {

namespace fs = std::filesystem;

fs::path decks_dir() { return fs::path(MYODYN_SHARED_DIR) / "decks"; }

#define SKIP_WITHOUT_SHARED_DECKS()                                                            \
    do {                                                                                       \
        if (!fs::is_directory(decks_dir()))                                                    \
            GTEST_SKIP() << "no external decks at " << decks_dir().string()                    \
                         << " (clone the shared folder beside the project to run these tests)"; \
    } while (0)

// Entry decks per MANIFEST.md: the MAT_156 case decks (NAME/NAME.k inside the case folders) and
// the named main files of the other folders.
std::vector<fs::path> entry_decks() {
    std::vector<fs::path> out;
    const fs::path mat156 = decks_dir() / "mat156_single_muscle/MPP_R931/mat156";
    if (fs::is_directory(mat156))
        for (const auto& group : fs::directory_iterator(mat156))
            if (group.is_directory())
                for (const auto& c : fs::directory_iterator(group.path()))
                    if (c.is_directory() && fs::exists(c.path() / (c.path().filename().string() + ".k")))
                        out.push_back(c.path() / (c.path().filename().string() + ".k"));
    for (const char* rel : {"pydyna_ball_plate/ball_plate.k", "pydyna_case_projectile/projectile.k",
                            "lsopt_car6_simplified_car/main_v223.k", "lsopt_car6_simplified_car/main_v223_param.k",
                            "lsopt_car6_simplified_car/car6_crash_original.k",
                            "dynakw_airfilled_sphere/airfilled.sphere.k"})
        if (fs::exists(decks_dir() / rel)) out.push_back(decks_dir() / rel);
    std::sort(out.begin(), out.end());
    return out;
}

// Every row of the unsupported list names a keyword with a count and a location.
void expect_named_unsupported_rows(const std::string& output) {
    const std::size_t at = output.find("unsupported keywords and features");
    ASSERT_NE(at, std::string::npos) << output;
    std::istringstream rows(output.substr(output.find('\n', at) + 1));
    const std::regex row(R"(^  \*[A-Z0-9_/\-]+.* x[0-9]+ +first at .+:[0-9]+$)");
    int n = 0;
    for (std::string line; std::getline(rows, line) && line.rfind("  ", 0) == 0; ++n)
        EXPECT_TRUE(std::regex_match(line, row)) << line;
    EXPECT_GT(n, 0);
}

TEST(ExternalDecks, EveryEntryDeckIsCheckedWithoutInputError) {
    SKIP_WITHOUT_SHARED_DECKS();
    const auto decks = entry_decks();
    EXPECT_GE(decks.size(), 50u) << "MANIFEST lists 48 MAT_156 cases and 6 other entry decks";
    for (const auto& deck : decks) {
        const test::CliResult r = test::run_cli({"check", deck.string()});
        SCOPED_TRACE(deck.string() + "\n" + r.output);
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << "exit " << r.exit_code;
        if (r.exit_code == 3) expect_named_unsupported_rows(r.output);
    }
}

TEST(ExternalDecks, Mat156CaseReadsParametersIncludesCurvesAndFunctions) {
    SKIP_WITHOUT_SHARED_DECKS();
    const fs::path deck = decks_dir() /
        "mat156_single_muscle/MPP_R931/mat156/active_passive_force_length/active_force_length_00/active_force_length_00.k";
    const io::Deck d = io::read_deck(deck.string());
    // Parameters from three files: the case, the shared case deck and the muscle parameters.
    EXPECT_DOUBLE_EQ(d.find_parameter("pathLenN0", 0)->value, 0.4);
    EXPECT_DOUBLE_EQ(d.find_parameter("lceOptAT", 0)->value, 0.0476046);
    EXPECT_DOUBLE_EQ(d.find_parameter("pathLen0", 0)->value, 0.4 * 0.0476046 + 0.0);
    EXPECT_DOUBLE_EQ(d.find_parameter("srm", 0)->value, 2.8332084 * 0.0476046 / 0.0476046);
    const io::CompileResult r = io::compile_deck(d);
    const Model& m = r.model;
    EXPECT_EQ(m.n_nodes(), 2);
    EXPECT_EQ(m.n_elements(), 1);
    EXPECT_EQ(m.parts.size(), 1u);
    EXPECT_EQ(m.curves.size(), 6u);
    ASSERT_EQ(m.functions.size(), 1u);
    EXPECT_EQ(m.functions[0].name, "ode28990210");
    EXPECT_EQ(m.functions[0].program.n_args, 5);
    ASSERT_EQ(m.tabulated_functions.size(), 1u);
    EXPECT_EQ(m.tabulated_functions[0].name, "stimFcn");
    EXPECT_DOUBLE_EQ(m.tabulated_functions[0].table.x[2], 1.00);  // &timeS1
    ASSERT_EQ(m.curve_functions.size(), 2u);
    EXPECT_EQ(m.curve_functions[1].id, 2899501);
    EXPECT_EQ(m.curve_functions[1].program.links[0].kind, ExternalLink::Kind::curve_function);
    // Node 2 sits at z = -pathLen0 (a -&name reference).
    EXPECT_DOUBLE_EQ(m.x0[5], -0.4 * 0.0476046);
    EXPECT_DOUBLE_EQ(m.control.end_time, 2.0);
}

TEST(ExternalDecks, VivaPlusMainFileNamesItsMissingIncludes) {
    SKIP_WITHOUT_SHARED_DECKS();
    const fs::path deck = decks_dir() / "vivaplus_fragments/vivaplus-50F-pedestrian_TB024.key";
    // The public copy lacks the node and element files: a genuine deck error.
    const test::CliResult r = test::run_cli({"check", deck.string()});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("vivaplus-50F-pedestrian_TB024.key:74: *INCLUDE: field FILENAME: included file "
                            "'vivaplus-50F-ped_TB024_nodes.k' not found"),
              std::string::npos)
        << r.output;
    // Read on past the missing files, the fragments that exist compile.
    const io::Deck d = io::read_deck(deck.string(), io::ReadOptions{true});
    EXPECT_GE(d.missing_includes.size(), 10u);
    EXPECT_DOUBLE_EQ(d.find_parameter("LX_QuadL0", 0)->value, 364.2);
    const io::CompileResult c = io::compile_deck(d);
    EXPECT_GT(c.model.parts.size(), 300u);
    EXPECT_FALSE(c.unsupported.empty());
}

// Shells (read, not yet simulated) reach the Model with their parts and sections; the run is
// refused by name.
TEST(ExternalDecks, ShellDecksReadTheirShellsIntoTheModel) {
    SKIP_WITHOUT_SHARED_DECKS();
    struct Expected {
        const char* deck;
        index_t nodes, solids, shells;
        std::size_t parts, shell_sections;
        const char* shell_keyword;
    };
    for (const Expected& x : {Expected{"pydyna_ball_plate/ball_plate.k", 1940, 1512, 256, 2, 1, "*ELEMENT_SHELL"},
                              Expected{"dynakw_airfilled_sphere/airfilled.sphere.k", 786, 0, 745, 2, 2, "*ELEMENT_SHELL"},
                              Expected{"lsopt_car6_simplified_car/main_v223.k", 2378, 0, 2424, 7, 7,
                                       "*ELEMENT_SHELL_THICKNESS"},
                              Expected{"lsopt_car6_simplified_car/car6_crash_original.k", 1573, 0, 1534, 8, 8,
                                       "*ELEMENT_SHELL_THICKNESS"}}) {
        SCOPED_TRACE(x.deck);
        const io::CompileResult r = io::load_deck((decks_dir() / x.deck).string());
        const Model& m = r.model;
        EXPECT_EQ(m.n_nodes(), x.nodes);
        EXPECT_EQ(m.n_elements(), x.solids);
        EXPECT_EQ(m.shells.size(), x.shells);
        EXPECT_EQ(m.parts.size(), x.parts);
        const auto shell_sections = std::count_if(m.sections.begin(), m.sections.end(),
                                                  [](const Section& s) { return s.kind == SectionKind::shell; });
        EXPECT_EQ(static_cast<std::size_t>(shell_sections), x.shell_sections);
        // Every shell is on a part with a *SECTION_SHELL.
        for (index_t p : m.shells.part) {
            const index_t sec = m.parts[static_cast<std::size_t>(p)].section;
            ASSERT_NE(sec, k_no_index);
            EXPECT_EQ(m.sections[static_cast<std::size_t>(sec)].kind, SectionKind::shell);
        }
        bool listed = false;
        for (const auto& k : r.keywords)
            listed |= k.keyword == x.shell_keyword && k.support == io::KeywordSupport::read_not_simulated;
        EXPECT_TRUE(listed);
    }
    // The car's shells carry their *ELEMENT_SHELL_THICKNESS values.
    const io::CompileResult car = io::load_deck((decks_dir() / "lsopt_car6_simplified_car/main_v223.k").string());
    EXPECT_EQ(car.model.shells.thickness.size(), 4u * 2424u);
}

TEST(ExternalDecks, VivaPlusFragmentsReadAveragedAndContactPartsShellAndDiscreteSections) {
    SKIP_WITHOUT_SHARED_DECKS();
    const fs::path deck = decks_dir() / "vivaplus_fragments/vivaplus-50F-pedestrian_TB024.key";
    const io::CompileResult r = io::compile_deck(io::read_deck(deck.string(), io::ReadOptions{true}));
    const Model& m = r.model;
    EXPECT_EQ(m.parts.size(), 380u);
    EXPECT_EQ(std::count_if(m.parts.begin(), m.parts.end(), [](const Part& p) { return p.averaged; }), 56);
    EXPECT_EQ(std::count_if(m.parts.begin(), m.parts.end(), [](const Part& p) { return p.has_contact_card; }), 4);
    EXPECT_EQ(std::count_if(m.sections.begin(), m.sections.end(),
                            [](const Section& s) { return s.kind == SectionKind::shell; }),
              34);
    EXPECT_EQ(std::count_if(m.sections.begin(), m.sections.end(),
                            [](const Section& s) { return s.kind == SectionKind::discrete; }),
              16);
    // The contact shell set names shells of a missing include: kept, with a warning.
    ASSERT_EQ(m.shell_sets.size(), 1u);
    EXPECT_EQ(m.shell_sets[0].id, 903003);
}

}  // namespace
}  // namespace myodyn
