// Part of io::write_deck (write_deck.cpp): the rigid-body, rigid-wall and contact cards.
#pragma once

#include <string>

#include "core/model.hpp"
#include "io/write_deck.hpp"

namespace myodyn::io::detail {

// Appends to `out` the cards of model.rigid (beyond *MAT_RIGID and *PART_INERTIA, which the parts
// carry), model.control_contact, model.rigid_walls and model.contact, with the node, part and
// segment sets they refer to (fresh ids from 1: write_deck writes no other sets of these kinds).
void write_mechanics(const Model& model, WriteReport& report, std::string& out);

}  // namespace myodyn::io::detail
