// The objectives of learning over a TrainingSet as functions of the parameter values
// v (one per path), with gradients from the engine's factor marginals. With f_a the
// model's factors (normalisers included), C_ga the counts of the complete records of
// group g over factor a's table, N_g its number of records, q_ra the marginal of
// factor a given record r's observed states and q_ga the model's own:
//   marginal log-likelihood (ML; complete and incomplete records alike)
//     L = sum_g [ sum_a sum_x C_ga(x) log f_a(x) + sum_{r incomplete} log Z_r - N_g log Z_g ]
//     dL/dv = sum_g sum_a sum_x W_ga(x) d log f_a(x) / dv,
//     W_ga = C_ga + sum_{r incomplete} q_ra - N_g q_ga   (clamped minus unclamped)
//   expected complete-data log-likelihood (EM's M-step), for expected counts E fixed
//     by an E-step (E_ga = sum_{r incomplete} q_ra at the E-step's values):
//     Q = sum_g [ sum_a sum_x (C_ga + E_ga)(x) log f_a(x) - N_g log Z_g ],
//     W_ga = C_ga + E_ga - N_g q_ga
//   pseudo-log-likelihood (complete records only)
//     PL = sum_r sum_i log p(x_ri | x_r,-i),
//     W_ga(x) += [x = x_r] - p(x_i = s | x_r,-i) [x = x_r with x_i = s]   for each i in a
// A normaliser 1/Z(x_pa) of a chain component depends on v through its component's
// factors: d log N(x_pa)/dv = -E[ sum_{a in tau} d log f_a / dv | x_pa ], so the
// normaliser's weights W_N are passed down as W_a -= sum (W_N p(x_tau | x_pa)) onto
// each factor of the component before d log f_a / dv is taken
// (dsl/ground/parameter_uses.h). Everything is summed in the log domain.
//
// Inference: the junction tree (engine/inference.h), or loopy BP where the junction
// tree refuses a graph (ModelTooLarge) and Params::loopyFallback is set; each record
// runs on the graph reduced by its clamps (engine/graph/clamped_graph.h).
//
// Construction checks the records against the model at the given values: a complete
// record of probability zero, or an incomplete one whose observed states have
// probability zero, is a DataError naming /records/i. A record that leaves out only
// auxiliary variables has them completed (they are functions of the others). A record
// whose hidden variables all lie in barren parts (chain components that are a single
// cpt, poisson or function, hidden with all their descendants) counts as complete on
// the other factors: summing a barren part out gives 1 (Group::barrenFactors).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/inference.h"
#include "learn/training_set.h"

namespace loci::learn {

struct LikelihoodParams {
  InferOptions inference;     // method JunctionTree by default
  bool loopyFallback = true;  // LoopyBP where the junction tree refuses a graph
  std::size_t maxComponentStates = std::size_t{1} << 22;  // recomputing normalisers (as the grounder)
};

// Per group, per factor: a table of weights or counts (empty for factors that do not
// matter to the gradient).
using FactorTables = std::vector<std::vector<std::vector<double>>>;

class Likelihood {
 public:
  using Params = LikelihoodParams;

  // `values` per path of the set (the initial values); the set must outlive this.
  Likelihood(TrainingSet& set, const std::vector<double>& values, Params p = {});
  ~Likelihood();
  Likelihood(const Likelihood&) = delete;
  Likelihood& operator=(const Likelihood&) = delete;

  // Rewrites every group's tables (and normalisers) for new values.
  void setValues(const std::vector<double>& values);

  // The objectives at the current values; `gradient` (when given) receives d/dv per path.
  double logLikelihood(std::vector<double>* gradient);
  double expectedLogLikelihood(const FactorTables& expected, std::vector<double>* gradient);
  double pseudoLogLikelihood(std::vector<double>* gradient);
  // E-step: the expected counts of the incomplete records; `logLikelihood` receives L.
  FactorTables expectedCounts(double* logLikelihood);
  // d log p(x_ri | x_r,-i) summed over i, per complete record (rows in record order
  // through the groups): the pseudo-likelihood's per-record gradients.
  std::vector<std::vector<double>> pseudoRecordGradients();

  // Per path: whether it is read only as potential entries that no record observes (no
  // complete record's counts touch them, and its groups hold no incomplete record).
  // The likelihood only falls as such a value grows: its maximum is at 0.
  std::vector<bool> unobservedPotentials() const;

  std::size_t numRecords() const;
  std::size_t numIncomplete() const;
  // Inference runs so far that used loopy BP, and those of them that did not converge.
  std::size_t loopyRuns() const { return loopyRuns_; }
  std::size_t unconvergedRuns() const { return unconverged_; }

 private:
  struct Group;

  void prepare(Group& s);
  // log Z of the group's graph clamped to `states` (nullptr: unclamped), adding
  // coef * the factor marginals into `weights` (when given; wanted factors only).
  double posterior(Group& s, const std::vector<std::size_t>* states, double coef, std::vector<std::vector<double>>* weights);
  InferenceResult infer(const FactorGraph& g);
  // sum over a complete record's factors of log f_a(x_a), and counts += 1 at its
  // entries; factors marked in `skip` (may be empty: none) are left out.
  double completeScore(const Group& s, const std::vector<std::size_t>& x, const std::vector<bool>& skip,
                       std::vector<std::vector<double>>* counts) const;
  // log p(x_i | x_-i) summed over i, weights as above.
  double pseudoRecord(const Group& s, const std::vector<std::size_t>& x, std::vector<std::vector<double>>* weights) const;
  std::vector<std::vector<double>> zeroWeights(const Group& s) const;
  // gradient[path] += d/dv of sum_a sum_x weights_a(x) log f_a(x).
  void backpropagate(const Group& s, std::vector<std::vector<double>>& weights, std::vector<double>& gradient) const;
  double evaluate(const FactorTables* expected, std::vector<double>* gradient);

  TrainingSet& set_;
  Params params_;
  std::vector<double> values_;  // per path
  std::vector<Group> groups_;
  std::size_t loopyRuns_ = 0;
  std::size_t unconverged_ = 0;
};

}  // namespace loci::learn
