// A discrete random variable: a name and named states.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace loci {

using VarId = std::uint32_t;

class Variable {
 public:
  Variable(std::string name, std::vector<std::string> states);
  // States named "0", "1", ..., card-1.
  Variable(std::string name, std::size_t card);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& states() const { return states_; }
  std::size_t card() const { return states_.size(); }
  std::optional<std::size_t> stateIndex(const std::string& state) const;

  void print(std::ostream& os) const;
  bool equals(const Variable& other) const;

 private:
  std::string name_;
  std::vector<std::string> states_;
};

std::ostream& operator<<(std::ostream& os, const Variable& v);

}  // namespace loci
