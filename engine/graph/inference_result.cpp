#include "engine/graph/inference_result.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>

#include "engine/base/error.h"
#include "engine/graph/factor_graph.h"

namespace loci {

std::string toString(StopReason r) {
  switch (r) {
    case StopReason::Exact: return "exact";
    case StopReason::Converged: return "converged";
    case StopReason::IterationLimit: return "iteration limit";
    case StopReason::TimeLimit: return "time limit";
    case StopReason::Oscillation: return "oscillation";
    case StopReason::BoundStalled: return "bound stalled";
  }
  return "unknown";
}

void InferenceResult::print(std::ostream& os, const FactorGraph* g) const {
  const auto flags = os.flags();
  const auto prec = os.precision();
  os << "method: " << method << "  stop: " << toString(stop) << "  iterations: " << iterations;
  if (updates > 0) os << "  updates: " << updates;
  os << "  max change: " << std::setprecision(3) << std::scientific << maxDiff << std::defaultfloat
     << "  time: " << std::setprecision(4) << seconds << " s\n";
  for (const RunStage& st : stages)
    os << "  stage: " << st.what << ", " << st.iterations << " iterations, max change " << std::setprecision(3)
       << std::scientific << st.maxDiff << std::defaultfloat << ", " << toString(st.stop) << "\n";
  os << std::setprecision(10);
  if (logZ) os << "log Z: " << *logZ << "\n";
  if (map) {
    os << "MAP: log score " << map->logScore;
    if (map->logProbability) os << ", log probability " << *map->logProbability;
    if (map->upperBound)
      os << ", upper bound " << *map->upperBound << ", gap " << *map->gap()
         << (map->exact ? " (certified optimal)" : " (not certified)");
    os << (map->feasible ? "" : "  (INFEASIBLE: zero probability)") << "\n";
  }
  os << std::setprecision(6) << std::fixed;
  // A MAP-only method (TRW-S) has no marginals: its rows show the assignment alone.
  const std::size_t rows = std::max(marginals.size(), map ? map->assignment.size() : 0);
  for (std::size_t v = 0; v < rows; ++v) {
    const Variable* var = g && v < g->numVariables() ? &g->variable(static_cast<VarId>(v)) : nullptr;
    os << "  " << std::left << std::setw(24) << (var ? var->name() : std::to_string(v)) << std::right;
    for (std::size_t s = 0; v < marginals.size() && s < marginals[v].size(); ++s) {
      if (var) os << " " << var->states()[s] << "=";
      else os << " ";
      os << marginals[v][s];
    }
    if (map && v < map->assignment.size())
      os << "   map: " << (var ? var->states()[map->assignment[v]] : std::to_string(map->assignment[v]));
    os << "\n";
  }
  if (!underflow.empty()) {
    os << "underflow: " << underflow.size() << " marginal(s) shown as 0 are positive beliefs below the smallest double"
       << " (no hard zero rules them out):";
    for (const auto& [v, s] : underflow) {
      const Variable* var = g && v < g->numVariables() ? &g->variable(v) : nullptr;
      os << " " << (var ? var->name() + "=" + var->states()[s] : std::to_string(v) + "=" + std::to_string(s));
    }
    os << "\n";
  }
  os.flags(flags);
  os.precision(prec);
}

double maxMarginalDiff(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  LOCI_REQUIRE(a.size() == b.size(), "marginals: different numbers of variables");
  double d = 0.0;
  for (std::size_t v = 0; v < a.size(); ++v) {
    LOCI_REQUIRE(a[v].size() == b[v].size(), "marginals: variable " + std::to_string(v) + " differs in size");
    for (std::size_t s = 0; s < a[v].size(); ++s) d = std::max(d, std::abs(a[v][s] - b[v][s]));
  }
  return d;
}

bool InferenceResult::equals(const InferenceResult& other, double tol) const {
  if (marginals.size() != other.marginals.size()) return false;
  for (std::size_t v = 0; v < marginals.size(); ++v)
    if (marginals[v].size() != other.marginals[v].size()) return false;
  if (maxMarginalDiff(marginals, other.marginals) > tol) return false;
  if (logZ && other.logZ && !(*logZ == *other.logZ || std::abs(*logZ - *other.logZ) <= tol)) return false;
  return true;
}

}  // namespace loci
