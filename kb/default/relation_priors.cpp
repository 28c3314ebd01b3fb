#include "kb/default/relation_priors.h"

#include <cmath>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

namespace {

bool isProbability(double p) { return std::isfinite(p) && p >= 0.0 && p <= 1.0; }

std::optional<double> lookup(const RelationPriors::Table& t, const std::string& a, const std::string& b) {
  const auto it = t.find({a, b});
  if (it == t.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> landmarksOf(const RelationPriors::Table& t, const std::string& trajector) {
  std::vector<std::string> out;
  for (const auto& [pair, p] : t)
    if (pair.first == trajector) out.push_back(pair.second);
  return out;
}

bool tablesEqual(const RelationPriors::Table& a, const RelationPriors::Table& b, double tol) {
  if (a.size() != b.size()) return false;
  for (const auto& [pair, p] : a) {
    const auto it = b.find(pair);
    if (it == b.end() || std::abs(it->second - p) > tol) return false;
  }
  return true;
}

}  // namespace

RelationPriors::RelationPriors(Table on, Table in, double defaultOn, double defaultIn)
    : on_(std::move(on)), in_(std::move(in)), defaultOn_(defaultOn), defaultIn_(defaultIn) {
  LOCI_REQUIRE(isProbability(defaultOn_) && isProbability(defaultIn_), "RelationPriors: defaults must be in [0, 1]");
  for (const Table* t : {&on_, &in_})
    for (const auto& [pair, p] : *t)
      LOCI_REQUIRE(isProbability(p), "RelationPriors: P(" + pair.first + ", " + pair.second + ") must be in [0, 1]");
}

double RelationPriors::on(const std::string& trajector, const std::string& landmark) const {
  return listedOn(trajector, landmark).value_or(defaultOn_);
}

double RelationPriors::in(const std::string& trajector, const std::string& landmark) const {
  return listedIn(trajector, landmark).value_or(defaultIn_);
}

std::optional<double> RelationPriors::listedOn(const std::string& trajector, const std::string& landmark) const {
  return lookup(on_, trajector, landmark);
}

std::optional<double> RelationPriors::listedIn(const std::string& trajector, const std::string& landmark) const {
  return lookup(in_, trajector, landmark);
}

std::vector<std::string> RelationPriors::onLandmarks(const std::string& trajector) const {
  return landmarksOf(on_, trajector);
}

std::vector<std::string> RelationPriors::inLandmarks(const std::string& trajector) const {
  return landmarksOf(in_, trajector);
}

void RelationPriors::print(std::ostream& os) const {
  os << "relations (default ON " << defaultOn_ << ", IN " << defaultIn_ << "):\n";
  for (const auto& [name, t] : {std::pair{"ON", &on_}, std::pair{"IN", &in_}})
    for (const auto& [pair, p] : *t) os << "  " << pair.first << " " << name << " " << pair.second << ": " << p << "\n";
}

bool RelationPriors::equals(const RelationPriors& other, double tol) const {
  return std::abs(defaultOn_ - other.defaultOn_) <= tol && std::abs(defaultIn_ - other.defaultIn_) <= tol &&
         tablesEqual(on_, other.on_, tol) && tablesEqual(in_, other.in_, tol);
}

}  // namespace loci
