// Unit tests of output/plots.cpp's unit labels: the named systems, labels derived from
// *CONTROL_UNITS names, and the units a run records in run.log (run_log.hpp units_log_line).
#include "output/plots.hpp"

#include <gtest/gtest.h>

#include "output/run_log.hpp"
#include "support/decks.hpp"
#include "unit/output/output_decks.hpp"

namespace myodyn::output {
namespace {

TEST(PlotUnits, ControlUnitsNamesMatchTheNamedSystems) {
    const UnitSystem a = unit_system_from_names("mm", "ms", "kg");
    const UnitSystem b = unit_system("mm-ms-kg");
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.force, "kN");
    EXPECT_EQ(a.stress, "GPa");
    EXPECT_EQ(a.energy, "J");
    EXPECT_EQ(unit_system_from_names("MM", "SEC", "MTRC_TON").stress, "MPa");  // mm-s-t, any case
    EXPECT_EQ(unit_system_from_names("m", "sec", "kg").force, "N");
    EXPECT_EQ(unit_system_from_names("", "", "").time, "");
}

TEST(PlotUnits, OtherCombinationsGetDerivedLabels) {
    const UnitSystem u = unit_system_from_names("cm", "micro_s", "g");
    EXPECT_EQ(u.time, "us");
    EXPECT_EQ(u.length, "cm");
    EXPECT_EQ(u.velocity, "cm/us");
    EXPECT_EQ(u.force, "g*cm/us^2");
    EXPECT_EQ(u.energy, "g*cm^2/us^2");
}

TEST(PlotUnits, ControlUnitsReachRunLogAndThePlotLabels) {
    test::OutputDeck d;
    d.extra = "*CONTROL_UNITS\n$   LENGTH      TIME      MASS      TEMP\n        mm        ms        kg         k\n";
    const Model m = test::compile_text(test::output_deck(d));
    EXPECT_EQ(m.control.unit_length, "mm");
    EXPECT_EQ(m.control.unit_time, "ms");
    EXPECT_EQ(m.control.unit_mass, "kg");
    EXPECT_EQ(m.control.unit_temperature, "k");
    const std::string line = units_log_line(m.control);
    EXPECT_EQ(line, "units: mm ms kg k");
    const std::string dir = test::temp_dir("plot_units_run_log");
    test::write_file(dir + "/run.log", "myodyn x\n" + line + "\nstatus: normal\n");
    EXPECT_EQ(recorded_units(dir).energy, "J");
    EXPECT_EQ(recorded_units(test::temp_dir("plot_units_none")).energy, "");
    // Without the card: no line; a blank card: LS-DYNA's defaults (m sec kg k).
    EXPECT_EQ(units_log_line(test::compile_text(test::output_deck({})).control), "");
    d.extra = "*CONTROL_UNITS\n\n";
    EXPECT_EQ(units_log_line(test::compile_text(test::output_deck(d)).control), "units: m sec kg k");
}

}  // namespace
}  // namespace myodyn::output
