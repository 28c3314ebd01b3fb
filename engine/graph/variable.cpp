#include "engine/graph/variable.h"

#include <ostream>
#include <unordered_set>

#include "engine/base/error.h"

namespace loci {

Variable::Variable(std::string name, std::vector<std::string> states)
    : name_(std::move(name)), states_(std::move(states)) {
  LOCI_REQUIRE(!name_.empty(), "variable name is empty");
  LOCI_REQUIRE(!states_.empty(), "variable '" + name_ + "' has no states");
  std::unordered_set<std::string> seen;
  for (const auto& s : states_)
    LOCI_REQUIRE(seen.insert(s).second, "variable '" + name_ + "' repeats state '" + s + "'");
}

Variable::Variable(std::string name, std::size_t card) : name_(std::move(name)) {
  LOCI_REQUIRE(!name_.empty(), "variable name is empty");
  LOCI_REQUIRE(card > 0, "variable '" + name_ + "' has no states");
  states_.reserve(card);
  for (std::size_t i = 0; i < card; ++i) states_.push_back(std::to_string(i));
}

std::optional<std::size_t> Variable::stateIndex(const std::string& state) const {
  for (std::size_t i = 0; i < states_.size(); ++i)
    if (states_[i] == state) return i;
  return std::nullopt;
}

void Variable::print(std::ostream& os) const {
  os << name_ << " {";
  for (std::size_t i = 0; i < states_.size(); ++i) os << (i ? ", " : "") << states_[i];
  os << "}";
}

bool Variable::equals(const Variable& other) const {
  return name_ == other.name_ && states_ == other.states_;
}

std::ostream& operator<<(std::ostream& os, const Variable& v) {
  v.print(os);
  return os;
}

}  // namespace loci
