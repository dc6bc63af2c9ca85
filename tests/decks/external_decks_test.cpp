// Real decks written by others (../shared/decks, see its MANIFEST.md): myodyn must read every
// entry deck without an input error and name what it does not support. Skipped where the shared
// folder is absent (a plain clone of the project).
#include <algorithm>
#include <filesystem>
#include <iterator>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "io/compile.hpp"
#include "io/deck.hpp"
#include "io/write_deck.hpp"
#include "support/decks.hpp"
#include "unit/io/model_equal.hpp"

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

// What an entry deck holds, counted by tests/decks/count_external_decks.py: a script independent
// of myodyn that follows the *INCLUDEs itself and counts data lines per keyword (*NODE lines;
// *ELEMENT_SOLID records by their distinct nodes; *ELEMENT_BEAM lines; *ELEMENT_SHELL lines and
// *ELEMENT_SHELL_THICKNESS line pairs; 2 lines per *PART/*PART_AVERAGED part and 3 per
// *PART_CONTACT part; one material per *MAT_* block; one curve per *DEFINE_CURVE(_TITLE) block).
// Run it to regenerate the numbers below. Cross-checks: MANIFEST.md (1512 solids and 256 shells
// of ball and plate, 5664 hex of the projectile, ~2.4k car shells, 126 *MAT_MUSCLE_TITLE),
// `grep -c` of the keyword lines (VIVA+ parts, *MAT_* blocks, curves) and, for the MAT_156 cases,
// reading the decks.
struct Expected {
    const char* deck;  // relative to ../shared/decks
    index_t nodes, hex8, tet4, trusses, shells, discretes;
    std::size_t parts;
    int material_cards;    // *MAT_* blocks in the deck and its includes
    std::size_t materials;  // of them, those of a law myodyn has, less those using a feature of
                            // it that myodyn refuses (VIVA+: *MAT_HYPERELASTIC_RUBBER 602010 with
                            // G = 0.5); the rest is listed unsupported
    std::size_t curves, curve_functions, functions, tabulated_functions;
    bool allow_missing_includes = false;
};

// Each of the 51 MAT_156 benchmark cases (NAME/NAME.k inside the case folders of
// active_passive_force_length/ and force_velocity/): one truss between 2 nodes, one *MAT_156, the
// case's curves 3, 4, 9 and the muscle's 3 (catsoleusHL1997Mat156.k), its two
// *DEFINE_CURVE_FUNCTIONs, the activation *DEFINE_FUNCTION and the *DEFINE_FUNCTION_TABULATED.
constexpr Expected k_mat156_case{"", 2, 0, 0, 1, 0, 0, 1, 1, 1, 6, 2, 1, 1};
constexpr std::size_t k_mat156_cases = 21 + 30;  // 20 active + 1 passive; 28 velocities + 2 isometric

// The other entry decks of MANIFEST.md. The VIVA+ main file lacks 18 of its includes (the count
// script lists them); its neck-muscle fragment also reads alone. The other VIVA+ fragments and
// car6_crash_v223.k are includes only: read alone they name the parameter or the material their
// main file defines (a genuine input error), so they are not entry decks.
constexpr Expected k_other_decks[] = {
    // deck                                            nodes   hex8 tet4 truss shell disc parts mat law curves cf f tf
    {"pydyna_ball_plate/ball_plate.k",                  1940,  1512, 0,  0,    256,  0,   2,    2,   1,  0,     0, 0, 0},
    {"pydyna_case_projectile/projectile.k",             7668,  5664, 0,  0,    0,    0,   2,    2,   0,  0,     0, 0, 0},
    {"lsopt_car6_simplified_car/main_v223.k",           2378,  0,    0,  0,    2424, 0,   7,    7,   0,  0,     0, 0, 0},
    {"lsopt_car6_simplified_car/main_v223_param.k",     2378,  0,    0,  0,    2424, 0,   7,    7,   0,  0,     0, 0, 0},
    {"lsopt_car6_simplified_car/car6_crash_original.k", 1573,  0,    0,  0,    1534, 0,   8,    8,   1,  0,     0, 0, 0},
    {"dynakw_airfilled_sphere/airfilled.sphere.k",      786,   0,    0,  0,    745,  0,   2,    2,   2,  2,     0, 0, 0},
    {"vivaplus_fragments/vivaplus-50F-pedestrian_TB024.key",
                                                        0,     0,    0,  0,    0,    0,   380,  465, 236, 204,  0, 0, 0, true},
    {"vivaplus_fragments/vivaplus-22-Neck-Muscles.k",   0,     0,    0,  0,    0,    0,   252,  126, 126, 4,    0, 0, 0},
};

std::vector<fs::path> mat156_case_decks() {
    std::vector<fs::path> out;
    const fs::path mat156 = decks_dir() / "mat156_single_muscle/MPP_R931/mat156";
    if (fs::is_directory(mat156))
        for (const auto& group : fs::directory_iterator(mat156))
            if (group.is_directory())
                for (const auto& c : fs::directory_iterator(group.path()))
                    if (c.is_directory() && fs::exists(c.path() / (c.path().filename().string() + ".k")))
                        out.push_back(c.path() / (c.path().filename().string() + ".k"));
    std::sort(out.begin(), out.end());
    return out;
}

// Every entry deck with what it must hold.
std::vector<std::pair<fs::path, Expected>> entry_decks() {
    std::vector<std::pair<fs::path, Expected>> out;
    for (const fs::path& deck : mat156_case_decks()) out.emplace_back(deck, k_mat156_case);
    for (const Expected& x : k_other_decks) out.emplace_back(decks_dir() / x.deck, x);
    return out;
}

// The number `myodyn check` prints on the line "<what>: N", or -1.
long printed_count(const std::string& output, const std::string& what) {
    const std::size_t at = output.find("\n" + what + ": ");
    return at == std::string::npos ? -1 : std::stol(output.substr(at + what.size() + 3));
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

TEST(ExternalDecks, EveryEntryDeckIsCheckedWithoutInputErrorAndPrintsItsCounts) {
    SKIP_WITHOUT_SHARED_DECKS();
    EXPECT_EQ(mat156_case_decks().size(), k_mat156_cases);
    for (const auto& [deck, x] : entry_decks()) {
        std::vector<std::string> args = {"check", deck.string()};
        if (x.allow_missing_includes) args.insert(args.begin() + 1, "--allow-missing-includes");
        const test::CliResult r = test::run_cli(args);
        SCOPED_TRACE(deck.string() + "\n" + r.output);
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << "exit " << r.exit_code;
        if (r.exit_code == 3) expect_named_unsupported_rows(r.output);
        EXPECT_EQ(printed_count(r.output, "nodes"), x.nodes);
        EXPECT_EQ(printed_count(r.output, "elements"), x.hex8 + x.tet4 + x.trusses + x.shells + x.discretes);
        EXPECT_EQ(printed_count(r.output, "parts"), static_cast<long>(x.parts));
        EXPECT_EQ(printed_count(r.output, "curves"), static_cast<long>(x.curves));
    }
}

index_t count_elements(const Model& m, ElementType type) {
    index_t n = 0;
    for (const ElementBlock& b : m.blocks)
        if (b.type == type) n += b.n_elements;
    return n;
}

TEST(ExternalDecks, EveryEntryDeckHoldsWhatAnIndependentCountFinds) {
    SKIP_WITHOUT_SHARED_DECKS();
    for (const auto& [deck, x] : entry_decks()) {
        SCOPED_TRACE(deck.string());
        const io::CompileResult r =
            io::compile_deck(io::read_deck(deck.string(), io::ReadOptions{x.allow_missing_includes}));
        const Model& m = r.model;
        EXPECT_EQ(m.n_nodes(), x.nodes);
        EXPECT_EQ(count_elements(m, ElementType::hex8), x.hex8);
        EXPECT_EQ(count_elements(m, ElementType::tet4), x.tet4);
        EXPECT_EQ(count_elements(m, ElementType::truss), x.trusses);
        EXPECT_EQ(m.shells.size(), x.shells);
        EXPECT_EQ(m.discretes.size(), x.discretes);
        EXPECT_EQ(m.parts.size(), x.parts);
        int material_cards = 0;
        for (const io::KeywordUse& k : r.keywords)
            if (k.keyword.rfind("*MAT_", 0) == 0) material_cards += k.count;
        EXPECT_EQ(material_cards, x.material_cards);
        EXPECT_EQ(m.materials.size(), x.materials);
        EXPECT_EQ(m.curves.size(), x.curves);
        EXPECT_EQ(m.curve_functions.size(), x.curve_functions);
        EXPECT_EQ(m.functions.size(), x.functions);
        EXPECT_EQ(m.tabulated_functions.size(), x.tabulated_functions);
    }
}

// io::write_deck over every entry deck: the Model read from the deck, written and read again, is
// the same Model bit for bit, and writing that one gives the same text. Materials and sections of
// keywords myodyn does not read (VIVA+: *MAT_FABRIC, *MAT_SPRING_NONLINEAR_ELASTIC, *SECTION_BEAM
// ELFORM 1 ...) are written back as read, so every part is written. The one thing the writer cannot
// write is an element set naming elements that were not read (VIVA+, read past missing includes):
// named in the report, and the Model read back is the first one without it.
TEST(ExternalDecks, EveryEntryDeckRoundTripsThroughTheWriter) {
    SKIP_WITHOUT_SHARED_DECKS();
    std::size_t with_rigid = 0, with_walls = 0, with_contact = 0, with_unsimulated = 0, with_unread = 0;
    for (const auto& [deck, x] : entry_decks()) {
        SCOPED_TRACE(deck.string());
        const io::CompileResult first =
            io::compile_deck(io::read_deck(deck.string(), io::ReadOptions{x.allow_missing_includes}));
        io::WriteReport report;
        const std::string text = io::deck_text(first.model, &report);
        with_rigid += first.model.rigid.empty() ? 0 : 1;
        with_walls += first.model.rigid_walls.empty() ? 0 : 1;
        with_contact += first.model.contact.empty() ? 0 : 1;
        with_unsimulated += first.model.unsimulated_materials.empty() ? 0 : 1;
        with_unread += first.model.unread_materials.empty() && first.model.unread_sections.empty() ? 0 : 1;
        Model expected = first.model;
        std::vector<Part> kept;
        std::size_t n_unread = 0;
        const auto in = [](const auto& list, id_t id) {
            return std::any_of(list.begin(), list.end(), [&](const auto& u) { return u.id == id; });
        };
        for (const Part& p : expected.parts) {
            if ((p.section != k_no_index || in(expected.unread_sections, p.section_id)) &&
                (p.material != k_no_index || in(expected.unsimulated_materials, p.material_id) ||
                 in(expected.unread_materials, p.material_id))) {
                kept.push_back(p);
                continue;
            }
            const std::string named = fmt::format("part {} and its elements: its ", p.id);
            EXPECT_TRUE(n_unread < report.omitted.size() && report.omitted[n_unread].rfind(named, 0) == 0)
                << "part " << p.id << " is not named first in the report";
            ++n_unread;
        }
        // And element sets naming elements that were not read (a missing include).
        std::vector<ElementSet> kept_sets;
        for (const ElementSet& set : expected.shell_sets) {
            if (!x.allow_missing_includes) {
                kept_sets.push_back(set);
                continue;
            }
            const std::string named = fmt::format("*SET_SHELL_LIST {}: its element ", set.id);
            EXPECT_TRUE(n_unread < report.omitted.size() && report.omitted[n_unread].rfind(named, 0) == 0)
                << "set " << set.id << " is not named in the report";
            ++n_unread;
        }
        EXPECT_EQ(report.omitted.size(), n_unread) << (report.omitted.empty() ? "" : report.omitted.back());
        if (n_unread > 0) {
            ASSERT_EQ(expected.n_elements() + expected.shells.size() + expected.discretes.size(), 0);
            expected.parts = kept;
            expected.shell_sets = kept_sets;
        }
        const io::CompileResult second = io::compile_deck(io::read_deck_from_string(text, "written.k"));
        test::expect_same_model(expected, second.model);
        EXPECT_EQ(io::deck_text(second.model), text);
    }
    // The decks exercise what the writer gained: rigid bodies (the ball), rigid walls (the car's
    // ground, all three car decks), contact (ball on plate) and plastic / null materials.
    EXPECT_GE(with_rigid, 1u);
    EXPECT_GE(with_walls, 3u);
    EXPECT_GE(with_contact, 1u);
    EXPECT_GE(with_unsimulated, 3u);
    EXPECT_GE(with_unread, 1u);  // VIVA+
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

// The VIVA+ main file through the command line: the public copy lacks 18 of its includes (the
// node and element files among them). `myodyn check` stops at the first, naming it and the line
// of its *INCLUDE; with --allow-missing-includes it reads the rest and lists every missing file
// with its *INCLUDE line (names and lines from tests/decks/count_external_decks.py). Exit 3 then,
// not 0: the fragments use keywords myodyn does not run (listed by name).
TEST(ExternalDecks, VivaPlusCheckNamesEachMissingIncludeAndReadsOnWhenAllowed) {
    SKIP_WITHOUT_SHARED_DECKS();
    const fs::path deck = decks_dir() / "vivaplus_fragments/vivaplus-50F-pedestrian_TB024.key";
    const test::CliResult strict = test::run_cli({"check", deck.string()});
    EXPECT_EQ(strict.exit_code, 2) << strict.output;
    EXPECT_NE(strict.output.find("vivaplus-50F-pedestrian_TB024.key:74: *INCLUDE: field FILENAME: included file "
                                 "'vivaplus-50F-ped_TB024_nodes.k' not found"),
              std::string::npos)
        << strict.output;

    const test::CliResult r = test::run_cli({"check", "--allow-missing-includes", deck.string()});
    EXPECT_EQ(r.exit_code, 3) << r.output;
    const std::pair<const char*, int> missing[] = {
        {"vivaplus-50F-ped_TB024_nodes.k", 74},  {"vivaplus-controls.k", 76},
        {"vivaplus-joints.k", 80},               {"vivaplus-elements.k", 82},
        {"vivaplus-constraineds-contacts.k", 86}, {"vivaplus-misc.k", 88},
        {"vivaplus-10-Head.k", 90},              {"vivaplus-20-Neck.k", 94},
        {"vivaplus-30-Upper-Extremity.k", 96},   {"vivaplus-40-Thorax.k", 98},
        {"vivaplus-50-Abdomen.k", 100},          {"vivaplus-60-Pelvis.k", 102},
        {"vivaplus-constraineds-landmarks.k", 106}, {"vivaplus-50F-ped_TB024_reference_points.k", 108},
        {"vivaplus-90-outputs.k", 110},          {"vivaplus-91-outputs-elements.k", 112},
        {"vivaplus-80-Shoes.k", 114},            {"vivaplus-81-Shoes_Contact.k", 124},
    };
    for (const auto& [name, line] : missing)
        EXPECT_NE(r.output.find(fmt::format("  {}  (missing, included at {}:{})\n", name, deck.string(), line)),
                  std::string::npos)
            << name << "\n" << r.output;
    std::size_t listed = 0;
    for (std::size_t at = r.output.find("(missing, included at "); at != std::string::npos;
         at = r.output.find("(missing, included at ", at + 1))
        ++listed;
    EXPECT_EQ(listed, std::size(missing));
    expect_named_unsupported_rows(r.output);

    const io::Deck d = io::read_deck(deck.string(), io::ReadOptions{true});
    EXPECT_EQ(d.missing_includes.size(), std::size(missing));
    EXPECT_DOUBLE_EQ(d.find_parameter("LX_QuadL0", 0)->value, 364.2);
}

// Shells (read, not yet simulated) reach the Model with their parts and sections; the run is
// refused by name.
TEST(ExternalDecks, ShellDecksReadTheirShellsIntoTheModel) {
    SKIP_WITHOUT_SHARED_DECKS();
    // Node, element and part counts: EveryEntryDeckHoldsWhatAnIndependentCountFinds.
    struct ShellDeck {
        const char* deck;
        std::size_t shell_sections;
        const char* shell_keyword;
    };
    for (const ShellDeck& x : {ShellDeck{"pydyna_ball_plate/ball_plate.k", 1, "*ELEMENT_SHELL"},
                               ShellDeck{"dynakw_airfilled_sphere/airfilled.sphere.k", 2, "*ELEMENT_SHELL"},
                               ShellDeck{"lsopt_car6_simplified_car/main_v223.k", 7, "*ELEMENT_SHELL_THICKNESS"},
                               ShellDeck{"lsopt_car6_simplified_car/car6_crash_original.k", 8,
                                         "*ELEMENT_SHELL_THICKNESS"}}) {
        SCOPED_TRACE(x.deck);
        const io::CompileResult r = io::load_deck((decks_dir() / x.deck).string());
        const Model& m = r.model;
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
