// p(value | category) of one room property (shape, size, appearance, ...): one row per
// room category, each a distribution over the property's values.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace loci {

class PropertyModel {
 public:
  PropertyModel() = default;
  // rows[c][v] = p(value v | category c); every row must have values.size() entries
  // summing to 1 (InvalidArgument otherwise; the reader checks first, with paths).
  PropertyModel(std::string name, std::vector<std::string> values, std::vector<std::vector<double>> rows);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& values() const { return values_; }
  std::size_t numValues() const { return values_.size(); }
  std::optional<std::size_t> valueIndex(const std::string& value) const;
  // Throws InvalidArgument for an unknown value.
  std::size_t valueIndexOrThrow(const std::string& value) const;
  const std::vector<double>& given(std::size_t category) const;
  double p(std::size_t value, std::size_t category) const { return given(category).at(value); }
  const std::vector<std::vector<double>>& rows() const { return rows_; }

  void print(std::ostream& os, const std::vector<std::string>& categories = {}) const;
  bool equals(const PropertyModel& other, double tol = 1e-9) const;

 private:
  std::string name_;
  std::vector<std::string> values_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace loci
