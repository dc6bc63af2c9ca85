// Keyword handlers: names, aliases, options, and what is reported as unsupported.
#include <gtest/gtest.h>

#include "io/compile.hpp"
#include "support/decks.hpp"

namespace myodyn::io {
namespace {

CompileResult compile(const std::string& text) { return compile_deck(read_deck_from_string(text, "kw.k")); }

const Unsupported* find(const CompileResult& r, const std::string& what) {
    for (const auto& u : r.unsupported)
        if (u.what == what) return &u;
    return nullptr;
}

}  // namespace

TEST(Keywords, NumericMaterialAliasReadsTheSameLaw) {
    const CompileResult r = compile(test::TetBox{}.mesh_cards(1) +
                                    "*PART\np\n1,1,1\n*SECTION_SOLID\n1,10\n*MAT_001_TITLE\nsteel\n1,7.8e-9,2.1e5,0.3\n");
    EXPECT_TRUE(r.unsupported.empty());
    ASSERT_EQ(r.model.materials.size(), 1u);
    EXPECT_EQ(r.model.materials[0].keyword, "MAT_ELASTIC");
    EXPECT_DOUBLE_EQ(std::get<ElasticMaterial>(r.model.materials[0].law).young, 2.1e5);
}

TEST(Keywords, CurveTitleCardIsSkipped) {
    const CompileResult r = compile("*define_curve_title\nload ramp\n         4         0       2.0       3.0\n0,1\n1,2\n");
    ASSERT_EQ(r.model.curves.size(), 1u);
    EXPECT_EQ(r.model.curves[0].id, 4);
    EXPECT_EQ(r.model.curves[0].x, (std::vector<real_t>{0.0, 2.0}));  // SFA 2
    EXPECT_EQ(r.model.curves[0].y, (std::vector<real_t>{3.0, 6.0}));  // SFO 3
}

// DATTYP other than 0: refused by value with the reason, the curve kept as read (points, SIDR,
// DATTYP) so that a written deck says the same; *DEFINE_CURVE_FUNCTION likewise. DATTYP 0 and
// SIDR 2 (both phases) run as plain curves.
TEST(Keywords, CurveDataTypesOtherThanZeroAreRefusedByValueAndKept) {
    const CompileResult r = compile(
        "*DEFINE_CURVE\n1,0,0,0,0,0,-2\n0,0\n0.1,5\n*DEFINE_CURVE\n2,2,0,0,0,0,0\n0,1\n1,1\n"
        "*DEFINE_CURVE\n3,0,0,0,0,0,6\n0,1\n1,1\n*DEFINE_CURVE_FUNCTION\n4,0,0,0,0,0,1\nmin(1, TIME)\n");
    const Unsupported* fabric = find(r, "*DEFINE_CURVE DATTYP -2 (a data type other than 0 changes how LS-DYNA reads "
                                        "the points and offsets; not documented in the keyword reference myodyn "
                                        "follows)");
    ASSERT_NE(fabric, nullptr) << (r.unsupported.empty() ? "" : r.unsupported[0].what);
    EXPECT_EQ(fabric->first.line, 2);
    const Unsupported* six = find(r, "*DEFINE_CURVE DATTYP 6 (a data type other than 0 changes how LS-DYNA reads the "
                                     "points and offsets; not documented in the keyword reference myodyn follows)");
    ASSERT_NE(six, nullptr);
    EXPECT_EQ(six->first.line, 10);
    bool function_refused = false;
    for (const auto& u : r.unsupported) function_refused |= u.what.rfind("*DEFINE_CURVE_FUNCTION DATTYP 1 (", 0) == 0;
    EXPECT_TRUE(function_refused);
    EXPECT_EQ(r.unsupported.size(), 3u);  // curve 2 (DATTYP 0, SIDR 2) is a plain curve
    ASSERT_EQ(r.model.curves.size(), 3u);
    EXPECT_EQ(r.model.curves[0].dattyp, -2);
    EXPECT_EQ(r.model.curves[0].y, (std::vector<real_t>{0.0, 5.0}));
    EXPECT_EQ(r.model.curves[1].sidr, 2);
    EXPECT_EQ(r.model.curves[1].dattyp, 0);
    EXPECT_EQ(r.model.curve_functions.at(0).dattyp, 1);
}

TEST(Keywords, CurveDataTypeAndSidrOutOfRangeNameTheField) {
    const auto message = [](const std::string& deck) {
        try {
            compile(deck);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("*DEFINE_CURVE\n1,0,0,0,0,0,101\n0,0\n"),
              "kw.k:2: *DEFINE_CURVE: field DATTYP: data type must be an integer in -100..100, got 101");
    EXPECT_NE(message("*DEFINE_CURVE\n1,0,0,0,0,0,1.5\n0,0\n").find("kw.k:2: *DEFINE_CURVE: field DATTYP: "),
              std::string::npos);
    EXPECT_EQ(message("*DEFINE_CURVE\n1,3\n0,0\n"), "kw.k:2: *DEFINE_CURVE: field SIDR: SIDR must be 0, 1 or 2, got 3");
    EXPECT_EQ(message("*DEFINE_CURVE_FUNCTION\n1,0,0,0,0,0,-101\nTIME\n"),
              "kw.k:2: *DEFINE_CURVE_FUNCTION: field DATTYP: data type must be an integer in -100..100, got -101");
}

// '&name' is substituted in data fields only (lsdyna-keywords.md 1.6: "use in any data field");
// titles and headings (*TITLE, *PART headings, _TITLE cards, _ID headings) are text, kept as
// written: an '&' there is no reference, even to a defined parameter, and no error when undefined.
TEST(Keywords, TitlesAndHeadingsKeepAnAmpersandAsText) {
    const CompileResult r = compile("*PARAMETER\nR     tend       2.0\n*TITLE\nrun to &tend\n" + test::TetBox{}.mesh_cards(1) +
                                    "*PART\n&tend part & co\n1,1,1\n*SECTION_SOLID_TITLE\n&undefined\n1,10\n"
                                    "*MAT_ELASTIC\n1,1e-9,1.0,0.3\n*DEFINE_CURVE_TITLE\n&tend\n5\n0,&tend\n"
                                    "*CONTROL_TERMINATION\n&tend\n");
    EXPECT_EQ(r.model.title, "run to &tend");
    EXPECT_EQ(r.model.parts.at(0).title, "&tend part & co");
    EXPECT_EQ(r.model.curves.at(0).y.at(0), 2.0);  // the data field is substituted
    EXPECT_EQ(r.model.control.end_time, 2.0);
}

TEST(Keywords, UnknownKeywordsAreCountedWithTheirFirstLocation) {
    const CompileResult r = compile("*KEYWORD\n*CONTROL_ACCURACY\n\n*MAT_S15\n1,2,3,4,5,6,7,8,9\n*CONTROL_ACCURACY\n1\n");
    const Unsupported* d = find(r, "*CONTROL_ACCURACY");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->count, 2);
    EXPECT_EQ(d->first.line, 2);
    // The alias is named as written and as its full name; a free-format card of an unknown
    // keyword is not read, so it cannot fail.
    const Unsupported* m = find(r, "*MAT_S15 (= *MAT_SPRING_MUSCLE)");
    ASSERT_NE(m, nullptr) << (r.unsupported.empty() ? "" : r.unsupported[0].what);
    EXPECT_EQ(m->first.line, 4);
}

TEST(Keywords, KeywordNamesWithSlashAndUnknownOptionsAreReportedByName) {
    const CompileResult r =
        compile("*MAT_SIMPLIFIED_RUBBER/FOAM_LOG_LOG_INTERPOLATION\n1\n*SET_NODE_LIST_SMOOTH\n1\n");
    EXPECT_NE(find(r, "*MAT_SIMPLIFIED_RUBBER/FOAM_LOG_LOG_INTERPOLATION"), nullptr);
    EXPECT_NE(find(r, "*SET_NODE_LIST_SMOOTH"), nullptr);
}

TEST(Keywords, PartsUsingAnUnsupportedMaterialAreNotDanglingReferences) {
    const CompileResult r = compile(test::TetBox{}.mesh_cards(1) +
                                    "*PART\np\n1,1,5\n*SECTION_SOLID\n1,10\n*MAT_SOIL_AND_FOAM\n5,1e-9\n");
    EXPECT_NE(find(r, "*MAT_SOIL_AND_FOAM"), nullptr);
    ASSERT_EQ(r.model.parts.size(), 1u);
    EXPECT_EQ(r.model.parts[0].material, k_no_index);
}

TEST(Keywords, ReaderWarningsReachTheCompileResult) {
    // DTMIN spills into ENDENG: a warning naming file, line, keyword and field.
    const CompileResult r = compile("*CONTROL_TERMINATION\n       1.0         0   0.01234567\n");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].rfind("kw.k:2: *CONTROL_TERMINATION: field DTMIN: '0.01234567' spills past its 10 "
                                  "columns (21-30)",
                                  0),
              0u)
        << r.warnings[0];
}

TEST(Keywords, CaseTableAndBlocksAreReportedWhenNoCaseIsChosen) {
    const CompileResult r = compile("*KEYWORD\n*CASE\n1\n*CASE_BEGIN_1\n*DAMPING_GLOBAL\n*CASE_END_1\n");
    ASSERT_EQ(r.unsupported.size(), 2u);
    EXPECT_EQ(r.unsupported[0].what, "*CASE (a multi-case deck: myodyn runs one case, chosen with --case N)");
    EXPECT_EQ(r.unsupported[1].first.line, 4);  // the case block, not the *DAMPING_GLOBAL inside it
}

}  // namespace myodyn::io

namespace myodyn::io {

// Options whose extra cards are not modelled are reported by name, not an input error.
TEST(Keywords, NodalRigidBodyInertiaAndSpcOptionsAreReportedUnsupported) {
    const CompileResult r = compile("*CONSTRAINED_NODAL_RIGID_BODY_SPC\n1,0,5\n0,0,0,0,0,0\n");
    EXPECT_NE(find(r, "*CONSTRAINED_NODAL_RIGID_BODY_SPC (the _INERTIA and _SPC options)"), nullptr);
}

}  // namespace myodyn::io
