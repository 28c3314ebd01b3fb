// One entry point for callers that pick an algorithm at run time (CLI, model queries,
// bindings). Each algorithm also has its own class with its own parameter struct.
#pragma once

#include <cstddef>

#include "engine/evidence.h"
#include "engine/factor_graph.h"
#include "engine/inference_result.h"

namespace loci {

enum class Method {
  JunctionTree,  // exact
  LoopyBP,       // approximate
  BruteForce,    // exact by enumeration, tiny models only
};

struct InferOptions {
  Method method = Method::JunctionTree;
  bool map = false;  // also compute a MAP assignment (max-product)
};

// Marginals and log Z (and MAP with options.map) of g given e.
InferenceResult infer(const FactorGraph& g, const Evidence& e, const InferOptions& options);

}  // namespace loci
