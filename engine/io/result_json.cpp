#include "engine/io/result_json.h"

#include <cmath>

namespace loci {

namespace {
nlohmann::ordered_json number(double x) {
  if (std::isfinite(x)) return x;
  return nullptr;  // JSON has no infinities
}
}  // namespace

nlohmann::ordered_json resultToJson(const InferenceResult& r, const FactorGraph& g, const std::vector<VarId>* only) {
  nlohmann::ordered_json j;
  j["method"] = r.method;
  j["log_z"] = r.logZ ? number(*r.logZ) : nlohmann::ordered_json(nullptr);
  std::vector<VarId> ids;
  if (only) {
    ids = *only;
  } else {
    for (VarId v = 0; v < g.numVariables(); ++v) ids.push_back(v);
  }
  nlohmann::ordered_json marg = nlohmann::ordered_json::object();
  for (VarId v : ids)
    if (v < r.marginals.size()) marg[g.variable(v).name()] = r.marginals[v];
  j["marginals"] = std::move(marg);
  if (r.map) {
    nlohmann::ordered_json m = nlohmann::ordered_json::object();
    for (VarId v : ids)
      if (v < r.map->assignment.size()) m[g.variable(v).name()] = r.map->assignment[v];
    j["map"] = std::move(m);
    j["map_log_probability"] =
        r.map->logProbability ? number(*r.map->logProbability) : nlohmann::ordered_json(nullptr);
    j["map_feasible"] = r.map->feasible;
  }
  j["converged"] = r.converged();
  j["stop_reason"] = toString(r.stop);
  j["iterations"] = r.iterations;
  j["max_diff"] = number(r.maxDiff);
  if (r.updates > 0) j["updates"] = r.updates;
  if (!r.stages.empty()) {
    nlohmann::ordered_json stages = nlohmann::ordered_json::array();
    for (const RunStage& st : r.stages)
      stages.push_back({{"what", st.what}, {"iterations", st.iterations}, {"max_diff", number(st.maxDiff)},
                        {"stop_reason", toString(st.stop)}});
    j["stages"] = std::move(stages);
  }
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace loci
