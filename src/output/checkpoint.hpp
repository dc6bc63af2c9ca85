// Restart files. A checkpoint holds the whole State (every field of core/state.hpp, bit for bit),
// the end time of the run and the progress of every output writer, behind a header with a format
// version, the myodyn version and a fingerprint of the Model it belongs to; a checksum closes it.
// Restoring it and calling solver::run with RunOptions::resume continues the run exactly: the
// restarted run's State and files equal those of an uninterrupted run bit for bit.
//
// Layout (little-endian): "MYODYNCP", u32 format, u32 0x01020304 (byte order), string version,
// u64 model fingerprint, i64 nodes, i64 elements, string deck, f64 end time, f64 checkpoint
// interval, the State, u64 number
// of writers, (string key, string progress) per writer, u64 FNV-1a checksum of all bytes before.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/state.hpp"
#include "output/output_writer.hpp"

namespace myodyn::output {

// 3: State::function_locals; 4: per-wall energies; 5: BlockState::hourglass_energy
inline constexpr std::uint32_t k_checkpoint_format = 5;

// The number of fields of each State struct that the format serialises. The checkpoint test
// counts the fields of the structs themselves and fails when one gains a field: serialise the
// new field in checkpoint.cpp, update the count here and bump k_checkpoint_format.
inline constexpr std::size_t k_state_fields = 21;
inline constexpr std::size_t k_block_state_fields = 12;
inline constexpr std::size_t k_muscle_state_fields = 5;      // material::Mat156::State
inline constexpr std::size_t k_activation_state_fields = 3;  // material::ActivationState
inline constexpr std::size_t k_energies_fields = 10;
inline constexpr std::size_t k_diagnostics_fields = 4;
inline constexpr std::size_t k_rigid_state_fields = 2;         // rigid::RigidState
inline constexpr std::size_t k_rigid_body_state_fields = 7;    // rigid::RigidBodyState
inline constexpr std::size_t k_contact_state_fields = 8;       // contact::ContactState
inline constexpr std::size_t k_contact_resultant_fields = 2;   // contact::ContactResultant
inline constexpr std::size_t k_wall_state_fields = 6;          // contact::RigidWallState

// A checkpoint that cannot be used with this deck or this myodyn (the CLI exits with code 2).
class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Hash of what makes a State belong to a Model: node ids and reference coordinates, initial
// velocities, element blocks (type, part, ids, connectivity), parts, sections, material ids,
// keywords and elastic constants, constraints, loads and the time-step controls.
std::uint64_t model_fingerprint(const Model& model);

struct Checkpoint {
    State state;
    real_t end_time = 0;          // of the run that wrote it (a restart keeps it unless overridden)
    real_t checkpoint_every = 0;  // its --checkpoint-every (likewise)
    std::vector<std::pair<std::string, std::string>> outputs;  // writer key -> saved progress
};

std::string encode_checkpoint(const Model& model, const State& state, real_t end_time,
                              const std::vector<const OutputWriter*>& writers, real_t checkpoint_every = 0);
// Throws CheckpointError (named `path`) for a foreign, damaged, other-version or other-deck file.
Checkpoint decode_checkpoint(const Model& model, std::string_view bytes, const std::string& path);
Checkpoint read_checkpoint(const Model& model, const std::string& path);

// Hands each writer its saved progress; writers without one start their file afresh.
void restore_outputs(const Checkpoint& checkpoint, const std::vector<OutputWriter*>& writers);
// Whether the checkpoint holds the progress of the writer with this key.
bool has_output(const Checkpoint& checkpoint, const std::string& key);

// Throws CheckpointError unless `dir` holds every file the checkpoint continues (the restart must
// write into the folder of the checkpointed run).
void verify_output_folder(const Checkpoint& checkpoint, const std::string& dir);

// Writes `path` (atomically, synced) at the first cycle at or after each k * interval.
class CheckpointWriter final : public solver::Observer {
public:
    CheckpointWriter(std::string path, real_t interval, real_t end_time, std::vector<const OutputWriter*> writers)
        : path_(std::move(path)), clock_(interval), end_time_(end_time), writers_(std::move(writers)) {}
    void on_start(const Model& model, const State& state) override;
    void on_cycle(const Model& model, const State& state) override;
    void on_finish(const Model&, const State&, solver::RunStatus) override {}
    // Writes a checkpoint of the current state now (used when a run is interrupted).
    void write_now(const Model& model, const State& state);
    const std::string& path() const { return path_; }
    int written() const { return written_; }


private:
    std::string path_;
    OutputClock clock_;
    real_t end_time_;
    std::vector<const OutputWriter*> writers_;
    int written_ = 0;
};

}  // namespace myodyn::output
