// Limits on what the model parser and the semantic pass accept (docs/limits.md). Past
// a limit they throw a ParseError or SemanticError naming file:line:column and the
// limit; a caller with larger models raises it.
#pragma once

#include <cstddef>
#include <string>

namespace loci::dsl {

struct DslLimits {
  // Formula nesting, counted twice, each count at most this: while parsing, every `(`,
  // negation and quantifier opens a level; in the syntax tree, every operator is a
  // level (an `&` or `|` chain of any length is one, a chain of n `->` or `<->` is n:
  // they nest). Every pass over a formula recurses this deep, so this bounds the stack.
  std::size_t maxNesting = 100;
  std::size_t maxFileBytes = std::size_t{16} << 20;  // one model file, included ones too
  std::size_t maxIncludeDepth = 64;                   // files including files
  std::size_t maxRangeStates = 100000;                // states of a range domain lo..hi
  std::size_t maxTableEntries = std::size_t{1} << 22;  // entries of one table template
};

// What a formula nested past the limit is told, by the parser or the semantic pass.
inline std::string nestingLimitMessage(const DslLimits& limits) {
  return "formula nested deeper than the limit of " + std::to_string(limits.maxNesting) +
         " levels (DslLimits::maxNesting)";
}

}  // namespace loci::dsl
