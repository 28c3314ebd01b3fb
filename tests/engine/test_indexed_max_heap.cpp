#include "engine/approx/indexed_max_heap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

namespace loci {
namespace {

TEST(IndexedMaxHeap, TopIsTheLargestKeyUnderRandomUpdates) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> keys(300);
  for (double& k : keys) k = u(rng);
  IndexedMaxHeap heap(keys);
  ASSERT_TRUE(heap.valid());
  for (int step = 0; step < 3000; ++step) {
    const auto item = static_cast<std::uint32_t>(rng() % keys.size());
    keys[item] = step % 7 == 0 ? 0.0 : u(rng);
    heap.update(item, keys[item]);
    const double best = *std::max_element(keys.begin(), keys.end());
    ASSERT_EQ(heap.topKey(), best) << step;
    ASSERT_EQ(keys[heap.top()], best);
    ASSERT_EQ(heap.key(item), keys[item]);
  }
  EXPECT_TRUE(heap.valid());
  std::ostringstream os;
  heap.print(os);
  EXPECT_NE(os.str().find("300 items"), std::string::npos);
}

TEST(IndexedMaxHeap, PushedItemsJoinWithTheirKeys) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> keys(5, 0.5);
  IndexedMaxHeap heap(keys);
  for (int step = 0; step < 500; ++step) {
    if (step % 3 == 0) {
      keys.push_back(u(rng));
      heap.push(keys.back());
    } else {
      const auto item = static_cast<std::uint32_t>(rng() % keys.size());
      heap.update(item, keys[item] = u(rng));
    }
    ASSERT_EQ(heap.size(), keys.size());
    ASSERT_EQ(heap.topKey(), *std::max_element(keys.begin(), keys.end())) << step;
    ASSERT_TRUE(heap.valid()) << step;
  }
}

}  // namespace
}  // namespace loci
