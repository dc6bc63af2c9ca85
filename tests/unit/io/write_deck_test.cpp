// io::write_deck: read -> write -> read gives the same Model, bit for bit.
#include "io/write_deck.hpp"

#include <gtest/gtest.h>

#include "io/compile.hpp"
#include "io/deck.hpp"
#include "support/decks.hpp"
#include "unit/io/model_equal.hpp"

namespace myodyn::io {
namespace {

// Everything write_deck supports, with reals that do not fit their columns in short form
// (1/3, 1e-300, -0), parameters and a transformed nothing: the values are the compiled ones.
const char* const k_deck = R"(*KEYWORD
*TITLE
round trip
*PARAMETER_EXPRESSION
R third   1.0/3.0
*CONTROL_TERMINATION
2.5e-3,0,0.01
*CONTROL_TIMESTEP
0,0.67,0,0,-1.3e-7,7
*CONTROL_BULK_VISCOSITY
1.2,0.05
*DATABASE_GLSTAT
1.0e-5
*DATABASE_NODOUT
2.0e-5
*DATABASE_ELOUT
3.0e-5
*DATABASE_BINARY_D3PLOT
1e-4,0,0,5
*NODE
1,0,0,0,7
2,1,-0.0,0
3,0,1,0
4,0,0,1
5,&third,1e-300,-1.5
6,123456789.123456789,-2.000000000000001,3
7,0.1,0.2,1.3
*ELEMENT_SOLID
10,1,1,2,3,4,4,4,4,4
11,2,2,3,4,7,7,7,7,7
12,3,1,3,2,5,5,5,5,5
*ELEMENT_BEAM
20,4,4,6
21,4,6,7
*PART
elastic tets
1,1,1
*PART
ogden tets
2,1,2
*PART
rubber tets
3,2,3
*PART
muscle fibres
4,3,4
*SECTION_SOLID
1,10
*SECTION_SOLID
2,13
*SECTION_BEAM
3,3
0.7853981633974483,
*MAT_ELASTIC
1,7.85e-9,210000.0,0.3
*MAT_OGDEN_RUBBER
2,1.056e-6,0.49999,0
8.0e-7,-1.1e-7,2.3e-8
8.0,-2.5,&third
1.0e-6,0.1
2.0e-6,0.01
*MAT_HYPERELASTIC_RUBBER
3,1.1e-6,0.4995,0
1.0e-4,2.0e-5,0,0,0,0
*MAT_MOONEY-RIVLIN_RUBBER
5,1.2e-6,0.495,3.3e-4,1.1e-4
*MAT_MUSCLE
4,1.0e-9,1.02,0.01,6.24e-4,0.375,6.0,0.001
-7,1,-8,1,0
*PART
unused rubber part
5,2,5
*DEFINE_CURVE
7
0,0
0.5,1
1e20,1
*DEFINE_CURVE_TITLE
stretch
8,0,2.0,0.5,0.1,0.2
0,0
1,&third
*DEFINE_CURVE_FUNCTION
9
min(1, TIME/0.001)*LC7
*DEFINE_FUNCTION
30,filter
float f(float t) { float y; y = y + t; return y; }
*DEFINE_FUNCTION_TABULATED
31
ramp
0,0
1,2
*BOUNDARY_SPC_NODE
1,0,1,1,1
2,0,0,1,1
*SET_NODE_LIST
1
3,4
*BOUNDARY_SPC_SET
1,0,1,0,0
*BOUNDARY_PRESCRIBED_MOTION_NODE
5,3,2,7,0.5,0,2.0,0.1
*BOUNDARY_PRESCRIBED_MOTION_SET
1,1,0,8,-&third
*INITIAL_VELOCITY_NODE
6,0.1,-0.0,&third
*INITIAL_VELOCITY
1
2.0,0,0
*LOAD_BODY_Z
7,9.81e-3
*LOAD_NODE_POINT
7,2,7,0.125
6,1,8,-3
*DATABASE_HISTORY_NODE
7,6
*DATABASE_HISTORY_BEAM
20
*DATABASE_HISTORY_SOLID
10,11
*END
)";

TEST(WriteDeck, ReadWriteReadGivesTheSameModelBitForBit) {
    const std::string dir = test::temp_dir("write_deck_round_trip");
    test::write_file(dir + "/in.k", k_deck);
    const CompileResult first = load_deck(dir + "/in.k");
    ASSERT_TRUE(first.unsupported.empty()) << first.unsupported[0].what;
    EXPECT_TRUE(first.warnings.empty()) << first.warnings[0];
    const WriteReport report = write_deck(first.model, dir + "/out.k");
    EXPECT_TRUE(report.omitted.empty()) << report.omitted[0];
    const CompileResult second = load_deck(dir + "/out.k");
    EXPECT_TRUE(second.unsupported.empty());
    test::expect_same_model(first.model, second.model);
    // Writing the re-read Model gives the same text: the writer is a fixed point.
    EXPECT_EQ(deck_text(second.model), test::read_file(dir + "/out.k"));
}

// Keywords read, not yet simulated: shells (one with _THICKNESS), discrete elements, their
// sections, element sets, *PART_CONTACT / _AVERAGED, controls and damping, with reals that need
// every digit.
const char* const k_read_only_deck = R"(*KEYWORD
*PARAMETER_EXPRESSION
R third   1.0/3.0
*NODE
1,0,0,0
2,1,0,0
3,0,1,0
4,1,1,0
5,0,0,1
*PART_CONTACT
skin
2,2,1
&third,0.2,0,1e-300,0.5,1,1
*PART_AVERAGED
spring
3,3,1
*SECTION_SHELL
2,16,&third,3,1,0,1,1
1.5,1.5,&third,1.5,1,0.01,0,0
30,-45,&third
*SECTION_DISCRETE
3,0,1.5,2,0.01,&third
0.1,0.3
*MAT_ELASTIC
1,7.85e-9,210000.0,0.3
*ELEMENT_SHELL_THICKNESS
11,2,1,2,4,3
&third,1.1,1.2,1.3,-0.0
12,2,1,3,4
0,0,0,0,0
*ELEMENT_DISCRETE
21,3,1,5,4,&third,1,0.05
22,3,2,0
*SET_SHELL_LIST_GENERATE
7
11,12
*CONTROL_SOLID
1,0,5,2,0,&third,0,1
1,2,3,4,5,6,7,8,9,10
*CONTROL_ENERGY
2,2,1,2
*CONTROL_DAMPING
100,&third,0.9,2.5,0.5,1,0.01,3
*DEFINE_CURVE
9
0,0.5
1,0.5
*DAMPING_GLOBAL
9,&third,1,1,1,0,0,0.5
*DAMPING_GLOBAL
0,0.1
*END
)";

TEST(WriteDeck, KeywordsReadButNotYetSimulatedRoundTrip) {
    const std::string dir = test::temp_dir("write_deck_round_trip_read_only");
    test::write_file(dir + "/in.k", k_read_only_deck);
    const CompileResult first = load_deck(dir + "/in.k");
    for (const auto& u : first.unsupported)
        EXPECT_NE(u.what.find("(read, not yet simulated)"), std::string::npos) << u.what;
    ASSERT_EQ(first.model.shells.size(), 2);
    ASSERT_EQ(first.model.discretes.size(), 2);
    const WriteReport report = write_deck(first.model, dir + "/out.k");
    EXPECT_TRUE(report.omitted.empty()) << report.omitted[0];
    const CompileResult second = load_deck(dir + "/out.k");
    test::expect_same_model(first.model, second.model);
    EXPECT_EQ(deck_text(second.model), test::read_file(dir + "/out.k"));
}

// Rigid bodies, walls and contact: parts of *MAT_RIGID (CMO constraints) and *PART_INERTIA (in a
// local frame, IRCS 1, with a velocity), a chain of merges, extra nodes by node and by set with
// both IFLAGs, a nodal rigid body, a prescribed rigid motion on a merged part, velocity
// generation with a spin, *CONTROL_CONTACT with RWPNAL, an infinite wall on every node and a
// finite one on a set less an exempt set, and contacts on a part against a part set, a node set
// against a segment set (a quad and a triangle) and a single surface on everything (SOFT 1,
// PENMAX, thicknesses); a part with *HOURGLASS and a *MAT_NULL part with its elements; curves
// with SIDR 1 and DATTYP != 0 (refused, written back as read).
std::string mechanics_deck() {
    const test::TetBox two{2, 1, 1, 2, 1, 1}, one{1, 1, 1, 1, 1, 1};
    std::string d = "*KEYWORD\n*CONTROL_UNITS\nmm,ms,kg\n*CONTROL_TERMINATION\n1.0\n";
    d += test::tet_box_cards_at(two, 1, 0, 0, {0, 0, 0});        // rigid, nodes 1-12
    d += test::tet_box_cards_at(two, 2, 100, 100, {0, 0, 5});    // elastic, nodes 101-112
    d += test::tet_box_cards_at(one, 3, 200, 200, {20, 0, 0});   // *PART_INERTIA
    d += test::tet_box_cards_at(one, 4, 300, 300, {0, 10, 0});   // merged into 1
    d += test::tet_box_cards_at(one, 5, 400, 400, {0, 20, 0});   // merged into 4
    d += test::tet_box_cards_at(one, 6, 500, 500, {40, 0, 0});   // *MAT_NULL
    d += R"(*PART
rigid lead
1,1,1
*PART
soft block
2,1,2,0,5
*HOURGLASS
5,4,0.05,0,1.2,0.07
*PART_INERTIA
given inertia
3,1,3
20.5,0.5,0.5,2.0e-3,1,0
1.0,0.1,0.0,2.0,-0.2,3.0
0.5,0,-0.25,0,0.01,0
1,1,0,-1,1,0
*PART
merged
4,1,4
*PART
merged in a chain
5,1,4
*PART
null skin
6,1,6
*SECTION_SOLID
1,10
*MAT_RIGID
1,7.85e-6,210.0,0.3
1,4,2
*MAT_ELASTIC
2,1.0e-6,1.0e-3,0.3
*MAT_RIGID
3,7.85e-6,210.0,0.3
*MAT_RIGID
4,2.0e-6,100.0,0.25
*MAT_NULL
6,1.0e-6,0,0,0,0,1.0e-3,0.3
*CONSTRAINED_RIGID_BODIES
4,5
1,4
*SET_NODE_LIST
7
101,102
*CONSTRAINED_NODAL_RIGID_BODY
50,0,7
*CONSTRAINED_EXTRA_NODES_NODE
1,103,0
3,106,0
*SET_NODE_LIST
8
104,105
*CONSTRAINED_EXTRA_NODES_SET
3,8,1
*DEFINE_CURVE
7
0,0
1,0.25
*DEFINE_CURVE
12,1,2.0,1,0.5,0,1
0,0
1,3
*DEFINE_CURVE_FUNCTION
13,1,0,0,0,0,-2
2*TIME
*BOUNDARY_PRESCRIBED_MOTION_RIGID
5,7,0,7,0.5,0,0.9,0.1
*INITIAL_VELOCITY_GENERATION
2,2,0.05,0.1,0,-0.3
1.0,0.5,5.5,0,0,1
*INITIAL_VELOCITY_GENERATION
1,2,0,0,0,-1.0
*CONTROL_CONTACT
0.2,1.5,0,0,2
*RIGIDWALL_PLANAR
0,0,0,0,0,0,0
0,0,-1,0,0,1,0.3
*SET_NODE_LIST
9
101,102,103,104,105,106,107,108
*SET_NODE_LIST
11
103
*RIGIDWALL_PLANAR_FINITE_ID
         9finite wall
9,11,0,0,0.01,0.8,2.0
-1,-1,3,-1,-1,4,0
1,-1,3,4,4
*SET_PART_LIST
20
1,3
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID
         3block on rigids
2,20,3,2
0.3,0.2,1.5,0,10,0,0.001,0.95
1,2,0,0,1,1,0.9,1
*SET_NODE_LIST
10
201,202
*SET_SEGMENT
30
1,2,5,4
2,3,6
*CONTACT_NODES_TO_SURFACE
10,30,4,0
0,0,0,0,0
0,0,0,0.1
*CONTACT_AUTOMATIC_SINGLE_SURFACE
0,0,5
0.1
1.0,1.0,0.05,0.05,2.0,1,1,1
1,0.2
0.4
*END
)";
    return d;
}

TEST(WriteDeck, RigidBodiesWallsAndContactRoundTrip) {
    const CompileResult first = compile_deck(read_deck_from_string(mechanics_deck(), "in.k"));
    const Model& m = first.model;
    // What the deck built: five bodies less two merged, the nodal one; two walls; three contacts.
    ASSERT_EQ(m.rigid.bodies.size(), 3u);
    EXPECT_EQ(m.rigid.bodies[0].merged_ids, (std::vector<id_t>{4, 5}));
    EXPECT_EQ(m.rigid.nodal_bodies.size(), 1u);
    EXPECT_EQ(m.rigid.extra_nodes.size(), 4u);
    EXPECT_EQ(m.rigid.motions.size(), 1u);
    ASSERT_EQ(m.rigid_walls.size(), 2u);
    EXPECT_EQ(m.rigid_walls[1].id, 9);
    EXPECT_FALSE(m.rigid_walls[1].penalty_nodes.empty());  // node 103 is exempt, 101/102/104/105 rigid
    ASSERT_EQ(m.contact.interfaces.size(), 3u);
    EXPECT_EQ(m.parts[5].material, k_no_index);
    EXPECT_TRUE(m.parts[2].has_inertia);
    EXPECT_EQ(m.parts[1].hourglass_ihq, 4);
    WriteReport report;
    const std::string text = deck_text(m, &report);
    EXPECT_TRUE(report.omitted.empty()) << report.omitted[0];
    const CompileResult second = compile_deck(read_deck_from_string(text, "out.k"));
    test::expect_same_model(m, second.model);
    EXPECT_EQ(deck_text(second.model), text);
    // The re-read deck reports what the first did (the *MAT_NULL part, SIDR 1, DATTYP), nothing more.
    ASSERT_EQ(second.unsupported.size(), first.unsupported.size()) << text;
    for (std::size_t i = 0; i < first.unsupported.size(); ++i)
        EXPECT_EQ(second.unsupported[i].what, first.unsupported[i].what);
}

// A wall made in code has no head points: it is written with tail + normal (and tail + l), which
// give its frame back exactly here; a contact surface without its source is named in the report.
TEST(WriteDeck, WallsAndSurfacesMadeInCodeAreWrittenOrNamed) {
    Model m = compile_deck(read_deck_from_string(mechanics_deck(), "in.k")).model;
    for (contact::RigidWall& w : m.rigid_walls) w.head = w.l_head = {};
    WriteReport report;
    const std::string text = deck_text(m, &report);
    EXPECT_TRUE(report.omitted.empty()) << report.omitted[0];
    const Model back = compile_deck(read_deck_from_string(text, "out.k")).model;
    ASSERT_EQ(back.rigid_walls.size(), m.rigid_walls.size());
    for (std::size_t i = 0; i < m.rigid_walls.size(); ++i) {
        EXPECT_EQ(back.rigid_walls[i].normal, m.rigid_walls[i].normal);
        EXPECT_EQ(back.rigid_walls[i].l_axis, m.rigid_walls[i].l_axis);
        EXPECT_EQ(back.rigid_walls[i].m_axis, m.rigid_walls[i].m_axis);
        EXPECT_EQ(back.rigid_walls[i].nodes, m.rigid_walls[i].nodes);
    }
    m.contact.interfaces[0].source_b = contact::SurfaceSource{};
    WriteReport named;
    deck_text(m, &named);
    ASSERT_EQ(named.omitted.size(), 1u);
    EXPECT_EQ(named.omitted[0], "contact 3: a surface of type 3 without its definition");
}

// Materials and sections myodyn does not read (an unknown *MAT_ with its id from a parameter, a
// *SECTION_SOLID ELFORM it refuses, in long format) are written back as read, their id resolved,
// with the parts and elements that use them; the re-read deck reports the same unsupported list.
TEST(WriteDeck, UnreadMaterialsAndSectionsAreWrittenBackWithTheirParts) {
    const std::string deck = "*KEYWORD\n*PARAMETER\nI      mid        77\n" + test::TetBox{}.mesh_cards(1) +
                             R"(*PART
foam block
1,16,&mid
*SECTION_SOLID +
                  16                  16
*MAT_SOIL_AND_FOAM_TITLE
crushable foam
&mid      1.0e-9    0.5       1.0       &undefined
*END
)";
    const CompileResult first = compile_deck(read_deck_from_string(deck, "in.k"));
    ASSERT_EQ(first.model.unread_materials.size(), 1u);
    ASSERT_EQ(first.model.unread_sections.size(), 1u);
    EXPECT_EQ(first.model.unread_materials[0].id, 77);
    // The ID field holds the resolved id; the rest, never read (&undefined included), as written.
    EXPECT_EQ(first.model.unread_materials[0].cards.at(1), "        771.0e-9    0.5       1.0       &undefined");
    EXPECT_EQ(first.model.unread_sections[0].keyword, "SECTION_SOLID +");
    WriteReport report;
    const std::string text = deck_text(first.model, &report);
    EXPECT_TRUE(report.omitted.empty()) << report.omitted[0];
    EXPECT_NE(text.find("*MAT_SOIL_AND_FOAM_TITLE\ncrushable foam\n        771.0e-9"), std::string::npos) << text;
    const CompileResult second = compile_deck(read_deck_from_string(text, "out.k"));
    test::expect_same_model(first.model, second.model);
    EXPECT_EQ(deck_text(second.model), text);
    ASSERT_EQ(second.unsupported.size(), first.unsupported.size());
    for (std::size_t i = 0; i < first.unsupported.size(); ++i)
        EXPECT_EQ(second.unsupported[i].what, first.unsupported[i].what);
    EXPECT_EQ(second.model.n_elements(), 6);
}

TEST(WriteDeck, CardsAreFixedWidthUnlessAValueDoesNotFit) {
    EXPECT_EQ(card_line({int_field(12), real_field(0.5), real_field(-2)}), "        12       0.5        -2");
    // 1/3 needs 18 characters: the card switches to free format rather than lose digits.
    EXPECT_EQ(card_line({int_field(12), real_field(1.0 / 3.0)}), "12,0.3333333333333333");
    EXPECT_EQ(card_line({real_field(1.0 / 3.0, 20)}), "  0.3333333333333333");
    EXPECT_EQ(card_line({text_field("12345678901")}), "12345678901,");
    EXPECT_EQ(real_field(-0.0).text, "-0");
}

TEST(WriteDeck, SimplifiedRubberRoundTripsWithItsCurveAndPronyTerms) {
    const std::string deck = test::TetBox{}.mesh_cards(1) + R"(*PART
rubber
1,1,7
*SECTION_SOLID
1,10
*MAT_SIMPLIFIED_RUBBER/FOAM_TITLE
soft tissue
7,1.056e-6,1.6e-4,0.05
2.0,1.5,0.5,12
0,1.0,0,0,1
1.0e-6,0.1
*DEFINE_CURVE
12
-0.4,-3.1e-7
0,0
0.25,1.4e-7
0.8,6.1e-7
*END
)";
    const CompileResult first = compile_deck(read_deck_from_string(deck, "in.k"));
    ASSERT_TRUE(first.unsupported.empty()) << first.unsupported[0].what;
    ASSERT_TRUE(std::holds_alternative<material::SimplifiedRubber>(first.model.materials.at(0).law));
    WriteReport report;
    const std::string text = deck_text(first.model, &report);
    EXPECT_TRUE(report.omitted.empty()) << report.omitted[0];
    EXPECT_NE(text.find("*MAT_SIMPLIFIED_RUBBER/FOAM\n"), std::string::npos) << text;
    const CompileResult second = compile_deck(read_deck_from_string(text, "out.k"));
    ASSERT_TRUE(second.unsupported.empty()) << second.unsupported[0].what;
    test::expect_same_model(first.model, second.model);
    EXPECT_EQ(deck_text(second.model), text);
}

TEST(WriteDeck, ReportsWhatItCannotWrite) {
    Model m = test::compile_text(test::TetBox{}.mesh_cards(1) + test::elastic_solid_part(1, 1e-9, 1.0, 0.3));
    m.body_loads.push_back(BodyLoad{2, k_no_index, 9.81});
    WriteReport r;
    const std::string text = deck_text(m, &r);
    ASSERT_EQ(r.omitted.size(), 1u);
    EXPECT_NE(r.omitted[0].find("constant curve 1"), std::string::npos);
    EXPECT_NE(text.find("*LOAD_BODY_Z\n         1      9.81\n"), std::string::npos);
}

}  // namespace
}  // namespace myodyn::io
