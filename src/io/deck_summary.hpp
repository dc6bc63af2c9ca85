// What `myodyn check` reports about a deck: the include tree, parameters, keyword counts, parts,
// materials, warnings and unsupported keywords, as text lines or as JSON for tools.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "io/compile.hpp"
#include "io/deck.hpp"

namespace myodyn::io {

// The include tree, one file per line, children indented under their parent:
//   "  sub/a.k  (included at main.k:4)" and, for an *INCLUDE_TRANSFORM,
//   "  [offsets nodes 100 elements 1000 ..., FCTLEN 1000, TRANID 7]". Missing includes are listed
//   as "  name  (missing, included at file:line)". Every line starts with `indent`.
std::string include_tree_text(const Deck& deck, const std::string& indent = "  ");

// Machine-readable summary (stable keys; see docs in apps/myodyn.cpp check_command):
// {"deck", "title", "status", "counts": {...}, "keywords": {NAME: count}, "parts": [...],
//  "materials": [...], "parameters": [...], "include_tree": {...}, "missing_includes": [...],
//  "warnings": [...], "unsupported": [{"what", "count", "first": {"file", "line"}}],
//  "keywords_simulated" / "keywords_read_not_simulated" / "keywords_unknown":
//  [{"keyword", "count", "first": {"file", "line"}}]}
nlohmann::ordered_json check_json(const Deck& deck, const CompileResult& result);

// The three keyword lists, each headed "keywords simulated (N):", "keywords read, not yet
// simulated (N):", "keywords unknown (N):", one row per keyword name:
//   "  *NAME   xCOUNT  first at file:line".
std::string keyword_lists_text(const CompileResult& result);

// {"deck", "status": "input_error", "error": {"file", "line", "keyword", "field", "message"}}
nlohmann::ordered_json input_error_json(const std::string& deck, const InputError& e);

}  // namespace myodyn::io
