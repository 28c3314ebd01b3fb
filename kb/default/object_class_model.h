// The number of objects of one class in a room, given the room's category: Poisson with
// rate lambda_c per category c,
//   p(n | c) = lambda_c^n exp(-lambda_c) / n!.
// The knowledge gives either P(at least one object) = p, from which, as in the reference,
// lambda is matched to p(n = 0) = 1 - p:  lambda = -ln(1 - p);  or an explicit expected
// count lambda (the reference sets two computers for a double office).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace loci {

struct ExpectedCount {
  enum class Source { PresenceProbability, ExplicitCount };
  double lambda = 0;
  Source source = Source::PresenceProbability;
  double given = 0;  // the number written: p for PresenceProbability, lambda otherwise

  static ExpectedCount fromPresence(double p);  // p in [0, 1)
  static ExpectedCount explicitCount(double lambda);  // lambda >= 0, finite
};

class ObjectClassModel {
 public:
  ObjectClassModel() = default;
  ObjectClassModel(std::string name, std::vector<ExpectedCount> perCategory,
                   std::optional<double> searchCost = std::nullopt);

  const std::string& name() const { return name_; }
  const ExpectedCount& expected(std::size_t category) const;
  double lambda(std::size_t category) const { return expected(category).lambda; }
  // P(n >= 1 | category) = 1 - exp(-lambda).
  double presence(std::size_t category) const;
  // Poisson p(n | category), computed in the log domain.
  double pmf(std::size_t n, std::size_t category) const;
  // p(n | category) for n = 0..maxCount-1, and P(n >= maxCount) in the last entry, so a
  // count variable with maxCount+1 states carries the whole mass.
  std::vector<double> countDistribution(std::size_t category, std::size_t maxCount) const;
  std::optional<double> searchCost() const { return searchCost_; }
  std::size_t numCategories() const { return perCategory_.size(); }

  void print(std::ostream& os, const std::vector<std::string>& categories = {}) const;
  bool equals(const ObjectClassModel& other, double tol = 1e-9) const;

 private:
  std::string name_;
  std::vector<ExpectedCount> perCategory_;
  std::optional<double> searchCost_;
};

// Poisson pmf by itself (log domain; lambda = 0 gives the point mass at 0).
double poissonPmf(std::size_t n, double lambda);

}  // namespace loci
