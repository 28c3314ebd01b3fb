// A small seeded random source with fully specified output (SplitMix64), so simulated
// runs are identical on every platform and standard library; the sampling methods
// (uniform, Bernoulli, categorical, Poisson by inversion, normal by Box-Muller) are
// written here for the same reason (std::*_distribution differ between libraries).
#pragma once

#include <cstdint>
#include <span>

namespace loci {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next();
  double uniform();  // in [0, 1), 53 random bits
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal: Box-Muller from two uniforms (the second variate is not kept, so
  // the stream position depends on the calls only).
  double normal();
  bool bernoulli(double p);
  std::size_t index(std::size_t n);  // uniform in [0, n); n > 0
  // Index drawn with probability weights[i] / sum (weights >= 0, sum > 0).
  std::size_t categorical(std::span<const double> weights);
  // Poisson(lambda) by inversion of the cdf (fine for the small rates of room objects).
  std::size_t poisson(double lambda);
  // Fisher-Yates: every order of the items equally likely (bounded draws by Lemire's
  // multiply-and-reject, no division in the common case).
  void shuffle(std::span<std::uint32_t> items);

 private:
  std::uint64_t state_;
};

}  // namespace loci
