// Draws joint states from a ground model's LWF chain-graph distribution
// (docs/model-language.md), chain component by chain component in topological order,
// each given the states already drawn for its parents:
//   - a single cpt, poisson or function: its child from the table's row for the
//     parents' states (forward sampling);
//   - a component whose joint states (its own variables) number at most exactStates:
//     exactly, from the product of its factors reduced by the parents' states;
//   - a larger component: Gibbs (engine/approx/gibbs_sampler.h), one persistent chain
//     per component with its parents clamped to their drawn states: burnIn sweeps
//     before its first draw, thinning sweeps between draws.
// Evidence factors are observations, not part of the model, and are left out. A
// component drawn by Gibbs may not hold auxiliary variables (InvalidArgument): their
// hard equivalences tie them to the others, which single-site moves cannot follow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "dsl/ground/ground_model.h"
#include "engine/approx/gibbs_sampler.h"
#include "engine/base/seeded_random.h"

namespace loci::learn {

struct ModelSamplerParams {
  std::uint64_t seed = 1;
  std::size_t exactStates = std::size_t{1} << 16;
  GibbsSamplerParams gibbs;  // burn-in, thinning, scan; the seed is derived from `seed` per component
};

class ModelSampler {
 public:
  using Params = ModelSamplerParams;

  // The model must outlive the sampler.
  explicit ModelSampler(const dsl::GroundModel& model, Params p = {});
  ~ModelSampler();
  ModelSampler(const ModelSampler&) = delete;
  ModelSampler& operator=(const ModelSampler&) = delete;

  // One joint state, per VarId (auxiliary variables included). InconsistentEvidence
  // when a component has probability zero given its parents' states.
  std::vector<std::size_t> draw();

  // How many components each way draws (forward, exact, Gibbs).
  std::size_t forwardComponents() const;
  std::size_t exactComponents() const;
  std::size_t gibbsComponents() const;

 private:
  struct Component;

  void drawExact(const Component& c, std::vector<std::size_t>& x);
  void drawGibbs(Component& c, std::vector<std::size_t>& x);

  const dsl::GroundModel& model_;
  Params params_;
  SeededRandom rng_;
  std::vector<Component> components_;
};

}  // namespace loci::learn
