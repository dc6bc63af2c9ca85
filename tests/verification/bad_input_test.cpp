// Malformed decks through the command line: each must fail with exit code 2 and a message that
// names the file, the line, the keyword and (where there is one) the field, so that a user can
// fix the deck without reading code.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "support/decks.hpp"

namespace myodyn {
namespace {

// A valid deck: a unit cube of 6 tets (nodes 1..8, elements 1..6, part 1) ...
std::string mesh() { return test::TetBox{}.mesh_cards(1); }
std::string part() { return test::elastic_solid_part(1, 1000.0, 1.0e6, 0.3); }
const std::string k_end = "*CONTROL_TERMINATION\n       1.0\n*END\n";
std::string valid() { return "*KEYWORD\n" + mesh() + part() + k_end; }

// 1-based number of the line on which the first occurrence of `needle` in `text` ends.
int line_of(const std::string& text, const std::string& needle) {
    const std::size_t at = text.find(needle);
    if (at == std::string::npos) throw std::runtime_error("marker not in deck: " + needle);
    const auto last = static_cast<std::ptrdiff_t>(at + needle.size() - 1);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + last, '\n'));
}

struct Case {
    const char* name;
    std::string deck;
    std::string marker;   // text on the line the message must name
    std::string keyword;  // e.g. "*NODE"
    std::string field;    // "" if the error has no field
    std::string message;  // substring of the explanation
};

std::vector<Case> cases() {
    const std::string v = valid();
    auto replace = [&](const std::string& from, const std::string& to) {
        std::string s = v;
        const std::size_t at = s.find(from);
        if (at == std::string::npos) throw std::runtime_error("not in deck: " + from);
        return s.replace(at, from.size(), to);
    };
    auto with = [&](const std::string& extra) { return "*KEYWORD\n" + mesh() + part() + extra + k_end; };
    const std::string node1 = "       1               0               0               0\n";
    const std::string shell_part = "*PART\nskin\n2,2,1\n*SECTION_SHELL\n2\n1.0\n";  // shells of part 2
    return {
        {"bad_number", replace("       1.0\n*END", "      1.0x\n*END"), "1.0x", "*CONTROL_TERMINATION", "ENDTIM",
         "'1.0x' is not a number"},
        // Long format ("+" suffix): 20-column fields, the bad value in the second one.
        {"bad_long_format_line", with("*LOAD_BODY_Z +\n                   1             9.81abc\n"), "9.81abc",
         "*LOAD_BODY_Z", "SF", "'9.81abc' is not a number"},
        {"fraction_in_integer_field", with("*DATABASE_HISTORY_NODE\n       2.5\n"), "       2.5",
         "*DATABASE_HISTORY_NODE", "ID1", "'2.5' is not an integer"},
        {"missing_required_card", with("*SECTION_BEAM\n         5         3\n"), "*SECTION_BEAM",
         "*SECTION_BEAM", "", "missing card: A RAMPT STRESS"},
        {"missing_required_field", with("*LOAD_BODY_Z\n          ,9.81\n"), ",9.81", "*LOAD_BODY_Z", "LCID",
         "required value is missing"},
        {"unknown_part_in_element", replace("       1       1       1", "       1      99       1"),
         "       1      99       1", "*ELEMENT_SOLID", "PID", "refers to part 99, which does not exist"},
        {"missing_node", replace("       6       1       1       6", "       6       1     999       6"), "       6       1     999",
         "*ELEMENT_SOLID", "N1", "node 999 does not exist"},
        {"duplicate_node", replace("*ELEMENT_SOLID", node1 + "*ELEMENT_SOLID"), "1               1\n" + node1, "*NODE", "NID",
         "node 1 is defined twice"},
        {"duplicate_element", replace("*PART", "       1       1       1       2       3       4       4       4       4       4\n*PART"),
         "       8       8       8       8       8\n       1       1       1       2       3       4", "*ELEMENT_SOLID", "EID",
         "element 1 is defined twice"},
        {"duplicate_part", with("*PART\nagain\n1,1,1\n"), "again\n1,1,1", "*PART", "PID", "part 1 is defined twice"},
        {"duplicate_material", with("*MAT_ELASTIC\n2,1000.,1e6,0.3\n*MAT_ELASTIC\n2,1000.,1e6,0.3\n"),
         "*MAT_ELASTIC\n2,1000.,1e6,0.3\n*MAT_ELASTIC\n2", "*MAT_ELASTIC", "MID", "material 2 is defined twice"},
        {"part_with_missing_section", replace("1,1,1", "1,42,1"), "1,42,1", "*PART", "SECID",
         "refers to section 42, which does not exist"},
        {"part_with_missing_material", replace("1,1,1", "1,1,43"), "1,1,43", "*PART", "MID",
         "refers to material 43, which does not exist"},
        {"too_many_free_format_fields", replace("       1.0\n*END", "1.0,0,0,0,0,0,7\n*END"), "1.0,0,0,0,0,0,7",
         "*CONTROL_TERMINATION", "", "more than 6 fields on a free-format card (extra value '7' in position 7)"},
        {"negative_density", replace("1,1000,", "1,-1000,"), "1,-1000,", "*MAT_ELASTIC", "RO",
         "density must be positive"},
        {"poisson_at_half", replace(",0.29999999999999999", ",0.5"), "1,1000,1000000,0.5", "*MAT_ELASTIC", "PR",
         "Poisson's ratio must be in (-1, 0.5)"},
        {"inverted_tet", replace("       1       1       1       2       4       8", "       1       1       2       1       4       8"),
         "       1       1       2       1       4       8", "*ELEMENT_SOLID", "N1", "tetrahedron 1 has negative volume"},
        {"zero_length_truss",
         "*KEYWORD\n*NODE\n1,0,0,0\n2,0,0,0\n*ELEMENT_BEAM\n       1       1       1       2\n" +
             test::elastic_truss_part(1, 1000.0, 1e6, 0.3, 1.0) + k_end,
         "       1       1       1       2", "*ELEMENT_BEAM", "N2", "truss 1 has zero length"},
        {"beam_element_in_solid_part", with("*ELEMENT_BEAM\n       9       1       1       2\n"), "       9       1       1       2",
         "*ELEMENT_BEAM", "PID", "element 9 is a truss but part 1 has a *SECTION_SOLID"},
        {"unknown_curve_in_load_body", with("*LOAD_BODY_Z\n        77       1.0\n"), "        77       1.0", "*LOAD_BODY_Z",
         "LCID", "curve 77 does not exist"},
        {"unknown_node_set_in_spc", with("*BOUNDARY_SPC_SET\n        55         0         1\n"), "        55         0         1",
         "*BOUNDARY_SPC_SET", "NSID", "node set 55 does not exist"},
        {"spc_flag_not_0_or_1", with("*BOUNDARY_SPC_NODE\n         1         0         2\n"), "         1         0         2",
         "*BOUNDARY_SPC_NODE", "DOFX", "must be 0 or 1, got 2"},
        {"constraint_code_out_of_range", replace(node1, "       1               0               0               0       9\n"),
         "               0       9", "*NODE", "TC", "constraint code 9 is not in 0..7"},
        {"curve_abscissa_not_increasing", with("*DEFINE_CURVE\n         3\n                 1.0                 0.0\n                 0.5                 1.0\n"),
         "                 0.5                 1.0", "*DEFINE_CURVE", "A1", "abscissa 0.5 does not increase"},
        {"data_before_first_keyword", "   1.0   2.0\n" + v, "   1.0   2.0", "", "", "data line before the first keyword"},
        {"undefined_parameter", replace("       1.0\n*END", "    &tend\n*END"), "    &tend", "*CONTROL_TERMINATION", "ENDTIM",
         "parameter 'tend' is not defined"},
        {"bad_parameter_expression", "*KEYWORD\n*PARAMETER_EXPRESSION\nR     tend 2.0*(1.0+\n" + mesh() + part() + k_end,
         "R     tend", "*PARAMETER_EXPRESSION", "EXPRESSION", "parameter 'tend'"},
        {"bad_function_body",
         with("*DEFINE_FUNCTION\n       100 filter\nfloat f(float x)\n{\n  y = x;\n  return y;\n}\n"), "  y = x;",
         "*DEFINE_FUNCTION", "FUNCTION", "function 100, line 3 of its text, column 3, at 'y': 'y' is not declared"},
        {"recursive_functions",
         with("*DEFINE_FUNCTION\n       101\nfloat f(float x) { return g(x); }\n*DEFINE_FUNCTION\n       102\nfloat g(float x) { return f(x); }\n"),
         "       101", "*DEFINE_FUNCTION", "FUNCTION", "recursion is not supported: f -> g -> f"},
        {"curve_function_unknown_curve", with("*DEFINE_CURVE_FUNCTION\n        20\nMIN(LC21, 1.0)\n"), "        20",
         "*DEFINE_CURVE_FUNCTION", "FUNCTION", "refers to curve 21 (LC21), which does not exist"},
        // Keywords read, not yet simulated: their fields are checked like any other.
        {"shell_in_a_solid_part", with("*ELEMENT_SHELL\n    4711       1       1       2       3       4\n"), "    4711",
         "*ELEMENT_SHELL", "PID", "element 4711 is a shell element but part 1 has no *SECTION_SHELL"},
        {"shell_missing_node", with(shell_part + "*ELEMENT_SHELL\n    4711       2       1       2     999       4\n"),
         "    4711", "*ELEMENT_SHELL", "N3", "node 999 does not exist"},
        {"shell_negative_thickness",
         with(shell_part + "*ELEMENT_SHELL_THICKNESS\n    4711       2       1       2       3       4\n-1.0,1,1,1\n"),
         "-1.0,1,1,1", "*ELEMENT_SHELL_THICKNESS", "THIC1", "must not be negative"},
        {"shell_thickness_card_missing", with(shell_part + "*ELEMENT_SHELL_THICKNESS\n    4711       2       1       2       3       4\n"),
         "    4711", "*ELEMENT_SHELL_THICKNESS", "EID", "without its THIC1..THIC4 BETA card"},
        {"section_shell_bad_number", with("*SECTION_SHELL\n4711,2,1.0x\n1.0\n"), "4711,2,1.0x", "*SECTION_SHELL", "SHRF",
         "'1.0x' is not a number"},
        {"section_shell_without_thickness_card", with("*SECTION_SHELL\n    4711\n"), "*SECTION_SHELL", "*SECTION_SHELL",
         "T1", "missing card: T1 T2 T3 T4"},
        {"section_discrete_dro_out_of_range", with("*SECTION_DISCRETE\n4711,5\n"), "4711,5", "*SECTION_DISCRETE", "DRO",
         "must be in 0..1, got 5"},
        {"discrete_print_flag_out_of_range", with("*ELEMENT_DISCRETE\n    4711       1       1       2       0             1.0       7\n"),
         "    4711", "*ELEMENT_DISCRETE", "PF", "must be in 0..1, got 7"},
        {"set_solid_unknown_element", with("*SET_SOLID\n      4711\n        99\n"), "      4711", "*SET_SOLID", "EID",
         "set 4711: solid element 99 does not exist"},
        {"set_shell_range_reversed", with("*SET_SHELL_LIST_GENERATE\n      4711\n        30        20\n"),
         "        30        20", "*SET_SHELL_LIST_GENERATE", "E1", "range end 20 is below its start 30"},
        {"part_contact_without_contact_card", with("*PART_CONTACT\nskin\n4711,1,1\n"), "*PART_CONTACT", "*PART_CONTACT",
         "PID", "missing card"},
        {"part_contact_bad_friction", with("*PART_CONTACT\nskin\n4711,1,1\n0.3x\n"), "0.3x", "*PART_CONTACT", "FS",
         "'0.3x' is not a number"},
        {"control_solid_esort_out_of_range", with("*CONTROL_SOLID\n         9\n"), "         9", "*CONTROL_SOLID", "ESORT",
         "must be in 0..4, got 9"},
        {"control_energy_flag_out_of_range", with("*CONTROL_ENERGY\n         2         3\n"), "         2         3",
         "*CONTROL_ENERGY", "RWEN", "must be in 0..2, got 3"},
        {"control_damping_negative_cycles", with("*CONTROL_DAMPING\n        -5\n"), "        -5", "*CONTROL_DAMPING",
         "NRCYCK", "must not be negative"},
        {"damping_global_unknown_curve", with("*DAMPING_GLOBAL\n      4711       0.1\n"), "      4711",
         "*DAMPING_GLOBAL", "LCID", "curve 4711 does not exist"},
        {"curve_data_type_out_of_range", with("*DEFINE_CURVE\n      4711         0       1.0       1.0       0.0       0.0       200\n0,0\n"),
         "      4711         0", "*DEFINE_CURVE", "DATTYP", "data type must be an integer in -100..100, got 200"},
        {"curve_sidr_out_of_range", with("*DEFINE_CURVE\n      4711         5\n0,0\n"), "      4711         5",
         "*DEFINE_CURVE", "SIDR", "SIDR must be 0, 1 or 2, got 5"},
        {"contact_card_e_bad_number",
         with("*CONTACT_AUTOMATIC_SINGLE_SURFACE\n0,0,5\n0.1\n1.0\n0\n0\n0\n0\n0,0,0,0,0.5x\n"), "0,0,0,0,0.5x",
         "*CONTACT_AUTOMATIC_SINGLE_SURFACE", "FRICSF", "'0.5x' is not a number"},
    };
}

class BadInput : public ::testing::TestWithParam<std::size_t> {};

TEST_P(BadInput, FailsWithExitCode2AndALocatedMessage) {
    const Case c = cases().at(GetParam());
    const std::string dir = test::temp_dir(std::string("bad_input_") + c.name);
    test::write_file(dir + "/bad.k", c.deck);
    const int line = line_of(c.deck, c.marker);
    for (const char* command : {"check", "run"}) {
        std::vector<std::string> args = {command, dir + "/bad.k"};
        if (std::string(command) == "run") args.insert(args.end(), {"-o", dir + "/out"});
        const test::CliResult r = test::run_cli(args);
        SCOPED_TRACE(fmt::format("{} {}: {}", command, c.name, r.output));
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_NE(r.output.find(fmt::format("bad.k:{}:", line)), std::string::npos) << "line " << line;
        if (!c.keyword.empty()) {
            EXPECT_NE(r.output.find(c.keyword + ":"), std::string::npos);
        }
        if (!c.field.empty()) {
            EXPECT_NE(r.output.find("field " + c.field + ":"), std::string::npos);
        }
        EXPECT_NE(r.output.find(c.message), std::string::npos);
    }
}

INSTANTIATE_TEST_SUITE_P(Decks, BadInput, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const auto& param_info) { return std::string(cases().at(param_info.param).name); });

TEST(BadInputIncludes, MissingIncludeNamesTheFileAndTheIncludingLine) {
    const std::string dir = test::temp_dir("bad_input_missing_include");
    test::write_file(dir + "/main.k", "*KEYWORD\n*INCLUDE\nmesh/absent.k\n" + part() + k_end);
    const test::CliResult r = test::run_cli({"check", dir + "/main.k"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("main.k:2: *INCLUDE: field FILENAME: included file 'mesh/absent.k' not found"),
              std::string::npos)
        << r.output;
}

// `myodyn check --allow-missing-includes` (the VIVA+ fragments need it): a missing file in a
// nested include is an input error naming it and its *INCLUDE line; with the option the rest of
// the deck is read, the missing file is listed with that line, and the check succeeds.
TEST(BadInputIncludes, AllowMissingIncludesListsTheMissingFileAndReadsOn) {
    const std::string dir = test::temp_dir("bad_input_allow_missing_include");
    test::write_file(dir + "/main.k", "*KEYWORD\n*INCLUDE\nsub/present.k\n" + part() + k_end);
    test::write_file(dir + "/sub/present.k", "*KEYWORD\n*INCLUDE\nabsent.k\n" + mesh() + "*END\n");

    const test::CliResult strict = test::run_cli({"check", dir + "/main.k"});
    EXPECT_EQ(strict.exit_code, 2) << strict.output;
    EXPECT_NE(strict.output.find("present.k:2: *INCLUDE: field FILENAME: included file 'absent.k' not found"),
              std::string::npos)
        << strict.output;

    const test::CliResult r = test::run_cli({"check", "--allow-missing-includes", dir + "/main.k"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("  absent.k  (missing, included at " + dir + "/sub/present.k:2)"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("nodes: 8\n"), std::string::npos) << r.output;  // the included mesh
    EXPECT_NE(r.output.find("elements: 6"), std::string::npos) << r.output;

    const test::CliResult json =
        test::run_cli({"check", "--allow-missing-includes", "--format", "json", dir + "/main.k"});
    EXPECT_EQ(json.exit_code, 0) << json.output;
    EXPECT_NE(json.output.find("\"name\": \"absent.k\""), std::string::npos) << json.output;
}

TEST(BadInputIncludes, IncludeCycleNamesTheChain) {
    const std::string dir = test::temp_dir("bad_input_include_cycle");
    test::write_file(dir + "/main.k", "*KEYWORD\n*INCLUDE\na.k\n" + k_end);
    test::write_file(dir + "/a.k", "*KEYWORD\n" + mesh() + "*INCLUDE\nmain.k\n");
    const test::CliResult r = test::run_cli({"check", dir + "/main.k"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(fmt::format("a.k:{}: *INCLUDE", line_of("*KEYWORD\n" + mesh() + "*INCLUDE", "*INCLUDE"))),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("include cycle"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("main.k -> "), std::string::npos) << r.output;
}

TEST(UnsupportedKeywords, CheckListsThemWithCountAndLocationAndRunRefuses) {
    const std::string dir = test::temp_dir("unsupported_keywords");
    const std::string deck = "*KEYWORD\n" + mesh() + part() +
                             "*CONTROL_MPP_DECOMPOSITION_AUTOMATIC\n*AIRBAG_SIMPLE_PRESSURE_VOLUME\n1\n*CONTROL_MPP_DECOMPOSITION_AUTOMATIC\n" + k_end;
    test::write_file(dir + "/deck.k", deck);
    const test::CliResult check = test::run_cli({"check", dir + "/deck.k"});
    EXPECT_EQ(check.exit_code, 3) << check.output;
    const std::string first = fmt::format("deck.k:{}", line_of(deck, "*CONTROL_MPP_DECOMPOSITION_AUTOMATIC"));
    const std::size_t at = check.output.find("*CONTROL_MPP_DECOMPOSITION_AUTOMATIC");
    ASSERT_NE(at, std::string::npos) << check.output;
    const std::string row = check.output.substr(at, check.output.find('\n', at) - at);
    EXPECT_NE(row.find("x2"), std::string::npos) << row;
    EXPECT_NE(row.find(first), std::string::npos) << row;
    EXPECT_NE(check.output.find("*AIRBAG_SIMPLE_PRESSURE_VOLUME"), std::string::npos) << check.output;

    const test::CliResult run = test::run_cli({"run", dir + "/deck.k", "-o", dir + "/out"});
    EXPECT_EQ(run.exit_code, 3) << run.output;
    EXPECT_NE(run.output.find("*CONTROL_MPP_DECOMPOSITION_AUTOMATIC"), std::string::npos) << run.output;
}

TEST(ValidDeck, TheBaseOfTheBadDecksIsItselfValid) {
    const std::string dir = test::temp_dir("bad_input_valid_base");
    test::write_file(dir + "/ok.k", valid());
    const test::CliResult r = test::run_cli({"check", dir + "/ok.k"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace myodyn
