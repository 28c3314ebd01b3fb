#include "kb/default/property_model.h"

#include <cmath>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

PropertyModel::PropertyModel(std::string name, std::vector<std::string> values,
                             std::vector<std::vector<double>> rows)
    : name_(std::move(name)), values_(std::move(values)), rows_(std::move(rows)) {
  LOCI_REQUIRE(!values_.empty(), "property '" + name_ + "' has no values");
  for (const auto& r : rows_) {
    LOCI_REQUIRE(r.size() == values_.size(), "property '" + name_ + "': row of wrong length");
    double s = 0;
    for (double x : r) {
      LOCI_REQUIRE(std::isfinite(x) && x >= 0, "property '" + name_ + "': bad probability");
      s += x;
    }
    LOCI_REQUIRE(std::abs(s - 1.0) < 1e-6, "property '" + name_ + "': row does not sum to 1");
  }
}

std::optional<std::size_t> PropertyModel::valueIndex(const std::string& value) const {
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (values_[i] == value) return i;
  return std::nullopt;
}

std::size_t PropertyModel::valueIndexOrThrow(const std::string& value) const {
  const auto i = valueIndex(value);
  if (!i) throw InvalidArgument("property '" + name_ + "' has no value '" + value + "'");
  return *i;
}

const std::vector<double>& PropertyModel::given(std::size_t category) const {
  LOCI_REQUIRE(category < rows_.size(), "property '" + name_ + "': category index out of range");
  return rows_[category];
}

void PropertyModel::print(std::ostream& os, const std::vector<std::string>& categories) const {
  os << "property " << name_ << " {";
  for (std::size_t i = 0; i < values_.size(); ++i) os << (i ? ", " : "") << values_[i];
  os << "}\n";
  for (std::size_t c = 0; c < rows_.size(); ++c) {
    os << "  " << (c < categories.size() ? categories[c] : std::to_string(c)) << ":";
    for (double x : rows_[c]) os << " " << x;
    os << "\n";
  }
}

bool PropertyModel::equals(const PropertyModel& other, double tol) const {
  if (name_ != other.name_ || values_ != other.values_ || rows_.size() != other.rows_.size()) return false;
  for (std::size_t c = 0; c < rows_.size(); ++c)
    for (std::size_t v = 0; v < values_.size(); ++v)
      if (std::abs(rows_[c][v] - other.rows_[c][v]) > tol) return false;
  return true;
}

}  // namespace loci
