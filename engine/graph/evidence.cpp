#include "engine/graph/evidence.h"

#include <cmath>
#include <ostream>
#include <sstream>

#include "engine/base/error.h"

namespace loci {

void Evidence::clamp(VarId v, std::size_t state) { hard_[v] = state; }

void Evidence::likelihood(VarId v, std::vector<double> weights) {
  bool any = false;
  for (double w : weights) {
    LOCI_REQUIRE(std::isfinite(w) && w >= 0.0, "evidence: likelihood entries must be finite and >= 0");
    any = any || w > 0.0;
  }
  LOCI_REQUIRE(any, "evidence: likelihood for variable " + std::to_string(v) + " is all zero");
  auto it = soft_.find(v);
  if (it == soft_.end()) {
    soft_.emplace(v, std::move(weights));
    return;
  }
  LOCI_REQUIRE(it->second.size() == weights.size(), "evidence: likelihoods of one variable differ in size");
  for (std::size_t i = 0; i < weights.size(); ++i) it->second[i] *= weights[i];
}

void Evidence::validate(const FactorGraph& g) const {
  for (auto [v, s] : hard_) {
    LOCI_REQUIRE(v < g.numVariables(), "evidence: no variable " + std::to_string(v));
    LOCI_REQUIRE(s < g.variable(v).card(), "evidence: state " + std::to_string(s) + " out of range for '" +
                                               g.variable(v).name() + "' (" +
                                               std::to_string(g.variable(v).card()) + " states)");
  }
  for (const auto& [v, w] : soft_) {
    LOCI_REQUIRE(v < g.numVariables(), "evidence: no variable " + std::to_string(v));
    LOCI_REQUIRE(w.size() == g.variable(v).card(), "evidence: likelihood for '" + g.variable(v).name() + "' has " +
                                                       std::to_string(w.size()) + " entries, expected " +
                                                       std::to_string(g.variable(v).card()));
  }
}

std::string Evidence::describe(const FactorGraph& g) const {
  std::ostringstream os;
  bool first = true;
  for (auto [v, s] : hard_) {
    os << (first ? "" : ", ");
    first = false;
    if (v < g.numVariables() && s < g.variable(v).card())
      os << g.variable(v).name() << "=" << g.variable(v).states()[s];
    else
      os << v << "=" << s;
  }
  for (const auto& [v, w] : soft_) {
    os << (first ? "" : ", ") << (v < g.numVariables() ? g.variable(v).name() : std::to_string(v)) << "~[";
    first = false;
    for (std::size_t i = 0; i < w.size(); ++i) os << (i ? ", " : "") << w[i];
    os << "]";
  }
  return first ? std::string("no evidence") : os.str();
}

void Evidence::print(std::ostream& os) const {
  os << "Evidence: " << hard_.size() << " clamps, " << soft_.size() << " likelihoods\n";
  for (auto [v, s] : hard_) os << "  x" << v << " = " << s << "\n";
  for (const auto& [v, w] : soft_) {
    os << "  x" << v << " ~";
    for (double x : w) os << " " << x;
    os << "\n";
  }
}

bool Evidence::equals(const Evidence& other, double tol) const {
  if (hard_ != other.hard_ || soft_.size() != other.soft_.size()) return false;
  for (const auto& [v, w] : soft_) {
    auto it = other.soft_.find(v);
    if (it == other.soft_.end() || it->second.size() != w.size()) return false;
    for (std::size_t i = 0; i < w.size(); ++i)
      if (std::abs(w[i] - it->second[i]) > tol) return false;
  }
  return true;
}

std::string zeroProbabilityReason(const FactorGraph& g, const Evidence& e) {
  if (e.empty()) return "the model's hard constraints admit no assignment (Z = 0)";
  return "the evidence " + e.describe(g) + " is inconsistent with the model (Z = 0)";
}

FactorGraph condition(const FactorGraph& g, const Evidence& e) {
  e.validate(g);
  FactorGraph out;
  for (const Variable& v : g.variables()) out.addVariable(v);
  for (const Factor& f : g.factors()) {
    Factor r = f;
    for (VarId v : f.vars()) {
      auto it = e.hard().find(v);
      if (it != e.hard().end()) r = r.reduce(v, it->second);
    }
    out.addFactor(std::move(r));
  }
  for (auto [v, s] : e.hard()) {
    const std::size_t card = g.variable(v).card();
    std::vector<double> delta(card, 0.0);
    delta[s] = 1.0;
    out.addFactor(Factor({v}, {card}, std::move(delta)));
  }
  for (const auto& [v, w] : e.soft()) out.addFactor(Factor({v}, {w.size()}, w));
  return out;
}

}  // namespace loci
