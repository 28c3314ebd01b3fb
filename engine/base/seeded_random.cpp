#include "engine/base/seeded_random.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "engine/base/error.h"

namespace loci {

std::uint64_t SeededRandom::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SeededRandom::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double SeededRandom::normal() {
  const double u1 = 1.0 - uniform();  // in (0, 1]: the log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

bool SeededRandom::bernoulli(double p) { return uniform() < p; }

std::size_t SeededRandom::index(std::size_t n) {
  LOCI_REQUIRE(n > 0, "index() needs n > 0");
  return static_cast<std::size_t>(uniform() * static_cast<double>(n)) % n;
}

void SeededRandom::shuffle(std::span<std::uint32_t> items) {
  LOCI_REQUIRE(items.size() <= 0xFFFFFFFFu, "shuffle: at most 2^32 - 1 items");
  for (std::size_t i = items.size(); i > 1; --i) {
    const auto n = static_cast<std::uint32_t>(i);
    std::uint64_t m = (next() >> 32) * n;
    if (static_cast<std::uint32_t>(m) < n) {
      const std::uint32_t reject = (0u - n) % n;  // 2^32 mod n: draws below it are biased
      while (static_cast<std::uint32_t>(m) < reject) m = (next() >> 32) * n;
    }
    std::swap(items[i - 1], items[m >> 32]);
  }
}

std::size_t SeededRandom::categorical(std::span<const double> weights) {
  double total = 0;
  for (double w : weights) {
    LOCI_REQUIRE(std::isfinite(w) && w >= 0, "categorical weights must be finite and >= 0");
    total += w;
  }
  LOCI_REQUIRE(total > 0, "categorical weights sum to 0");
  const double u = uniform() * total;
  double acc = 0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0) continue;
    acc += weights[i];
    last = i;
    if (u < acc) return i;
  }
  return last;  // rounding: the last index with weight
}

std::size_t SeededRandom::poisson(double lambda) {
  LOCI_REQUIRE(std::isfinite(lambda) && lambda >= 0 && lambda < 500, "Poisson rate must be in [0, 500)");
  const double u = uniform();
  double p = std::exp(-lambda), cdf = p;
  std::size_t n = 0;
  while (u >= cdf && n < 10000) {
    ++n;
    p *= lambda / static_cast<double>(n);
    cdf += p;
    if (p == 0 && cdf < u) break;  // cdf rounding below 1
  }
  return n;
}

}  // namespace loci
