#include "output/run_log.hpp"

#include <ctime>

#include "output/file_io.hpp"

namespace myodyn::output {

void RunLog::line(const std::string& text) {
    text_ += text;
    text_ += '\n';
    write_file_atomically(path_, text_);
}

void RunLog::resume() {
    try {
        text_ = read_whole_file(path_);
    } catch (const std::exception&) {
        text_.clear();  // no log to continue: start one
    }
    if (!text_.empty() && text_.back() != '\n') text_ += '\n';
}

std::string units_log_line(const ControlSettings& c) {
    if (c.unit_length.empty() && c.unit_time.empty() && c.unit_mass.empty()) return {};
    return "units: " + c.unit_length + " " + c.unit_time + " " + c.unit_mass + " " + c.unit_temperature;
}

std::string local_timestamp() {
    const std::time_t now = std::time(nullptr);
    char buf[32] = "";
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    return buf;
}

}  // namespace myodyn::output
