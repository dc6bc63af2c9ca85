// `myodyn check` summaries: include tree text and the JSON document.
#include "io/deck_summary.hpp"

#include <gtest/gtest.h>

#include "support/decks.hpp"

namespace myodyn::io {
namespace {

class DeckSummary : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = test::temp_dir(std::string("deck_summary_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        test::write_file(dir_ + "/main.k", "*KEYWORD\n*PARAMETER\nR rho     1e-9\n*INCLUDE\nmesh.k\n"
                                           "*INCLUDE_TRANSFORM\nmesh.k\n100,100,100\n\n\n\n*INCLUDE\nmissing.k\n"
                                           "*PART\np\n1,1,1\n*PART\nq\n101,1,1\n*SECTION_SOLID\n1,10\n"
                                           "*MAT_ELASTIC\n1,&rho,1,0.3\n*DAMPING_GLOBAL\n0\n");
        test::write_file(dir_ + "/mesh.k", test::TetBox{}.mesh_cards(1));
        deck_ = read_deck(dir_ + "/main.k", ReadOptions{true});
        result_ = compile_deck(deck_);
    }
    std::string dir_;
    Deck deck_;
    CompileResult result_;
};

TEST_F(DeckSummary, IncludeTreeListsFilesTransformsAndMissingIncludes) {
    const std::string t = include_tree_text(deck_);
    EXPECT_NE(t.find("  " + dir_ + "/main.k\n"), std::string::npos) << t;
    EXPECT_NE(t.find("    mesh.k  (included at " + dir_ + "/main.k:4)\n"), std::string::npos) << t;
    EXPECT_NE(t.find("    mesh.k  (included at " + dir_ + "/main.k:6)  [offsets nodes +100, elements +100, parts +100]\n"),
              std::string::npos)
        << t;
    EXPECT_NE(t.find("  missing.k  (missing, included at " + dir_ + "/main.k:12)\n"), std::string::npos) << t;
}

TEST_F(DeckSummary, JsonHasCountsPartsParametersTreeAndUnsupported) {
    const auto j = check_json(deck_, result_);
    EXPECT_EQ(j["status"], "unsupported");
    EXPECT_EQ(j["counts"]["nodes"], 16);  // two copies of the 8-node box
    EXPECT_EQ(j["counts"]["elements"], 12);
    EXPECT_EQ(j["counts"]["elements_by_type"]["tet4"], 12);
    EXPECT_EQ(j["keywords"]["NODE"], 2);
    ASSERT_EQ(j["parts"].size(), 2u);
    EXPECT_EQ(j["parts"][1]["id"], 101);
    EXPECT_EQ(j["parts"][1]["material_keyword"], "MAT_ELASTIC");
    EXPECT_EQ(j["parts"][1]["elements"], 6);
    ASSERT_EQ(j["parameters"].size(), 1u);
    EXPECT_EQ(j["parameters"][0]["name"], "rho");
    EXPECT_EQ(j["parameters"][0]["value"], 1e-9);
    const auto& tree = j["include_tree"];
    ASSERT_EQ(tree["includes"].size(), 2u);
    EXPECT_EQ(tree["includes"][1]["transform"]["offsets"]["IDNOFF"], 100);
    EXPECT_EQ(tree["includes"][1]["included_at"]["line"], 6);
    ASSERT_EQ(j["missing_includes"].size(), 1u);
    EXPECT_EQ(j["missing_includes"][0]["name"], "missing.k");
    ASSERT_EQ(j["unsupported"].size(), 1u);
    EXPECT_EQ(j["unsupported"][0]["what"], "*DAMPING_GLOBAL (read, not yet simulated)");
    EXPECT_EQ(j["unsupported"][0]["count"], 1);
    EXPECT_EQ(j["unsupported"][0]["first"]["line"], 24);
}

TEST(DeckSummaryError, InputErrorJsonNamesFileLineKeywordField) {
    const InputError e(SourceLoc{"a.k", 3}, "NODE", "X", "'x' is not a number");
    const auto j = input_error_json("a.k", e);
    EXPECT_EQ(j["status"], "input_error");
    EXPECT_EQ(j["error"]["line"], 3);
    EXPECT_EQ(j["error"]["keyword"], "NODE");
    EXPECT_EQ(j["error"]["field"], "X");
    EXPECT_EQ(j["error"]["message"], "'x' is not a number");
}

}  // namespace
}  // namespace myodyn::io
