// The C API over object search (loci_search.h).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bindings/c/c_api_guard.h"
#include "bindings/c/c_api_map.h"
#include "bindings/c/loci.h"
#include "engine/base/json_file.h"
#include "perception/perception_json.h"
#include "search/belief_state.h"
#include "search/planner.h"
#include "search/problem.h"
#include "search/problem_derivation.h"

struct loci_search_problem {
  loci::search::Problem problem;
};

struct loci_search_state {
  loci::search::BeliefState state;
};

struct loci_search_plan {
  loci::search::Plan plan;
};

using loci::capi::guarded;
using loci::capi::requireNonNull;

namespace {

loci::search::Policy policyOf(loci_search_policy p) {
  switch (p) {
    case LOCI_SEARCH_EQ7:
      return loci::search::Policy::Eq7;
    case LOCI_SEARCH_EQ8:
      return loci::search::Policy::Eq8;
    case LOCI_SEARCH_EQ9:
      return loci::search::Policy::Eq9;
    case LOCI_SEARCH_EXHAUSTIVE:
      return loci::search::Policy::Exhaustive;
    case LOCI_SEARCH_POLICY_MAX_ENUM:
      break;
  }
  throw loci::InvalidArgument("unknown search policy " + std::to_string(static_cast<int>(p)));
}

}  // namespace

extern "C" {

loci_status loci_search_problem_from_json(const char* json, loci_search_problem** out) {
  return guarded([&] {
    requireNonNull(json, "json");
    requireNonNull(out, "out");
    *out = new loci_search_problem{loci::search::Problem::fromJsonText(json)};
  });
}

loci_status loci_search_problem_from_file(const char* path, loci_search_problem** out) {
  return guarded([&] {
    requireNonNull(path, "path");
    requireNonNull(out, "out");
    *out = new loci_search_problem{loci::search::Problem::fromFile(path)};
  });
}

loci_status loci_search_problem_derive(const loci_map* map, const char* target, const char* const* scene_rooms,
                                       const char* const* scene_jsons, size_t num_scenes, const char* objects_file,
                                       size_t views, double cell, loci_search_problem** out) {
  return guarded([&] {
    requireNonNull(map, "map");
    requireNonNull(target, "target");
    requireNonNull(out, "out");
    if (num_scenes > 0) {
      requireNonNull(scene_rooms, "scene_rooms");
      requireNonNull(scene_jsons, "scene_jsons");
    }
    std::vector<loci::PerceivedRoom> scenes;
    for (size_t i = 0; i < num_scenes; ++i) {
      requireNonNull(scene_rooms[i], "scene_rooms[i]");
      requireNonNull(scene_jsons[i], "scene_jsons[i]");
      const std::string source = "scene " + std::to_string(i);
      loci::PerceivedRoom r{scene_rooms[i], {}, source};
      try {
        r.scene = loci::parsePerceptionText(scene_jsons[i]);
      } catch (const loci::DataError& e) {
        throw e.inFile(source);
      }
      scenes.push_back(std::move(r));
    }
    const loci::ObjectPrototypes proto = loci::ObjectPrototypes::fromFile(
        objects_file ? objects_file : loci::ObjectPrototypes::defaultFile());
    loci::ProblemDerivationParams p;
    if (views > 0) p.views.count = views;
    LOCI_REQUIRE(cell >= 0, "cell must be >= 0 (0: the default)");
    if (cell > 0) p.cellSize = cell;
    *out = new loci_search_problem{loci::ProblemDerivation::derive(map->map, proto, target, scenes, p).problem};
  });
}

void loci_search_problem_free(loci_search_problem* p) { delete p; }

loci_status loci_search_problem_to_json(const loci_search_problem* p, char* out, size_t capacity, size_t* needed) {
  return guarded([&] {
    requireNonNull(p, "problem");
    const std::string text = p->problem.toJson().dump();
    if (needed) *needed = text.size() + 1;
    if (capacity < text.size() + 1)
      throw loci::InvalidArgument("capacity " + std::to_string(capacity) + " is below the " +
                                  std::to_string(text.size() + 1) + " bytes needed");
    requireNonNull(out, "out");
    text.copy(out, text.size());
    out[text.size()] = '\0';
  });
}

size_t loci_search_problem_num_actions(const loci_search_problem* p) { return p ? p->problem.numActions() : 0; }

size_t loci_search_problem_num_configurations(const loci_search_problem* p) {
  return p ? p->problem.numConfigurations() : 0;
}

const char* loci_search_problem_action_id(const loci_search_problem* p, size_t action) {
  if (!p || action >= p->problem.numActions()) return nullptr;
  return p->problem.action(action).id.c_str();
}

const char* loci_search_problem_configuration_id(const loci_search_problem* p, size_t configuration) {
  if (!p || configuration >= p->problem.numConfigurations()) return nullptr;
  return p->problem.configuration(configuration).id.c_str();
}

loci_status loci_search_problem_action_index(const loci_search_problem* p, const char* id, size_t* out) {
  return guarded([&] {
    requireNonNull(p, "problem");
    requireNonNull(id, "id");
    requireNonNull(out, "out");
    *out = p->problem.actionIndex(id);
  });
}

loci_status loci_search_plan_new(const loci_search_problem* p, loci_search_policy policy, size_t depth,
                                 loci_search_plan** out) {
  return guarded([&] {
    requireNonNull(p, "problem");
    requireNonNull(out, "out");
    *out = new loci_search_plan{loci::search::Planner({policyOf(policy), depth}).plan(p->problem)};
  });
}

void loci_search_plan_free(loci_search_plan* plan) { delete plan; }

size_t loci_search_plan_length(const loci_search_plan* plan) { return plan ? plan->plan.sequence.size() : 0; }

loci_status loci_search_plan_action(const loci_search_plan* plan, size_t step, size_t* out_action) {
  return guarded([&] {
    requireNonNull(plan, "plan");
    requireNonNull(out_action, "out_action");
    if (step >= plan->plan.sequence.size())
      throw loci::InvalidArgument("the plan has " + std::to_string(plan->plan.sequence.size()) + " steps, not " +
                                  std::to_string(step + 1));
    *out_action = plan->plan.sequence[step];
  });
}

double loci_search_plan_expected_cost(const loci_search_plan* plan) {
  return plan ? plan->plan.cost.expectedCost : std::numeric_limits<double>::quiet_NaN();
}

double loci_search_plan_ms_per_action(const loci_search_plan* plan) {
  return plan ? plan->plan.msPerAction : std::numeric_limits<double>::quiet_NaN();
}

loci_status loci_search_state_new(const loci_search_problem* p, loci_search_state** out) {
  return guarded([&] {
    requireNonNull(p, "problem");
    requireNonNull(out, "out");
    *out = new loci_search_state{loci::search::BeliefState(p->problem)};
  });
}

void loci_search_state_free(loci_search_state* s) { delete s; }

loci_status loci_search_state_set_belief(loci_search_state* s, const double* belief, size_t num) {
  return guarded([&] {
    requireNonNull(s, "state");
    requireNonNull(belief, "belief");
    const loci::search::BeliefState& old = s->state;
    s->state = loci::search::BeliefState(old.problem(), std::vector<double>(belief, belief + num), old.history(),
                                         old.place());
  });
}

loci_status loci_search_state_belief(const loci_search_state* s, double* out, size_t capacity) {
  return guarded([&] {
    requireNonNull(s, "state");
    requireNonNull(out, "out");
    const size_t n = s->state.problem().numConfigurations();
    if (capacity < n + 1)
      throw loci::InvalidArgument("capacity " + std::to_string(capacity) + " is below the " + std::to_string(n + 1) +
                                  " entries needed");
    for (size_t c = 0; c < n; ++c) out[c] = s->state.probability(c);
    out[n] = s->state.absent();
  });
}

loci_status loci_search_state_fail(loci_search_state* s, size_t action) {
  return guarded([&] {
    requireNonNull(s, "state");
    s->state.fail(action);
  });
}

int loci_search_state_stopped(const loci_search_state* s) {
  return s && s->state.stopReason() != loci::search::StopReason::None ? 1 : 0;
}

loci_status loci_search_next_action(const loci_search_state* s, loci_search_policy policy, size_t depth,
                                    int* out_has_action, size_t* out_action) {
  return guarded([&] {
    requireNonNull(s, "state");
    requireNonNull(out_has_action, "out_has_action");
    requireNonNull(out_action, "out_action");
    const auto a = loci::search::Planner({policyOf(policy), depth}).nextAction(s->state);
    *out_has_action = a ? 1 : 0;
    if (a) *out_action = *a;
  });
}

}  // extern "C"
