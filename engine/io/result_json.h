// The JSON form of an inference result, shared by `loci infer` and `loci query`:
// { "method", "log_z" (natural log or null), "marginals": {name: [p...]},
//   "map": {name: state index} (when present), "map_log_probability", "map_feasible",
//   "converged", "stop_reason", "iterations", "max_diff", "seconds" }.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

// Variables listed in `only` (ids) when given, all otherwise.
nlohmann::ordered_json resultToJson(const InferenceResult& r, const FactorGraph& g,
                                    const std::vector<VarId>* only = nullptr);

}  // namespace loci
