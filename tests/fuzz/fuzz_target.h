// What every fuzz target shares: the input as text, loci::Error as a clean refusal.
// Anything else escapes (another exception aborts the run), so libFuzzer reports it, as
// it reports crashes, sanitizer findings and slow inputs (scripts/fuzz.sh).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/base/error.h"

namespace loci::fuzz {

// Runs `read` on the input; a loci::Error is the reader refusing it, which is fine.
template <class Read>
int readOrRefuse(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const loci::Error&) {
  }
  return 0;
}

}  // namespace loci::fuzz
