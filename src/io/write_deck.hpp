// Writes a Model as a self-contained LS-DYNA keyword deck that myodyn reads back into an identical
// Model (every real bit for bit): fixed-width cards with each real in its shortest round-trip
// form; a card whose value does not fit its columns is written in comma free format instead
// (LS-DYNA reads both, card by card). The card helpers below are meant for every writer of decks
// (src/build/muscle_builder.cpp formats its own cards and could use them).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace myodyn::io {

// One field of a card to write: its text (no padding) and its width in columns.
struct OutField {
    std::string text;
    int width = 10;
};
OutField int_field(id_t v, int width = 10);
// Shortest text that parses back to exactly `v` ("0.1", "1e-09", "-0").
OutField real_field(real_t v, int width = 10);
OutField text_field(std::string s, int width = 10);
inline OutField blank_field(int width = 10) { return {"", width}; }

// The card as one line: right-justified fields; comma free format if a value is wider than
// its field (or contains a comma-free-format hazard such as a blank inside a number).
std::string card_line(std::initializer_list<OutField> fields);
std::string card_line(const std::vector<OutField>& fields);

struct WriteReport {
    // What the Model holds but the deck does not (each entry names the item and why). Empty:
    // reading the deck gives back the same Model.
    std::vector<std::string> omitted;
};

// The deck text: *KEYWORD, *TITLE, controls, database requests, nodes, parts (with their
// *HOURGLASS, *PART_INERTIA), sections, materials, elements, curves and functions, constraints,
// prescribed motions, initial velocities (*INITIAL_VELOCITY_GENERATION is already in them), loads,
// rigid-body constraints and motions, *CONTROL_CONTACT, rigid walls, contact interfaces with the
// sets they need (io/write_mechanics.hpp), *END; also the data read but not yet simulated (shells,
// discrete elements, their sections, element sets, *PART_CONTACT / _AVERAGED, *CONTROL_SOLID /
// _ENERGY / _DAMPING, *DAMPING_GLOBAL, *MAT_NULL / 003 / 024 and the parts using them), and the
// *MAT_ / *SECTION_ blocks myodyn does not read at all, as read (Model::unread_materials).
// What the Model holds that no card can say is listed in `report` (e.g. an element set naming
// elements that were not read, a body load without a curve). Other keywords the compile step
// reports unsupported (*CONTROL_ACCURACY, *AIRBAG_..., ...) are not in the Model and not written:
// CompileResult::unsupported lists them.
std::string deck_text(const Model& model, WriteReport* report = nullptr);

// Writes deck_text to `path` (throws std::runtime_error if the file cannot be written).
WriteReport write_deck(const Model& model, const std::string& path);

}  // namespace myodyn::io
