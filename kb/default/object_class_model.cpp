#include "kb/default/object_class_model.h"

#include <cmath>
#include <limits>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

ExpectedCount ExpectedCount::fromPresence(double p) {
  LOCI_REQUIRE(std::isfinite(p) && p >= 0 && p < 1, "presence probability must be in [0, 1)");
  ExpectedCount e;
  e.lambda = -std::log1p(-p);
  e.source = Source::PresenceProbability;
  e.given = p;
  return e;
}

ExpectedCount ExpectedCount::explicitCount(double lambda) {
  LOCI_REQUIRE(std::isfinite(lambda) && lambda >= 0, "expected count must be finite and >= 0");
  ExpectedCount e;
  e.lambda = lambda;
  e.source = Source::ExplicitCount;
  e.given = lambda;
  return e;
}

double poissonPmf(std::size_t n, double lambda) {
  LOCI_REQUIRE(std::isfinite(lambda) && lambda >= 0, "Poisson rate must be finite and >= 0");
  if (lambda == 0) return n == 0 ? 1.0 : 0.0;
  const double k = static_cast<double>(n);
  return std::exp(k * std::log(lambda) - lambda - std::lgamma(k + 1));
}

ObjectClassModel::ObjectClassModel(std::string name, std::vector<ExpectedCount> perCategory,
                                   std::optional<double> searchCost)
    : name_(std::move(name)), perCategory_(std::move(perCategory)), searchCost_(searchCost) {
  LOCI_REQUIRE(!name_.empty(), "object class name is empty");
  for (const auto& e : perCategory_)
    LOCI_REQUIRE(std::isfinite(e.lambda) && e.lambda >= 0, "object class '" + name_ + "': bad rate");
}

const ExpectedCount& ObjectClassModel::expected(std::size_t category) const {
  LOCI_REQUIRE(category < perCategory_.size(), "object class '" + name_ + "': category index out of range");
  return perCategory_[category];
}

double ObjectClassModel::presence(std::size_t category) const {
  return -std::expm1(-lambda(category));
}

double ObjectClassModel::pmf(std::size_t n, std::size_t category) const {
  return poissonPmf(n, lambda(category));
}

std::vector<double> ObjectClassModel::countDistribution(std::size_t category, std::size_t maxCount) const {
  std::vector<double> d(maxCount + 1, 0.0);
  double below = 0;
  for (std::size_t n = 0; n < maxCount; ++n) {
    d[n] = pmf(n, category);
    below += d[n];
  }
  d[maxCount] = std::max(0.0, 1.0 - below);
  return d;
}

void ObjectClassModel::print(std::ostream& os, const std::vector<std::string>& categories) const {
  os << "object class " << name_;
  if (searchCost_) os << " (search cost " << *searchCost_ << ")";
  os << "\n";
  for (std::size_t c = 0; c < perCategory_.size(); ++c) {
    const auto& e = perCategory_[c];
    os << "  " << (c < categories.size() ? categories[c] : std::to_string(c)) << ": lambda " << e.lambda
       << (e.source == ExpectedCount::Source::ExplicitCount ? " (explicit)" : " (from P(n>0) = ")
       << (e.source == ExpectedCount::Source::ExplicitCount ? "" : std::to_string(e.given) + ")") << "\n";
  }
}

bool ObjectClassModel::equals(const ObjectClassModel& other, double tol) const {
  if (name_ != other.name_ || perCategory_.size() != other.perCategory_.size()) return false;
  if (searchCost_.has_value() != other.searchCost_.has_value()) return false;
  if (searchCost_ && std::abs(*searchCost_ - *other.searchCost_) > tol) return false;
  for (std::size_t c = 0; c < perCategory_.size(); ++c) {
    if (perCategory_[c].source != other.perCategory_[c].source) return false;
    if (std::abs(perCategory_[c].lambda - other.perCategory_[c].lambda) > tol) return false;
  }
  return true;
}

}  // namespace loci
