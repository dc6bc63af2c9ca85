// ParaView output: one VTK XML UnstructuredGrid file (.vtu, binary appended, zlib-compressed)
// per state in DIR/states/, indexed with their times by DIR/states.pvd, so ParaView opens the
// run as an animation. Point data (Float64, the values nodout reports): node_id (the deck's),
// displacement, velocity (at the state's time, as nodout), acceleration, contact_force. Cell data
// (Float32, as LS-DYNA's d3plot): part_id and element_id (Int64), von_mises, pressure, stress
// (6 components xx yy zz xy yz zx, global frame: ParaView's symmetric-tensor order); models with
// trusses add axial_force and axial_stress (0 for solids), models with *MAT_156 trusses activation,
// fibre_stretch (L / L0) and fibre_force (0 elsewhere), models with hex8 ELFORM 1 blocks (hourglass
// control) hourglass_energy_density (hourglass work since t = 0 per reference volume, 0 for other
// elements). A truss's stress tensor is its axial stress along its current direction, s n (x) n. Points (Float64) are the current coordinates.
// Trusses are VTK_LINE (3), 4-node tets VTK_TETRA (10), hexahedra, wedges and pyramids 12, 13, 14.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "output/output_writer.hpp"

namespace myodyn::output {

// Encodes states of one model as whole .vtu files. The arrays that never change (ids,
// connectivity, offsets, types) are compressed once (zlib level 1); the state arrays are cut into
// 256 kB blocks, each a zlib stream: Z_RLE (runs, then Huffman codes of the bytes) when the
// block's byte entropy promises a saving of 10 % or more, else stored (noisy floating-point
// mantissas, where deflate would save a few percent at ten times the cost). Blocks are compressed
// in parallel (OpenMP), each decided by its own bytes, so the file is the same at any number of
// threads. Buffers are kept from state to state.
class VtuEncoder {
public:
    explicit VtuEncoder(const Model& model);
    ~VtuEncoder();
    VtuEncoder(const VtuEncoder&) = delete;
    VtuEncoder& operator=(const VtuEncoder&) = delete;

    // The file of one state as consecutive pieces, valid until the next call.
    std::span<const std::string_view> encode_pieces(const State& state);
    // The same in two steps: capture copies what the file needs from the State into the
    // encoder's buffers (the State may change afterwards); encode_captured compresses and lays out
    // the captured state (may run on another thread; pieces valid until the next capture).
    void capture(const State& state);
    std::span<const std::string_view> encode_captured();
    // The same file in one string.
    std::string encode(const State& state);

private:
    struct Layout;
    std::unique_ptr<Layout> layout_;
};

// One state as a whole .vtu file (a VtuEncoder used once).
std::string encode_vtu(const Model& model, const State& state);

// The .pvd collection listing (time, file relative to the .pvd) pairs.
std::string encode_pvd(const std::vector<std::pair<real_t, std::string>>& states);

// Writes DIR/states/state_NNNNN.vtu at the requested interval (t = 0, the first cycle at or
// after each k * interval, the final state) and rewrites DIR/states.pvd after each; both through
// a temporary file and a rename.
//
// Asynchronous (the default): at an output time the solver's thread only captures the state
// (VtuEncoder::capture: derived fields and copies, no compression); a writer thread compresses
// it, writes the .vtu, then the .pvd that lists it, while the solver goes on. At most one state
// is in flight: the next output time first waits for it, so memory is one encoder's buffers.
// The files are the same bytes as written synchronously. A writer error is thrown on the
// solver's thread at the next output time or at the end. A checkpoint (save_resume) first waits
// for the state in flight, so a restart never lists a state that is not on disk; a SIGKILL may
// lose the one state in flight, never leaving a partial file under a real name (tmp + rename) or
// a .pvd entry without its file.
class VtuSeries final : public OutputWriter {
public:
    VtuSeries(std::string dir, real_t interval, bool asynchronous = true);
    ~VtuSeries() override;
    VtuSeries(const VtuSeries&) = delete;
    VtuSeries& operator=(const VtuSeries&) = delete;
    void on_start(const Model& model, const State& state) override;
    void on_cycle(const Model& model, const State& state) override;
    void on_finish(const Model& model, const State& state, solver::RunStatus status) override;

    std::string resume_key() const override { return "states.pvd"; }
    void save_resume(ByteWriter& w) const override;
    void restore_resume(ByteReader& r) override;

    const std::vector<std::pair<real_t, std::string>>& states() const { return states_; }

    // Waits until the state in flight (if any) is on disk; rethrows the writer's error.
    void flush() const;

private:
    class Worker;
    void write_state(const Model& model, const State& state);
    std::string dir_;
    OutputClock clock_;
    std::vector<std::pair<real_t, std::string>> states_;
    std::unique_ptr<VtuEncoder> encoder_;
    std::unique_ptr<Worker> worker_;  // null: synchronous
    bool resumed_ = false;
};

}  // namespace myodyn::output
