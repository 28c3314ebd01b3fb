// How a command-line value names a variable or a state (--query, --evidence VAR=STATE):
// by name first, else by a numeric id or index when no name matches.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "engine/graph/factor_graph.h"

namespace loci::cli {

// The variable named `text`, else the one whose id `text` is (digits only).
std::optional<VarId> findVariable(const FactorGraph& g, const std::string& text);
// The state of `var` named `text`, else the one whose index `text` is.
std::optional<std::size_t> findState(const Variable& var, const std::string& text);
// "a, b, c" (the states of var), for messages.
std::string stateList(const Variable& var);

}  // namespace loci::cli
