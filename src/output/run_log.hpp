// DIR/run.log: what ran and how it ended, for a person reading the folder later: the deck, the
// version, the start, warnings, restarts and checkpoints, the final summary. Rewritten whole
// (temporary file + rename) at every change, so it is complete whenever the run stops.
#pragma once

#include <string>

#include "core/model.hpp"

namespace myodyn::output {

class RunLog {
public:
    explicit RunLog(std::string path) : path_(std::move(path)) {}
    // Continues the log a checkpointed run left (a restart adds to it).
    void resume();
    // Appends one line (without its newline) and rewrites the file.
    void line(const std::string& text);
    const std::string& text() const { return text_; }

private:
    std::string path_, text_;
};

// The run.log line recording *CONTROL_UNITS, "units: LENGTH TIME MASS TEMP" (read back by
// `myodyn plot`, plots.hpp recorded_units); "" when the deck has no *CONTROL_UNITS.
std::string units_log_line(const ControlSettings& control);

// Local date and time, "YYYY-MM-DD HH:MM:SS".
std::string local_timestamp();

}  // namespace myodyn::output
