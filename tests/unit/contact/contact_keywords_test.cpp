// Unit tests of io/contact_keywords: the cards of *MAT_RIGID, *RIGIDWALL_PLANAR, *CONTACT_*,
// *PART_INERTIA, *CONSTRAINED_*, *INITIAL_VELOCITY_GENERATION, *BOUNDARY_PRESCRIBED_MOTION_RIGID,
// *SET_SEGMENT, *CONTROL_CONTACT, and their error messages (file, line, field).
#include "io/contact_keywords.hpp"

#include <string>

#include <gtest/gtest.h>

namespace myodyn::io {
namespace {

const KeywordBlock& first(const Deck& d, const std::string& name) {
    for (const auto& k : d.keywords)
        if (k.name == name) return k;
    throw std::runtime_error("no keyword " + name);
}

Deck deck(const std::string& text) { return read_deck_from_string("*KEYWORD\n" + text + "*END\n", "t.k"); }

template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(ContactKeywords, MatRigidWithConstraints) {
    const Deck d = deck(
        "*MAT_RIGID\n"
        "$      MID        RO         E        PR\n"
        "         5   7.85E-6     210.0       0.3\n"
        "       1.0         3         7\n");
    const MatRigidCard m = read_mat_rigid(d, first(d, "MAT_RIGID"));
    EXPECT_EQ(m.mid, 5);
    EXPECT_DOUBLE_EQ(m.density, 7.85e-6);
    EXPECT_EQ(m.cmo, 1);
    EXPECT_EQ(m.con1, 3);
    EXPECT_EQ(m.con2, 7);
    const Deck bad = deck("*MAT_RIGID\n5,1.0,210.0,0.3\n1.0,9,0\n");
    const std::string e = error_of([&] { read_mat_rigid(bad, first(bad, "MAT_RIGID")); });
    EXPECT_NE(e.find("t.k:4"), std::string::npos) << e;
    EXPECT_NE(e.find("CON1"), std::string::npos) << e;
}

TEST(ContactKeywords, RigidWallPlanarFiniteWithId) {
    const Deck d = deck(
        "*RIGIDWALL_PLANAR_FINITE_ID\n"
        "        12ground\n"
        "         3\n"
        "       0.0       0.0      -1.0       0.0       0.0       0.0       0.9\n"
        "     100.0       0.0      -1.0     200.0     150.0\n");
    const RigidWallCard w = read_rigidwall_planar(d, first(d, "RIGIDWALL_PLANAR_FINITE_ID"));
    EXPECT_EQ(w.id, 12);
    EXPECT_EQ(w.title, "ground");
    EXPECT_EQ(w.nsid, 3);
    EXPECT_DOUBLE_EQ(w.tail[2], -1.0);
    EXPECT_DOUBLE_EQ(w.fric, 0.9);
    EXPECT_TRUE(w.finite);
    EXPECT_DOUBLE_EQ(w.len_m, 150.0);
    EXPECT_DOUBLE_EQ(w.death, 1e20);
    const Deck bad = deck("*RIGIDWALL_PLANAR\n0\n0,0,0,0,0,0\n");
    EXPECT_NE(error_of([&] { read_rigidwall_planar(bad, first(bad, "RIGIDWALL_PLANAR")); }).find("no normal"),
              std::string::npos);
}

TEST(ContactKeywords, AutomaticSurfaceToSurfaceWithOptionalCards) {
    const Deck d = deck(
        "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n"
        "         4vehicle-leg\n"
        "         1         2         3         3\n"
        "       0.3       0.2       0.5       0.0      20.0         0       0.0       0.0\n"
        "       1.0       2.0\n"
        "         1       0.2\n"
        "       0.8\n");
    const ContactCard c = read_contact(d, first(d, "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID"));
    EXPECT_EQ(c.id, 4);
    EXPECT_EQ(c.title, "vehicle-leg");
    EXPECT_TRUE(c.automatic);
    EXPECT_EQ(c.type, contact::ContactType::surface_to_surface);
    EXPECT_EQ(c.surfa_type, 3);
    EXPECT_DOUBLE_EQ(c.fs, 0.3);
    EXPECT_DOUBLE_EQ(c.fd, 0.2);
    EXPECT_DOUBLE_EQ(c.vdc, 20.0);
    EXPECT_DOUBLE_EQ(c.dt, 1e20);  // 0 -> default
    EXPECT_DOUBLE_EQ(c.sfm, 2.0);
    EXPECT_EQ(c.soft, 1);
    EXPECT_DOUBLE_EQ(c.sofscl, 0.2);
    EXPECT_DOUBLE_EQ(c.penmax, 0.8);
    ControlContactCard control;
    control.slsfac = 0.05;
    const contact::ContactParameters p = contact_parameters(c, control);
    EXPECT_DOUBLE_EQ(p.slsfac, 0.05);
    EXPECT_DOUBLE_EQ(p.friction.dc, 0.5);
    // FS < 0 is an error naming the field and line.
    const Deck bad = deck("*CONTACT_NODES_TO_SURFACE\n1,2,4,3\n-0.1\n\n");
    const std::string e = error_of([&] { read_contact(bad, first(bad, "CONTACT_NODES_TO_SURFACE")); });
    EXPECT_NE(e.find("FS"), std::string::npos) << e;
    EXPECT_NE(e.find("t.k:4"), std::string::npos) << e;
    const Deck missing = deck("*CONTACT_SURFACE_TO_SURFACE\n1,0,3,3\n0.1\n1\n");
    EXPECT_NE(error_of([&] { read_contact(missing, first(missing, "CONTACT_SURFACE_TO_SURFACE")); }).find("surface B"),
              std::string::npos);
}

// _MPP: MPP card 1 after the _ID card, MPP card 2 only when it starts with '&' (the layout of the
// shared VIVA+ decks); both are MPP tuning, read and listed as ignored where set.
TEST(ContactKeywords, MppCardsAreReadBeforeTheMandatoryCards) {
    const Deck d = deck(
        "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_MPP_ID\n"
        "         7shoe-floor\n"
        "         1       200         0         1         0         0                   0\n"
        "&                  0        1.         0\n"
        "         1         2         3         3\n"
        "       0.9       0.9\n"
        "       1.0       1.0\n");
    const ContactCard c = read_contact(d, first(d, "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_MPP_ID"));
    EXPECT_EQ(c.id, 7);
    EXPECT_EQ(c.surfa, 1);
    EXPECT_EQ(c.surfb, 2);
    EXPECT_DOUBLE_EQ(c.fs, 0.9);
    const auto listed = [](const std::vector<std::string>& in, const std::string& what) {
        for (const auto& s : in)
            if (s.find(what) != std::string::npos) return true;
        return false;
    };
    // IGNORE would change the results (not modelled: the run refuses); the MPP tuning cannot (notes).
    EXPECT_TRUE(listed(c.ignored, "_MPP IGNORE"));
    EXPECT_EQ(c.ignored.size(), 1u);
    EXPECT_TRUE(listed(c.notes, "_MPP BCKT"));
    EXPECT_TRUE(listed(c.notes, "_MPP NS2TRK"));
    EXPECT_FALSE(listed(c.notes, "_MPP LCBCKT"));  // blank or zero: nothing to report
    EXPECT_TRUE(listed(c.notes, "_MPP card 2"));
    // Without the '&' line, card 1 follows MPP card 1 directly.
    const Deck one = deck("*CONTACT_NODES_TO_SURFACE_MPP\n0,100\n5,6,4,3\n0.3\n1.0\n");
    const ContactCard n = read_contact(one, first(one, "CONTACT_NODES_TO_SURFACE_MPP"));
    EXPECT_EQ(n.surfa, 5);
    EXPECT_EQ(n.surfa_type, 4);
    EXPECT_DOUBLE_EQ(n.fs, 0.3);
}

// Optional cards C and D are read: set fields that change the results are not modelled (listed),
// the others (IGAP for implicit runs, output frames, SOFT = 2 options) are notes; a bad number in
// them is an input error.
TEST(ContactKeywords, OptionalCardsCAndDAreRead) {
    const Deck d = deck(
        "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n"
        "         5                   3\n"
        "       0.2       0.2\n"
        "        1.        1.\n"
        "         0       0.1\n"
        "        0.\n"
        "         1         1        0.        0.                            0.         0\n"
        "         0         0        0.       2.0\n");
    const ContactCard c = read_contact(d, first(d, "CONTACT_AUTOMATIC_SINGLE_SURFACE"));
    ASSERT_EQ(c.ignored.size(), 2u);
    EXPECT_EQ(c.ignored[0], "optional card C IGNORE");
    EXPECT_EQ(c.ignored[1], "optional card D FNLSCL");
    ASSERT_EQ(c.notes.size(), 1u);
    EXPECT_EQ(c.notes[0], "optional card C IGAP");
    const Deck bad = deck("*CONTACT_AUTOMATIC_SINGLE_SURFACE\n5,,3\n0.2\n1.\n0\n0.\n1,x\n");
    EXPECT_NE(error_of([&] { read_contact(bad, first(bad, "CONTACT_AUTOMATIC_SINGLE_SURFACE")); }).find("IGNORE"),
              std::string::npos);
}

// Optional cards E, F and G (lsdyna-keywords.md 6.1) are read like C and D: FRICSF, ICOR, REGION,
// PSTIFF and TETFAC change a solid-face penalty contact and are listed as not modelled; the
// SOFT = 2, shell, beam, tied and 2D options are notes; blank or zero fields are neither; a card
// after G is listed; a bad number names its field.
TEST(ContactKeywords, OptionalCardsEFAndGAreRead) {
    const std::string head =
        "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n"
        "         5                   3\n"
        "       0.2       0.2\n"
        "        1.        1.\n"
        "         0       0.1\n"   // A
        "        0.\n"             // B
        "         0         0        0.        0.       0.5\n"  // C: EDGEK
        "\n";                       // D: blank
    const Deck d = deck(head +
                        "1,0,1,1,0.5,1,1,701\n"  // E
                        "1,1,,0.,0,1,1,0.5\n"    // F
                        ",1\n");                 // G
    const ContactCard c = read_contact(d, first(d, "CONTACT_AUTOMATIC_SINGLE_SURFACE"));
    EXPECT_EQ(c.ignored, (std::vector<std::string>{"optional card E FRICSF", "optional card E ICOR",
                                                   "optional card E REGION", "optional card F PSTIFF",
                                                   "optional card F TETFAC"}));
    EXPECT_EQ(c.notes, (std::vector<std::string>{
                           "optional card C EDGEK", "optional card E SHAREC", "optional card E IPBACK",
                           "optional card E SRNDE", "optional card E FTORQ", "optional card F IGNROFF",
                           "optional card F SSFTYP", "optional card F SWTPR", "optional card G SHLOFF"}));
    // Cards E-G all zero or blank: nothing listed from them; a card after G: listed.
    const Deck zeros = deck(head + "0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0\n0,0\n1\n");
    const ContactCard z = read_contact(zeros, first(zeros, "CONTACT_AUTOMATIC_SINGLE_SURFACE"));
    EXPECT_EQ(z.ignored, (std::vector<std::string>{"cards after optional card G"}));
    EXPECT_EQ(z.notes, (std::vector<std::string>{"optional card C EDGEK"}));  // from card C
    const Deck bad = deck(head + "0,0,0,0,x\n");
    EXPECT_NE(error_of([&] { read_contact(bad, first(bad, "CONTACT_AUTOMATIC_SINGLE_SURFACE")); }).find("FRICSF"),
              std::string::npos);
}

// A blank line is a card of defaults (LS-DYNA reads it so), also when it is the block's last line.
TEST(ContactKeywords, TrailingBlankMandatoryCardTakesTheDefaults) {
    const Deck d = deck("*CONTACT_NODES_TO_SURFACE\n5,6,4,3\n0.3\n\n*CONTROL_CONTACT\n0.05\n");
    const ContactCard c = read_contact(d, first(d, "CONTACT_NODES_TO_SURFACE"));
    EXPECT_DOUBLE_EQ(c.fs, 0.3);
    EXPECT_DOUBLE_EQ(c.sfs, 1.0);
    EXPECT_DOUBLE_EQ(c.sfm, 1.0);
    const Deck none = deck("*CONTACT_NODES_TO_SURFACE\n5,6,4,3\n0.3\n");
    EXPECT_NE(error_of([&] { read_contact(none, first(none, "CONTACT_NODES_TO_SURFACE")); }).find("missing card"),
              std::string::npos);
}

TEST(ContactKeywords, PartInertiaAndConstrained) {
    const Deck d = deck(
        "*PART_INERTIA\n"
        "ball\n"
        "         1         1         2\n"
        "       0.0       0.0      50.0       2.5         0\n"
        "      10.0       0.0       0.0      11.0       0.0      12.0\n"
        "       0.0       0.0      -5.0       1.0\n"
        "*CONSTRAINED_RIGID_BODIES\n"
        "         1         2\n"
        "         1         3\n"
        "*CONSTRAINED_EXTRA_NODES_SET\n"
        "         1        10         1\n"
        "*CONSTRAINED_NODAL_RIGID_BODY\n"
        "       100                 7\n"
        "*INITIAL_VELOCITY_GENERATION\n"
        "         1         2      10.0       1.0       0.0       0.0\n"
        "       0.0       0.0       0.0       0.0       0.0       2.0\n"
        "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n"
        "         1         7         0         4       0.5\n"
        "*SET_SEGMENT\n"
        "         9\n"
        "         1         2         3         4\n"
        "         4         5         6\n"
        "*CONTROL_CONTACT\n"
        "      0.05       1.0                             2\n");
    const PartInertiaCard pi = read_part_inertia(d, first(d, "PART_INERTIA"));
    EXPECT_EQ(pi.title, "ball");
    EXPECT_DOUBLE_EQ(pi.mass, 2.5);
    EXPECT_DOUBLE_EQ(pi.inertia[5], 12.0);
    EXPECT_DOUBLE_EQ(pi.v[2], -5.0);
    EXPECT_DOUBLE_EQ(pi.w[0], 1.0);
    const auto merges = read_constrained_rigid_bodies(d, first(d, "CONSTRAINED_RIGID_BODIES"));
    ASSERT_EQ(merges.size(), 2u);
    EXPECT_EQ(merges[1].constrained, 3);
    const auto extra = read_constrained_extra_nodes(d, first(d, "CONSTRAINED_EXTRA_NODES_SET"));
    ASSERT_EQ(extra.size(), 1u);
    EXPECT_TRUE(extra[0].is_set);
    EXPECT_EQ(extra[0].iflag, 1);
    const auto nrb = read_constrained_nodal_rigid_body(d, first(d, "CONSTRAINED_NODAL_RIGID_BODY"));
    EXPECT_EQ(nrb.at(0).nsid, 7);
    const auto gen = read_initial_velocity_generation(d, first(d, "INITIAL_VELOCITY_GENERATION"));
    EXPECT_DOUBLE_EQ(gen.omega, 10.0);
    EXPECT_DOUBLE_EQ(gen.axis[2], 1.0);  // normalised
    const auto pm = read_prescribed_motion_rigid(d, first(d, "BOUNDARY_PRESCRIBED_MOTION_RIGID"));
    EXPECT_EQ(pm.at(0).dof, 7);
    EXPECT_DOUBLE_EQ(pm.at(0).sf, 0.5);
    const auto seg = read_set_segment(d, first(d, "SET_SEGMENT"));
    ASSERT_EQ(seg.segments.size(), 2u);
    EXPECT_EQ(seg.segments[1][3], 6);  // N4 blank: triangle
    const auto cc = read_control_contact(d, first(d, "CONTROL_CONTACT"));
    EXPECT_DOUBLE_EQ(cc.slsfac, 0.05);
    EXPECT_DOUBLE_EQ(cc.rwpnal, 1.0);
    EXPECT_EQ(cc.penopt, 2);
}

}  // namespace
}  // namespace myodyn::io
