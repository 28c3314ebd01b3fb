#include "sim/confusion_matrix.h"

#include <cmath>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

ConfusionMatrix::ConfusionMatrix(std::string property, std::vector<std::string> values,
                                 std::vector<std::vector<double>> rows)
    : property_(std::move(property)), values_(std::move(values)), rows_(std::move(rows)) {
  const std::string what = "confusion matrix of '" + property_ + "'";
  LOCI_REQUIRE(!values_.empty() && rows_.size() == values_.size(), what + ": one row per value needed");
  for (const auto& r : rows_) {
    LOCI_REQUIRE(r.size() == values_.size(), what + ": rows must be square");
    double s = 0;
    for (double x : r) {
      LOCI_REQUIRE(std::isfinite(x) && x >= 0 && x <= 1, what + ": entries must be in [0, 1]");
      s += x;
    }
    LOCI_REQUIRE(std::abs(s - 1) <= 1e-6, what + ": a row does not sum to 1");
  }
}

std::vector<double> ConfusionMatrix::likelihoodOf(std::size_t observed) const {
  LOCI_REQUIRE(observed < values_.size(), "observed value out of range");
  std::vector<double> l(values_.size());
  double s = 0;
  for (std::size_t t = 0; t < values_.size(); ++t) s += (l[t] = rows_[t][observed]);
  LOCI_REQUIRE(s > 0, "value '" + values_[observed] + "' is never observed");
  for (double& x : l) x /= s;
  return l;
}

double ConfusionMatrix::confidenceOf(std::size_t observed) const { return likelihoodOf(observed)[observed]; }

double ConfusionMatrix::meanAccuracy() const {
  double s = 0;
  for (std::size_t i = 0; i < values_.size(); ++i) s += rows_[i][i];
  return s / static_cast<double>(values_.size());
}

void ConfusionMatrix::print(std::ostream& os) const {
  os << "confusion " << property_ << " (rows: true value, columns: observed)\n";
  for (std::size_t t = 0; t < values_.size(); ++t) {
    os << "  " << values_[t] << ":";
    for (double x : rows_[t]) os << " " << x;
    os << "\n";
  }
}

bool ConfusionMatrix::equals(const ConfusionMatrix& other, double tol) const {
  if (property_ != other.property_ || values_ != other.values_) return false;
  for (std::size_t t = 0; t < rows_.size(); ++t)
    for (std::size_t o = 0; o < rows_.size(); ++o)
      if (std::abs(rows_[t][o] - other.rows_[t][o]) > tol) return false;
  return true;
}

}  // namespace loci
