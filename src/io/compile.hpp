// Deck -> Model: interprets every keyword block, resolves ids, validates, builds the node gather.
#pragma once

#include <string>
#include <vector>

#include "core/model.hpp"
#include "io/deck.hpp"

namespace myodyn::io {

// A keyword (or keyword feature) the deck uses and myodyn does not support.
struct Unsupported {
    std::string what;   // e.g. "*MAT_MUSCLE" or "*SECTION_SOLID ELFORM 13"
    int count = 0;
    SourceLoc first;
};

// How myodyn treats a keyword (one table, io/keywords.cpp): runs it; reads it into the Model
// but its physics comes in a later issue (`myodyn run` refuses it, naming it); or does not know it.
enum class KeywordSupport { simulated, read_not_simulated, unknown };
const char* to_string(KeywordSupport s);  // "simulated", "read, not yet simulated", "unknown"

// The keyword blocks of one name (as written, e.g. "SECTION_BEAM_TITLE") in the deck.
struct KeywordUse {
    std::string keyword;  // with its leading '*'
    KeywordSupport support = KeywordSupport::unknown;
    int count = 0;
    SourceLoc first;
};

struct CompileResult {
    Model model;
    // Everything `myodyn run` refuses, in order of first appearance: unknown keywords, keywords
    // read but not yet simulated ("*ELEMENT_SHELL (read, not yet simulated)") and unsupported
    // features of known keywords.
    std::vector<Unsupported> unsupported;
    std::vector<std::string> warnings;
    std::vector<KeywordUse> keywords;  // every keyword block by name, in order of first appearance
};

// Throws InputError on the first error in the deck.
CompileResult compile_deck(const Deck& deck);

// read_deck + compile_deck.
CompileResult load_deck(const std::string& path);

}  // namespace myodyn::io
