// What every fuzz target shares: the input as text, loci::Error as a clean refusal.
// Anything else escapes (another exception aborts the run), so libFuzzer reports it, as
// it reports crashes, sanitizer findings and slow inputs (scripts/fuzz.sh).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/base/error.h"
#include "engine/io/io_limits.h"

namespace loci::fuzz {

// The model readers' limits under fuzzing: a memory budget of 64 MiB instead of 2 GiB.
// Within the default budget a 22-byte UAI file may declare a variable of 50 million
// states, which is a legitimate (large) model but takes over libFuzzer's 10 s deadline
// under ASan; the smaller budget takes the same checks down the same paths, so the
// fuzzer's time goes to the readers' logic instead of large, valid allocations.
inline const IoLimits kFuzzIoLimits{IoLimits{}.maxFileBytes, std::size_t{64} << 20};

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
