// The space the optimiser works in: free coordinates u, box-bounded, mapped to the
// model's parameter values so that every value stays in its range whatever u is.
//   potential entry v >= 0    v = e^u                       (log-potential)
//   poisson rate lambda > 0   lambda = e^u                  (log-rate)
//   formula weight w          w = u
//   formula probability p     p = 1 / (1 + e^-u)            (logit)
//   cpt row                   v_s = m e^{u_s} / sum_t e^{u_t} over the row's learned
//                             entries (softmax), m the row's mass left by its literal
//                             and fixed entries; so every row sums to 1
// Each path is one learned value; ties (LearnerParams::symmetric) make P/A/B and P/B/A
// one value, and fixed values (LearnerParams::fixed) keep their given number. A cpt row
// with one learned entry left has it determined (m). Rows reading the same values are
// one softmax group; a value in two different groups, or read in two roles, is a
// LearningError naming the model line.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dsl/ground/parameter_uses.h"
#include "learn/training_set.h"

namespace loci::learn {

struct ParameterisationParams {
  double logBound = 20.0;     // |u| for log-values, logits and softmax coordinates
  double weightBound = 50.0;  // |w| for formula weights
  double logRateTop = 6.5;    // log lambda <= this (lambda <= 665: Poisson(0; lambda) stays above 1e-289)
  std::vector<std::string> fixed;      // paths kept at their given values
  std::vector<std::string> symmetric;  // prefixes P: P/A/B and P/B/A are one value
};

// What became of a learned value.
enum class ValueStatus { Learned, Fixed, Determined };
std::string toString(ValueStatus s);

struct LearnedValueInfo {
  dsl::ParamRole role = dsl::ParamRole::Potential;
  std::vector<std::size_t> paths;  // TrainingSet path indices
  ValueStatus status = ValueStatus::Learned;
};

class Parameterisation {
 public:
  using Params = ParameterisationParams;

  Parameterisation(const TrainingSet& set, Params p = {});

  std::size_t numCoordinates() const { return coords_.size(); }
  std::size_t numValues() const { return values_.size(); }
  const std::vector<LearnedValueInfo>& values() const { return values_; }
  // The learned value a path belongs to.
  std::size_t valueOf(std::size_t path) const { return valueOfPath_[path]; }

  const std::vector<double>& initial() const { return u0_; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }

  // The learned values at u, and the same per path.
  std::vector<double> values(const std::vector<double>& u) const;
  std::vector<double> pathValues(const std::vector<double>& u) const;
  // d value / d u (values x coordinates).
  Eigen::MatrixXd jacobian(const std::vector<double>& u) const;
  // The gradient over u of a function whose gradient over the path values is
  // `pathGradient`: J^T times the gradient summed over each value's paths.
  std::vector<double> chain(const std::vector<double>& u, const std::vector<double>& pathGradient) const;
  // Whether coordinate k lies on its bound (within a small share of the box).
  bool atBound(const std::vector<double>& u, std::size_t k) const;
  // The coordinates that move value v (empty for fixed and determined values).
  const std::vector<std::size_t>& coordinatesOf(std::size_t v) const { return coordsOf_[v]; }

 private:
  struct Coordinate {
    std::size_t value;
    std::optional<std::size_t> group;  // softmax group (cpt rows)
  };
  struct Group {  // a softmax group: the learned values of some cpt rows
    std::vector<std::size_t> members;  // learned values, fixed ones included
    std::vector<std::size_t> free;     // the coordinates of the learned ones
    double mass = 1.0;                 // 1 - literal entries - fixed members
  };

  [[noreturn]] void fail(const TrainingSet& set, std::size_t path, const std::string& msg) const;
  void findValues(const TrainingSet& set);
  void findGroups(const TrainingSet& set);
  void makeCoordinates(const TrainingSet& set);

  Params params_;
  std::vector<LearnedValueInfo> values_;
  std::vector<std::size_t> valueOfPath_;
  std::vector<double> given_;  // per value: its number at grounding
  std::vector<std::optional<std::size_t>> groupOf_;  // per value
  std::vector<Group> groups_;
  std::vector<Coordinate> coords_;
  std::vector<std::vector<std::size_t>> coordsOf_;  // per value
  std::vector<double> u0_, lower_, upper_;
};

}  // namespace loci::learn
