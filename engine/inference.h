// One entry point for callers that pick an algorithm at run time (CLI, model queries,
// bindings). Each algorithm also has its own class with its own parameter struct;
// InferOptions carries those structs, so every knob stays typed.
#pragma once

#include <cstddef>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"
#include "engine/exact/junction_tree.h"
#include "engine/approx/local_search_map.h"
#include "engine/approx/loopy_bp.h"

namespace loci {

enum class Method {
  JunctionTree,  // exact
  LoopyBP,       // approximate
  BruteForce,    // exact by enumeration, tiny models only
};

struct InferOptions {
  Method method = Method::JunctionTree;
  bool map = false;             // also compute a MAP assignment
  JunctionTreeParams jt;        // for Method::JunctionTree (its `map` field is set from `map`)
  LoopyBPParams bp;             // for Method::LoopyBP (sum-product marginals)
  bool repairMap = true;        // LoopyBP: repair an infeasible decoded MAP by local search
  LocalSearchMapParams search;  // for that repair
};

// Marginals and log Z (and MAP with options.map) of g given e. With LoopyBP and map,
// the MAP comes from a max-product run decoded as LoopyBP documents; when that
// assignment is infeasible and repairMap is set, LocalSearchMap starts from it, and
// the result keeps whichever is better (MapResult.feasible says which case holds).
InferenceResult infer(const FactorGraph& g, const Evidence& e, const InferOptions& options);

}  // namespace loci
