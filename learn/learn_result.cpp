// LearnResult and LearnMethod of learn/learner.h: lookup, the parameter layer, text
// and JSON.
#include <iomanip>
#include <ostream>

#include "learn/learner.h"

namespace loci::learn {

std::string toString(LearnMethod m) {
  switch (m) {
    case LearnMethod::MaximumLikelihood: return "ml";
    case LearnMethod::EM: return "em";
    case LearnMethod::PseudoLikelihood: return "pl";
  }
  return "?";
}

std::optional<LearnMethod> parseLearnMethod(const std::string& name) {
  for (auto m : {LearnMethod::MaximumLikelihood, LearnMethod::EM, LearnMethod::PseudoLikelihood})
    if (toString(m) == name) return m;
  return std::nullopt;
}

const LearnedValue* LearnResult::find(const std::string& path) const {
  for (const LearnedValue& v : values)
    for (const auto& p : v.paths)
      if (p == path) return &v;
  return nullptr;
}

dsl::ParameterSet LearnResult::parameters() const {
  dsl::ParameterSet ps;
  for (const LearnedValue& v : values)
    for (const auto& p : v.paths) ps.set(p, v.value);
  return ps;
}

void LearnResult::print(std::ostream& os) const {
  os << "learned " << values.size() << " values by " << toString(method) << " from " << records << " records ("
     << incompleteRecords << " with hidden variables) in " << std::setprecision(3) << seconds << " s\n";
  os << "stopped: " << toString(stop) << " (" << message << "), " << evaluations << " evaluations";
  if (method == LearnMethod::EM) os << ", " << emIterations << " EM iterations";
  os << "\n" << (method == LearnMethod::PseudoLikelihood ? "pseudo-log-likelihood " : "log-likelihood ")
     << std::setprecision(10) << logLikelihood << "\n";
  if (loopyRuns) os << "loopy BP runs: " << loopyRuns << " (" << unconvergedRuns << " not converged)\n";
  std::size_t w = 4;
  for (const LearnedValue& v : values) w = std::max(w, v.paths.front().size() + 2);
  os << std::left << std::setw(static_cast<int>(w)) << "path" << std::right << std::setw(14) << "value" << std::setw(14)
     << "std. error" << "  status\n";
  for (const LearnedValue& v : values) {
    os << std::left << std::setw(static_cast<int>(w)) << v.paths.front() << std::right << std::setprecision(6)
       << std::setw(14) << v.value << std::setw(14);
    if (v.standardError) os << *v.standardError;
    else os << "-";
    os << "  " << toString(v.status) << (v.atBound ? " (at bound)" : "");
    if (v.paths.size() > 1) os << " (tied: " << v.paths.size() << " paths)";
    os << "\n";
  }
}

nlohmann::ordered_json LearnResult::toJson() const {
  nlohmann::ordered_json j;
  j["method"] = toString(method);
  j["records"] = records;
  j["incomplete_records"] = incompleteRecords;
  j["log_likelihood"] = logLikelihood;
  j["objective"] = objective;
  j["stop"] = toString(stop);
  j["message"] = message;
  j["evaluations"] = evaluations;
  if (method == LearnMethod::EM) j["em_iterations"] = emIterations;
  j["loopy_runs"] = loopyRuns;
  j["unconverged_runs"] = unconvergedRuns;
  j["seconds"] = seconds;
  j["standard_errors"] = standardErrorMethod;
  j["values"] = nlohmann::ordered_json::array();
  for (const LearnedValue& v : values) {
    nlohmann::ordered_json e{{"paths", v.paths}, {"role", dsl::toString(v.role)}, {"status", toString(v.status)},
                             {"value", v.value}, {"initial", v.initial}, {"at_bound", v.atBound}};
    e["standard_error"] = v.standardError ? nlohmann::ordered_json(*v.standardError) : nlohmann::ordered_json();
    j["values"].push_back(std::move(e));
  }
  return j;
}

}  // namespace loci::learn
