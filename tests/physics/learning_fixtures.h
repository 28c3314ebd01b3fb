// A synthetic relation data set whose FOR truth follows a known sparse logistic rule on
// two features (40, sep, and 81, containment) of otherwise random features with
// feature-specific offsets and scales; every third scene holds a sphere.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "physics/relation_dataset.h"

namespace loci::testing {

inline constexpr double kTrueBias = -0.5, kTrueSep = -3.0, kTrueContainment = 2.0;

// The standardised value z of feature j (1-based) from its raw value, as generated.
inline double featureOffset(std::size_t j) { return 0.1 * static_cast<double>(j); }
inline double featureScale(std::size_t j) { return 0.01 * static_cast<double>(j + 1); }

inline RelationDataset syntheticFor(std::size_t scenes, std::size_t pairsPerScene, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  RelationDataset d;
  d.header.scenes = scenes;
  const auto n = static_cast<Eigen::Index>(scenes * pairsPerScene);
  d.features.resize(n, 93);
  d.truths = Eigen::MatrixXd::Constant(n, 5, std::nan(""));
  Eigen::Index row = 0;
  for (std::size_t s = 0; s < scenes; ++s)
    for (std::size_t k = 0; k < pairsPerScene; ++k, ++row) {
      RelationPair p;
      p.scene = static_cast<std::uint32_t>(s);
      p.o = static_cast<std::uint32_t>(k + 1);
      p.landmark = 0;
      p.typeO = (s % 3 == 0 && k == 0) ? BodyType::Sphere : BodyType::Box;
      d.pairs.push_back(p);
      for (std::size_t j = 1; j <= 93; ++j)
        d.features(row, static_cast<Eigen::Index>(j - 1)) = featureOffset(j) + featureScale(j) * normal(rng);
      const double zSep = normal(rng), zCon = normal(rng);
      d.features(row, 39) = featureOffset(40) + featureScale(40) * zSep;
      d.features(row, 80) = featureOffset(81) + featureScale(81) * zCon;
      const double a = kTrueBias + kTrueSep * zSep + kTrueContainment * zCon;
      d.truths(row, 0) = uniform(rng) < 1.0 / (1.0 + std::exp(-a)) ? 1.0 : 0.0;
    }
  d.scenesRead = scenes;
  return d;
}

}  // namespace loci::testing
