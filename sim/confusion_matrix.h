// A property classifier's confusion matrix: rows[t][o] = P(observed value o | true value t).
// Used by the exploration simulator to draw observations, and to turn an observed value
// into the classifier output the map receives.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace loci {

class ConfusionMatrix {
 public:
  ConfusionMatrix() = default;
  // Rows must be square, with entries in [0, 1] summing to 1 (tolerance 1e-6).
  ConfusionMatrix(std::string property, std::vector<std::string> values, std::vector<std::vector<double>> rows);

  const std::string& property() const { return property_; }
  const std::vector<std::string>& values() const { return values_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  double p(std::size_t observed, std::size_t truth) const { return rows_.at(truth).at(observed); }
  // P(o | t) over t: the likelihood of the true value given observation o, normalised.
  std::vector<double> likelihoodOf(std::size_t observed) const;
  // P(t = o | o) under a uniform prior over t: the confidence of reporting label o.
  double confidenceOf(std::size_t observed) const;
  // The mean of the diagonal: the classification rate averaged over classes, as the
  // reference reports it (Table II).
  double meanAccuracy() const;

  void print(std::ostream& os) const;
  bool equals(const ConfusionMatrix& other, double tol = 1e-9) const;

 private:
  std::string property_;
  std::vector<std::string> values_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace loci
