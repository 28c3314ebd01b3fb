/* loci C API, object search (docs/object-search.md): read an explicit search problem,
 * plan the action sequence under repeated failure, or run the loop yourself: ask for
 * the next action, report that it failed, ask again. Included by loci.h; same
 * conventions (status codes, loci_last_error()). Actions and configurations are
 * indices in document order; their ids come from the _id functions. */
#ifndef LOCI_SEARCH_C_API_H
#define LOCI_SEARCH_C_API_H

#include <stddef.h>

#include "bindings/c/loci.h" /* loci_status */

#ifdef __cplusplus
extern "C" {
#endif

typedef struct loci_search_problem loci_search_problem;
typedef struct loci_search_state loci_search_state;
typedef struct loci_search_plan loci_search_plan;

/* The decomposed policy with the future cost of eq. (7), (8) or (9); exhaustive search. */
typedef enum {
  LOCI_SEARCH_EQ7 = 0,
  LOCI_SEARCH_EQ8 = 1,
  LOCI_SEARCH_EQ9 = 2,
  LOCI_SEARCH_EXHAUSTIVE = 3,
  /* Not a policy (refused): it makes every int up to INT_MAX a value of the type, so a
   * caller's out-of-range value is refused, not undefined behaviour in C++. */
  LOCI_SEARCH_POLICY_MAX_ENUM = 0x7FFFFFFF
} loci_search_policy;

/* A malformed problem is LOCI_ERR_DATA with the JSON path in the message. */
loci_status loci_search_problem_from_json(const char* json, loci_search_problem** out);
loci_status loci_search_problem_from_file(const char* path, loci_search_problem** out);
/* Derives the problem of finding an object of class `target` from a conceptual map
 * (loci_map.h; docs/object-search.md, "Where the numbers come from"): scene i, the
 * perception JSON text scene_jsons[i], was perceived in room scene_rooms[i] ("area<A>" or
 * a place id of the room); objects_file names the object prototypes (NULL: the shipped
 * kb/default/object-prototypes.json); views is the number of candidate views per room
 * (0: the default, 500), cell the search grid's cell size in metres (0: the default,
 * 0.1). The map's knowledge must model the target's object class. */
loci_status loci_search_problem_derive(const loci_map* map, const char* target, const char* const* scene_rooms,
                                       const char* const* scene_jsons, size_t num_scenes, const char* objects_file,
                                       size_t views, double cell, loci_search_problem** out);
void loci_search_problem_free(loci_search_problem* p);
/* The problem's JSON document, NUL-terminated, into out[0..capacity-1]; *needed (may be
 * NULL) gets its size with the NUL. Fails with LOCI_ERR_INVALID_ARGUMENT when it does
 * not fit (out may then be NULL). */
loci_status loci_search_problem_to_json(const loci_search_problem* p, char* out, size_t capacity, size_t* needed);
size_t loci_search_problem_num_actions(const loci_search_problem* p);
size_t loci_search_problem_num_configurations(const loci_search_problem* p);
/* NULL when out of range. */
const char* loci_search_problem_action_id(const loci_search_problem* p, size_t action);
const char* loci_search_problem_configuration_id(const loci_search_problem* p, size_t configuration);
loci_status loci_search_problem_action_index(const loci_search_problem* p, const char* id, size_t* out);

/* The whole plan from the prior: replanning after each assumed failure. */
loci_status loci_search_plan_new(const loci_search_problem* p, loci_search_policy policy, size_t depth,
                                 loci_search_plan** out);
void loci_search_plan_free(loci_search_plan* plan);
size_t loci_search_plan_length(const loci_search_plan* plan);
loci_status loci_search_plan_action(const loci_search_plan* plan, size_t step, size_t* out_action);
/* Eq. (6) with E = 0 at the stop; planning milliseconds per action. NaN for NULL. */
double loci_search_plan_expected_cost(const loci_search_plan* plan);
double loci_search_plan_ms_per_action(const loci_search_plan* plan);

/* The prior, nothing executed, the robot at the start. The problem must outlive it. */
loci_status loci_search_state_new(const loci_search_problem* p, loci_search_state** out);
void loci_search_state_free(loci_search_state* s);
/* Replaces the belief: one probability per configuration, then absent (sum 1). */
loci_status loci_search_state_set_belief(loci_search_state* s, const double* belief, size_t num);
/* The belief into out[0..num_configurations] (absent last). */
loci_status loci_search_state_belief(const loci_search_state* s, double* out, size_t capacity);
/* Bayes' rule (eq. 2) after `action` failed; the robot is then in its room. */
loci_status loci_search_state_fail(loci_search_state* s, size_t action);
/* 1 when the search has stopped (every room below the threshold, or nothing left). */
int loci_search_state_stopped(const loci_search_state* s);
/* The policy's next action: *out_has_action = 0 when the search has stopped. */
loci_status loci_search_next_action(const loci_search_state* s, loci_search_policy policy, size_t depth,
                                    int* out_has_action, size_t* out_action);

#ifdef __cplusplus
}
#endif

#endif
