// Labelled trajector/landmark pairs for fitting the ON/IN perceptual models
// (learn/perceptual_model_fit.h), all drawn from one seed:
//   ON  a book (0.2 x 0.15 x 0.03 m) on a table top (1.0 x 0.8 x 0.05 m) tilted by
//       U(0, tiltMax) about its y axis: the book lies parallel to the top, shifted along
//       the top's x axis by U(shiftMin, shiftMax) (past 0.5 m its centre of mass leaves
//       the support polygon) and along the top's normal by U(gapMin, gapMax) from
//       resting (below 0 it sinks into the top, above 0 it floats);
//   IN  a book in an open box (0.4 x 0.3 x 0.2 m, 1 cm plates, sim/synthetic_scenes.h)
//       raised from the box floor by U(raiseMin, raiseMax) (below 0 it sinks into the
//       floor; near the top it leaves the box).
// Labels come from an annotator who judges by the perceptual model with the constants
// `truth`: On ~ Bernoulli(ON), In ~ Bernoulli(IN) of the pair. Every term is computed
// (OnParams::negligible = 0), so the pairs carry all the features a fit needs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "learn/perceptual_model_fit.h"
#include "perception/perception_params.h"

namespace loci {

struct LabelledScenesParams {
  std::uint64_t seed = 1;
  std::size_t pairs = 400;
  PerceptionParams truth;  // the annotator's constants
  double tiltMax = 0.8;    // radians
  double shiftMin = 0.2, shiftMax = 0.65;
  double gapMin = -0.008, gapMax = 0.02;
  double raiseMin = -0.008, raiseMax = 0.2;
};

std::vector<learn::OnLabel> labelledOnPairs(const LabelledScenesParams& p);
std::vector<learn::InLabel> labelledInPairs(const LabelledScenesParams& p);

}  // namespace loci
