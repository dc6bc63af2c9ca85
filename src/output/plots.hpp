// `myodyn plot DIR`: PNG plots of a finished (or running) run's CSV histories, drawn by gnuplot
// into DIR/plots/. Next to each PNG, the gnuplot script that drew it (re-run it to restyle) and,
// for node and element histories, the extracted data in DIR/plots/data/.
//   energy.png         energies vs time (glstat.csv)
//   energy_ratio.png   total / (initial + external work) vs time
//   node_<id>.png      displacement and velocity components of a history node (nodout.csv)
//   truss_force.png    axial force of the history trusses (elout.csv)
//   solid_stress.png   von Mises stress and pressure of the history solids (elout.csv)
//   muscle.png         activation and total force of the *MAT_156 history trusses (elout.csv)
//   contact_force.png  contact interface resultants per side (rcforc.csv)
//   wall_force.png     rigid-wall forces (rwforc.csv)
// Axis labels carry units from --units, else from the *CONTROL_UNITS names the run recorded in
// run.log (line "units: LENGTH TIME MASS TEMP"), else none.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace myodyn::output {

// Unit labels of a consistent unit system, e.g. "mm-ms-kg" (mm, ms, kg: kN, GPa, J).
struct UnitSystem {
    std::string time, length, velocity, acceleration, force, stress, energy;
};
// Throws PlotError for a name it does not know; "" gives empty labels (no units shown).
UnitSystem unit_system(const std::string& name);
// The names unit_system accepts, for help texts.
std::string known_unit_systems();
// Labels from *CONTROL_UNITS names (LENGTH m mm cm in ft, TIME sec ms min hr micro_s, MASS kg g
// ton mtrc_ton lb oz): one of the named systems when they match it (mm ms kg = mm-ms-kg), else
// derived labels such as "kg*mm/ms^2" for force.
UnitSystem unit_system_from_names(const std::string& length, const std::string& time, const std::string& mass);
// The units a run recorded in DIR/run.log ("units: mm ms kg k"); empty labels when none.
UnitSystem recorded_units(const std::string& dir);

class PlotError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PlotRequest {
    std::string dir;                // the run's output folder
    std::string what = "all";       // energy | nodes | elements | contact | all
    std::vector<id_t> nodes;        // empty: every node in nodout.csv (at most 8)
    std::string units;              // unit system name, "" = the units run.log records (or none)
    std::string gnuplot = "gnuplot";
};

struct PlotReport {
    std::vector<std::string> written;  // PNG paths
    std::vector<std::string> skipped;  // why a requested plot was not drawn
};

// Throws PlotError when DIR holds no run, a requested node has no history, or gnuplot fails.
PlotReport make_plots(const PlotRequest& request);

}  // namespace myodyn::output
