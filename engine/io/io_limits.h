// Limits of the model and evidence readers (UAI, .evid, .fg): every count, cardinality
// and table size is checked against them, and against the bytes left in the file,
// before anything is allocated (docs/limits.md).
#pragma once

#include <cstddef>

namespace loci {

struct IoLimits {
  // Largest model or evidence file read, in bytes.
  std::size_t maxFileBytes = std::size_t{1} << 32;
  // Memory the graph read from one file may take: its tables (8 bytes an entry) and
  // its variables' state names (an estimated 32 bytes a state).
  std::size_t maxMemoryBytes = std::size_t{1} << 31;
};

}  // namespace loci
