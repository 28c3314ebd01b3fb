#include "dsl/ground/parameter_uses.h"

#include <boost/math/special_functions/gamma.hpp>

#include <cmath>

#include "engine/base/error.h"

namespace loci::dsl {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

double logPoissonPmf(double lambda, std::size_t k) {
  if (lambda == 0.0) return k == 0 ? 0.0 : kNegInf;
  const double kd = static_cast<double>(k);
  return -lambda + kd * std::log(lambda) - std::lgamma(kd + 1.0);
}

// log P(n >= last), n ~ Poisson(lambda): the regularised lower incomplete gamma
// P(last, lambda); near 1 through its complement, and by the series' leading term
// where it underflows.
double logPoissonTail(double lambda, std::size_t last) {
  if (last == 0) return 0.0;
  if (lambda == 0.0) return kNegInf;
  const double a = static_cast<double>(last);
  const double q = boost::math::gamma_q(a, lambda);
  if (q < 0.5) return std::log1p(-q);
  const double p = boost::math::gamma_p(a, lambda);
  if (p > 1e-300) return std::log(p);
  return logPoissonPmf(lambda, last) + std::log1p(lambda / (a + 1.0));
}

}  // namespace

std::string toString(ParamRole r) {
  switch (r) {
    case ParamRole::Potential: return "potential entry";
    case ParamRole::CptEntry: return "cpt entry";
    case ParamRole::PoissonRate: return "poisson rate";
    case ParamRole::LogWeight: return "formula weight";
    case ParamRole::Probability: return "formula probability";
  }
  return "?";
}

std::size_t ParameterUses::value(const std::string& path, double initial, const SourcePos& pos) {
  const auto [it, added] = index_.emplace(path, paths_.size());
  if (added) {
    paths_.push_back(path);
    initial_.push_back(initial);
    pos_.push_back(pos);
  }
  return it->second;
}

std::optional<std::size_t> ParameterUses::find(const std::string& path) const {
  const auto it = index_.find(path);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

void ParameterUses::fillLog(const ParamUse& use, std::span<const double> values, std::span<double> logTable) {
  const auto logOf = [](double x) { return x > 0.0 ? std::log(x) : kNegInf; };
  switch (use.role) {
    case ParamRole::Potential: logTable[use.entries[0]] = logOf(values[use.values[0]]); return;
    case ParamRole::CptEntry:
      for (std::size_t i = 0; i < use.entries.size(); ++i)
        if (use.values[i] != ParamUse::kLiteral) logTable[use.entries[i]] = logOf(values[use.values[i]]);
      return;
    case ParamRole::PoissonRate: {
      const auto row = truncatedPoissonLogRow(values[use.values[0]], use.entries.size() - 1);
      for (std::size_t k = 0; k < row.size(); ++k) logTable[use.entries[k]] = row[k];
      return;
    }
    case ParamRole::LogWeight:
    case ParamRole::Probability: {
      const double v = values[use.values[0]];
      const bool weight = use.role == ParamRole::LogWeight;
      for (double& x : logTable) x = weight ? 0.0 : std::log1p(-v);
      for (std::size_t e : use.entries) logTable[e] = weight ? v : logOf(v);
      return;
    }
  }
}

void ParameterUses::accumulate(const ParamUse& use, std::span<const double> values, std::span<const double> weights,
                               std::span<double> gradient) {
  switch (use.role) {
    case ParamRole::Potential: gradient[use.values[0]] += weights[use.entries[0]] / values[use.values[0]]; return;
    case ParamRole::CptEntry:
      for (std::size_t i = 0; i < use.entries.size(); ++i)
        if (use.values[i] != ParamUse::kLiteral) gradient[use.values[i]] += weights[use.entries[i]] / values[use.values[i]];
      return;
    case ParamRole::PoissonRate: {
      const auto d = truncatedPoissonLogRowDerivative(values[use.values[0]], use.entries.size() - 1);
      double g = 0.0;
      for (std::size_t k = 0; k < d.size(); ++k) g += weights[use.entries[k]] * d[k];
      gradient[use.values[0]] += g;
      return;
    }
    case ParamRole::LogWeight:
    case ParamRole::Probability: {
      double holds = 0.0;
      for (std::size_t e : use.entries) holds += weights[e];
      if (use.role == ParamRole::LogWeight) {
        gradient[use.values[0]] += holds;
        return;
      }
      double all = 0.0;
      for (double w : weights) all += w;
      const double v = values[use.values[0]];
      gradient[use.values[0]] += holds / v - (all - holds) / (1.0 - v);
      return;
    }
  }
}

std::vector<double> truncatedPoissonLogRow(double lambda, std::size_t last) {
  LOCI_REQUIRE(lambda >= 0.0 && std::isfinite(lambda), "poisson rate must be finite and >= 0");
  std::vector<double> row(last + 1);
  for (std::size_t k = 0; k < last; ++k) row[k] = logPoissonPmf(lambda, k);
  row[last] = logPoissonTail(lambda, last);
  return row;
}

std::vector<double> truncatedPoissonLogRowDerivative(double lambda, std::size_t last) {
  LOCI_REQUIRE(lambda > 0.0 && std::isfinite(lambda), "poisson rate must be finite and > 0 to differentiate");
  std::vector<double> d(last + 1, 0.0);
  for (std::size_t k = 0; k < last; ++k) d[k] = static_cast<double>(k) / lambda - 1.0;
  // d/dlambda P(n >= N) = Poisson(N - 1; lambda).
  if (last > 0) d[last] = std::exp(logPoissonPmf(lambda, last - 1) - logPoissonTail(lambda, last));
  return d;
}

}  // namespace loci::dsl
