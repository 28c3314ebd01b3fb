// GoogleTest expectations on runs of the loci CLI: a usage error (docs/cli.md) exits 2,
// prints "loci: error: " first on stderr and nothing on stdout.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "tests/support/run_command.h"

namespace loci::testing {

// `loci ARGS` is a usage error whose message starts with `prefix` and holds `mention`.
inline void expectUsageError(const std::string& args, const std::string& mention,
                             const std::string& prefix = "loci: error: ") {
  SCOPED_TRACE(args);
  const auto r = runCommand(cli() + " " + args);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace loci::testing
