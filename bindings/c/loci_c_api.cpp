// The C API over the engine; exceptions become status codes at the boundary (c_api_guard.h).
#include "bindings/c/loci.h"
#include "bindings/c/c_api_guard.h"

#include <algorithm>
#include <exception>
#include <memory>
#include <string>

#include "engine/base/error.h"
#include "engine/graph/factor_graph.h"
#include "engine/inference.h"

using loci::capi::guarded;
using loci::capi::requireNonNull;

struct loci_graph {
  loci::FactorGraph graph;
};
struct loci_result {
  loci::InferenceResult result;
};


extern "C" {

const char* loci_last_error(void) { return loci::capi::lastError().c_str(); }

loci_status loci_graph_new(loci_graph** out) {
  return guarded([&] {
    requireNonNull(out, "out");
    *out = new loci_graph();
  });
}

void loci_graph_free(loci_graph* g) { delete g; }

loci_status loci_graph_add_variable(loci_graph* g, const char* name, size_t card, const char* const* state_names,
                                    uint32_t* out_id) {
  return guarded([&] {
    requireNonNull(g, "graph");
    requireNonNull(name, "name");
    loci::VarId id;
    if (state_names) {
      std::vector<std::string> states;
      for (size_t i = 0; i < card; ++i) {
        requireNonNull(state_names[i], "state name");
        states.emplace_back(state_names[i]);
      }
      id = g->graph.addVariable(loci::Variable(name, std::move(states)));
    } else {
      id = g->graph.addVariable(loci::Variable(name, card));
    }
    if (out_id) *out_id = id;
  });
}

loci_status loci_graph_add_factor(loci_graph* g, size_t arity, const uint32_t* vars, const double* values,
                                  size_t num_values, size_t* out_index) {
  return guarded([&] {
    requireNonNull(g, "graph");
    if (arity) requireNonNull(vars, "vars");
    requireNonNull(values, "values");
    std::vector<loci::VarId> scope(vars, vars + arity);
    std::vector<std::size_t> cards;
    for (auto v : scope) cards.push_back(g->graph.variable(v).card());
    const size_t idx =
        g->graph.addFactor(loci::Factor(scope, cards, std::vector<double>(values, values + num_values)));
    if (out_index) *out_index = idx;
  });
}

loci_status loci_graph_find(const loci_graph* g, const char* name, uint32_t* out_id) {
  return guarded([&] {
    requireNonNull(g, "graph");
    requireNonNull(name, "name");
    requireNonNull(out_id, "out_id");
    *out_id = g->graph.id(name);
  });
}

size_t loci_graph_num_variables(const loci_graph* g) { return g ? g->graph.numVariables() : 0; }

loci_status loci_infer(const loci_graph* g, size_t num_clamps, const uint32_t* vars, const size_t* states,
                       loci_method method, int want_map, loci_result** out) {
  return guarded([&] {
    requireNonNull(g, "graph");
    requireNonNull(out, "out");
    if (num_clamps) {
      requireNonNull(vars, "vars");
      requireNonNull(states, "states");
    }
    loci::Evidence e;
    for (size_t i = 0; i < num_clamps; ++i) e.clamp(vars[i], states[i]);
    loci::InferOptions o;
    switch (method) {
      case LOCI_METHOD_JUNCTION_TREE: o.method = loci::Method::JunctionTree; break;
      case LOCI_METHOD_LOOPY_BP: o.method = loci::Method::LoopyBP; break;
      case LOCI_METHOD_BRUTE_FORCE: o.method = loci::Method::BruteForce; break;
      default: throw loci::InvalidArgument("unknown method " + std::to_string(static_cast<int>(method)));
    }
    o.map = want_map != 0;
    auto r = std::make_unique<loci_result>();
    r->result = loci::infer(g->graph, e, o);
    *out = r.release();
  });
}

void loci_result_free(loci_result* r) { delete r; }

loci_status loci_result_marginal(const loci_result* r, uint32_t var, double* out, size_t capacity) {
  return guarded([&] {
    requireNonNull(r, "result");
    requireNonNull(out, "out");
    if (var >= r->result.marginals.size()) throw loci::InvalidArgument("no variable " + std::to_string(var));
    const auto& m = r->result.marginals[var];
    if (capacity < m.size())
      throw loci::InvalidArgument("capacity " + std::to_string(capacity) + " < " + std::to_string(m.size()));
    std::copy(m.begin(), m.end(), out);
  });
}

int loci_result_log_z(const loci_result* r, double* out) {
  if (!r || !r->result.logZ) return 0;
  if (out) *out = *r->result.logZ;
  return 1;
}

loci_status loci_result_map(const loci_result* r, size_t* out, size_t capacity) {
  return guarded([&] {
    requireNonNull(r, "result");
    requireNonNull(out, "out");
    if (!r->result.map) throw loci::InvalidArgument("the result has no MAP (infer with want_map = 1)");
    const auto& a = r->result.map->assignment;
    if (capacity < a.size()) throw loci::InvalidArgument("capacity too small for the MAP assignment");
    std::copy(a.begin(), a.end(), out);
  });
}

int loci_result_converged(const loci_result* r) { return r && r->result.converged() ? 1 : 0; }

}  // extern "C"
