// LS-DYNA ASCII time histories, in the layout LS-DYNA (and LSTC's l2a) writes them, so that
// existing post-processing scripts read them: glstat, nodout, elout (trusses and solids),
// spcforc, matsum, rcforc, rwforc. Formats: ../shared/reference/lsdyna-keywords.md section 9; each file has the
// common two-line header, then one block per output time. They share the intervals and output
// times of their CSV twins (history_writers.hpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "output/output_writer.hpp"

namespace myodyn::output {

// The writers for the model's *DATABASE_* requests (glstat always, like glstat.csv).
// `ws`, the Workspace the run advances (may be null; it must outlive the writers): glstat then
// names the element that controls the time step (from the element steps of the cycle), and
// matsum sums each part's internal and hourglass energy from the per-task work of every cycle
// (the same increments glstat's totals add up). Without it glstat's first line carries the cycle
// only and matsum's inten is the elastic strain energy from the stresses (elastic_part_energy).
std::vector<std::unique_ptr<OutputWriter>> make_ascii_histories(const Model& model, const std::string& dir,
                                                                real_t end_time, const Workspace* ws = nullptr);

// The element whose step sets dt (TSSFAC x its step, mass scaling included), or the LCTM curve
// when that is smaller. block = k_no_index: no finite element step (rigid only).
struct DtControl {
    index_t block = k_no_index;
    index_t element = k_no_index;  // in the block
    bool curve = false;            // *CONTROL_TIMESTEP LCTM limits the step
};
DtControl find_dt_control(const Model& model, const State& state, const Workspace& ws);

// glstat's first line of a block: " dt of cycle%8d is controlled by solid%10d of part%10d".
std::string glstat_dt_line(const Model& model, const State& state, const DtControl* control);

// LS-DYNA's E format with 2-digit exponents: values below 1e-99 in magnitude are written as 0 so
// that no field widens (a 3-digit exponent would fill the blank that separates the fields).
real_t ascii_value(real_t v);

// Per-part sums that matsum reports, at the current state.
struct PartSums {
    real_t internal = 0;         // internal energy of the part's elements (see compute_part_sums)
    real_t kinetic = 0;          // 1/2 m v^2 of the part's share of its nodes
    real_t momentum[3] = {0, 0, 0};
    real_t hourglass = 0;
    real_t added_mass = 0;
};
// One entry per model part (m.parts order). Nodal mass is split between the parts meeting at a
// node in proportion to their elements' lumped mass, so the parts' kinetic energies add up to
// the model's. internal / hourglass: `work` (n_parts x 2: stress work, hourglass work summed
// over the run) when given, else the elastic strain energy of *MAT_ELASTIC parts and 0.
std::vector<PartSums> compute_part_sums(const Model& model, const State& state,
                                        const std::vector<real_t>* work = nullptr);

// The strain energy of the *MAT_ELASTIC elements of each part from their stresses (0 for other
// laws): F^2 L0 / (2EA) for trusses, V0/(2E) [(1+nu) s:s - nu tr(s)^2] for solids.
std::vector<real_t> elastic_part_energy(const Model& model, const State& state);

}  // namespace myodyn::output
