// JunctionTreeParams::progress: the first call reports the planned total with nothing
// done, done never decreases and ends at the total, on one thread and on several; the
// callback does not change the answer.
#include <gtest/gtest.h>

#include <vector>

#include "engine/exact/junction_tree.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

struct Recorded {
  std::vector<JunctionTreeProgress> calls;
  InferenceResult result;
};

Recorded runRecording(const FactorGraph& g, std::size_t threads, bool map) {
  Recorded rec;
  JunctionTreeParams p;
  p.threads = threads;
  p.map = map;
  p.progress = [&rec](const JunctionTreeProgress& at) { rec.calls.push_back(at); };
  rec.result = JunctionTree(p).run(g);
  return rec;
}

TEST(JunctionTreeProgress, CountsFromNothingToTheTotal) {
  testing::RandomModels rm(3);
  for (const FactorGraph& g : {rm.tree(60), rm.grid(5, 6), rm.dense(20, 30, 3)}) {
    for (std::size_t threads : {1, 3}) {
      for (bool map : {false, true}) {
        SCOPED_TRACE(std::to_string(threads) + " threads, map " + std::to_string(map));
        const Recorded rec = runRecording(g, threads, map);
        ASSERT_GE(rec.calls.size(), 2u);
        EXPECT_EQ(rec.calls.front().done, 0.0);
        const double total = rec.calls.front().total;
        EXPECT_GT(total, 0.0);
        for (std::size_t i = 1; i < rec.calls.size(); ++i) {
          EXPECT_EQ(rec.calls[i].total, total);
          EXPECT_GE(rec.calls[i].done, rec.calls[i - 1].done);
        }
        EXPECT_EQ(rec.calls.back().done, total);
        // Max-product adds a third pass over the same tables.
        if (map) {
          EXPECT_DOUBLE_EQ(total, 1.5 * runRecording(g, threads, false).calls.front().total);
        }
        const InferenceResult quiet = JunctionTree(JunctionTreeParams{}).run(g);
        EXPECT_EQ(rec.result.marginals, quiet.marginals);
        EXPECT_EQ(*rec.result.logZ, *quiet.logZ);
      }
    }
  }
}

}  // namespace
}  // namespace loci
