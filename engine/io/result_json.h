// The JSON form of an inference result, shared by `loci infer` and `loci query`:
// { "method", "log_z" (natural log or null), "marginals": {name: [p...]},
//   "map": {name: state index} (when present), "map_log_probability", "map_feasible",
//   "underflow": {name: [state index...]} (when any: zero marginals that are positive
//   beliefs below the smallest double, InferenceResult::underflow), "converged", "stop_reason", "iterations", "max_diff", "updates" (when counted),
//   "stages" (when several), "seconds" }, variables in VarId order.
#pragma once

#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

// Variables listed in `only` (ids) when given, all otherwise.
nlohmann::ordered_json resultToJson(const InferenceResult& r, const FactorGraph& g,
                                    const std::vector<VarId>* only = nullptr);

// The same object written as resultToJson(...).dump(2) would print it, streamed: time
// and memory linear in the output, however many variables. The members `tail` returns
// (called once the rest is written, so it may time the writing) come last.
void writeResultJson(std::ostream& os, const InferenceResult& r, const FactorGraph& g,
                     const std::vector<VarId>* only = nullptr,
                     const std::function<nlohmann::ordered_json()>& tail = {});

}  // namespace loci
