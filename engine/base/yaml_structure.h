// Checks the structure of a YAML text before anything walks its tree. YAML aliases
// make the tree a graph: an alias inside its own anchor (`a: &c {k: *c}`, or a merge
// key `<<: *c`) is a cycle, and aliases of aliases can expand a short file into
// billions of nodes, so a recursive walk may never end. yaml-cpp loads both as they are.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace loci {

struct YamlLimits {
  std::size_t maxFileBytes = std::size_t{16} << 20;
  std::size_t maxDepth = 64;                // nested mappings and sequences
  std::size_t maxNodes = std::size_t{1} << 20;  // nodes, with every alias expanded
};

// What is wrong, where: `line` is 1-based (0: unknown), `path` the keys and indices
// down to the value, joined by '/'.
struct YamlProblem {
  std::size_t line = 0;
  std::string path;
  std::string message;
};

// The first structural problem of `text` (a cycle through an alias, nesting deeper
// than limits.maxDepth, more than limits.maxNodes nodes once aliases are expanded), or
// nullopt. A YAML syntax error is left to the loader.
std::optional<YamlProblem> findYamlStructureProblem(const std::string& text, const YamlLimits& limits);

}  // namespace loci
