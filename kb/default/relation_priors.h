// Class-pair priors of the spatial relations object search uses (docs/knowledge-base.md,
// "relations"): P(trajector ON landmark class) and P(trajector IN landmark class), the
// probability that an object of the trajector class, in a room that also holds an object
// of the landmark class, is directly ON (supported by) or IN (contained in) one of them.
// Pairs the knowledge does not list take the default of their relation (0 when none is
// given). The values are independent: a book may be IN a box that is ON a table, and
// one class pair may list both relations.
#pragma once

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace loci {

class RelationPriors {
 public:
  using Table = std::map<std::pair<std::string, std::string>, double>;  // (trajector, landmark) -> p

  RelationPriors() = default;
  // Throws InvalidArgument unless every value and default is in [0, 1].
  RelationPriors(Table on, Table in, double defaultOn = 0.0, double defaultIn = 0.0);

  double on(const std::string& trajector, const std::string& landmark) const;
  double in(const std::string& trajector, const std::string& landmark) const;
  // The value the knowledge lists for the pair, if any (no default).
  std::optional<double> listedOn(const std::string& trajector, const std::string& landmark) const;
  std::optional<double> listedIn(const std::string& trajector, const std::string& landmark) const;
  double defaultOn() const { return defaultOn_; }
  double defaultIn() const { return defaultIn_; }
  const Table& onTable() const { return on_; }
  const Table& inTable() const { return in_; }
  // The landmark classes listed for a trajector class, in name order.
  std::vector<std::string> onLandmarks(const std::string& trajector) const;
  std::vector<std::string> inLandmarks(const std::string& trajector) const;
  bool empty() const { return on_.empty() && in_.empty(); }

  void print(std::ostream& os) const;
  bool equals(const RelationPriors& other, double tol = 1e-9) const;

 private:
  Table on_;
  Table in_;
  double defaultOn_ = 0.0;
  double defaultIn_ = 0.0;
};

}  // namespace loci
