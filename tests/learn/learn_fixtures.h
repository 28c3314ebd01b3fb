// Small learnable models for the learning tests: every parameter role (potential
// entries, cpt rows, a poisson rate, a formula weight and a formula probability), a
// chain component with parents (so a normaliser depends on the values), random values
// for them, and records drawn from the model.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "dsl/ground/grounder.h"
#include "dsl/ground/instances.h"
#include "dsl/semantic/parameter_set.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "learn/learning_data.h"
#include "learn/model_sampler.h"

namespace loci::testing {

// x(t): a 3-state category of each instance, pairwise potentials phi over linked
// instances (one undirected component); y(t) | x(t) a cpt; n(t) | x(t) a poisson over
// 0..3; z(t) | x(t) a conditional potential joined to y(t) by two formulas, so that
// {y(t), z(t)} is a component with parent x(t) and a normaliser 1/Z(x(t)).
inline const char* kLearnModel = R"(
domain C = {a, b, c};
domain N = 0..3;
type T;
relation link(T, T);
var x(t: T): C;
var y(t: T): bool;
var z(t: T): bool;
var n(t: T): N;
potential phi: x(s), x(t) for s: T, t: T where link(s, t) { default: param("phi/{$1}/{$2}", 1.0) }
cpt py: y(t) | x(t) for t: T { default: [param("py/{$2}/0"), param("py/{$2}/1")] }
poisson pn: n(t) | x(t) for t: T { default: param("lambda/{$2}") }
potential qz: z(t) | x(t) for t: T { default: param("q/{$1}/{$2}") }
formula wz weight param("w"): forall t: T. y(t) -> z(t);
formula pz prob param("p"): forall t: T. y(t) & z(t);
)";

inline dsl::Model learnModel(const std::string& text = kLearnModel) {
  return dsl::checkModel(dsl::parseModel(text, "learn.loci"));
}

// Instances t0 .. t{n-1}, linked in a chain t0 - t1 - ... (and t{n-1} - t0 when ring).
inline dsl::Instances learnInstances(std::size_t n, bool ring = false) {
  dsl::Instances in;
  for (std::size_t i = 0; i < n; ++i) in.addInstance("T", "t" + std::to_string(i));
  for (std::size_t i = 0; i + 1 < n; ++i) in.addRelation("link", {"t" + std::to_string(i), "t" + std::to_string(i + 1)});
  if (ring && n > 2) in.addRelation("link", {"t" + std::to_string(n - 1), "t0"});
  return in;
}

// Random values for every parameter of kLearnModel (cpt rows sum to 1).
inline dsl::ParameterSet learnParameters(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(0.3, 3.0), prob(0.15, 0.85), w(-1.5, 1.5), lambda(0.3, 2.5);
  dsl::ParameterSet ps;
  const std::vector<std::string> c{"a", "b", "c"}, b{"false", "true"};
  for (const auto& s : c)
    for (const auto& t : c) ps.set("phi/" + s + "/" + t, pos(rng));
  for (const auto& s : c) {
    const double p1 = prob(rng);
    ps.set("py/" + s + "/0", 1.0 - p1);
    ps.set("py/" + s + "/1", p1);
    ps.set("lambda/" + s, lambda(rng));
    for (const auto& z : b) ps.set("q/" + z + "/" + s, pos(rng));
  }
  ps.set("w", w(rng));
  ps.set("p", prob(rng));
  return ps;
}

// `n` records drawn from the grounded model, hiding the variables named in `hide`
// (exact names) and, with probability hideShare, any other model variable.
inline learn::LearningData drawRecords(const dsl::GroundModel& g, std::size_t n, std::uint64_t seed,
                                       double hideShare = 0.0, const std::vector<std::string>& hide = {}) {
  learn::ModelSamplerParams sp;
  sp.seed = seed;
  sp.gibbs.burnIn = 200;
  sp.gibbs.thinning = 5;
  learn::ModelSampler sampler(g, sp);
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution hidden(hideShare);
  learn::LearningData data;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = sampler.draw();
    learn::DataRecord r;
    for (VarId v = 0; v < x.size(); ++v) {
      const std::string& name = g.graph.variable(v).name();
      if (g.auxiliary[v] || hidden(rng)) continue;
      if (std::find(hide.begin(), hide.end(), name) != hide.end()) continue;
      r.assignment[name] = g.graph.variable(v).states()[x[v]];
    }
    data.add(std::move(r));
  }
  return data;
}

}  // namespace loci::testing
