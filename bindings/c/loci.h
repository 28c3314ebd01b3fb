/* loci C API: build a discrete factor graph, add evidence, run inference, read results.
 * Every function returns a loci_status; on failure loci_last_error() gives the message
 * (thread-local, valid until the next call on that thread). Objects are opaque and are
 * released with their _free function. Tables list the FIRST variable fastest. */
#ifndef LOCI_C_API_H
#define LOCI_C_API_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  LOCI_OK = 0,
  LOCI_ERR_INVALID_ARGUMENT = 1,
  LOCI_ERR_INCONSISTENT_EVIDENCE = 2,
  LOCI_ERR_MODEL_TOO_LARGE = 3,
  LOCI_ERR_FORMAT = 4,
  LOCI_ERR_OTHER = 5,
  LOCI_ERR_DATA = 6 /* bad JSON content; the message names the JSON path */
} loci_status;

typedef enum {
  LOCI_METHOD_JUNCTION_TREE = 0,
  LOCI_METHOD_LOOPY_BP = 1,
  LOCI_METHOD_BRUTE_FORCE = 2,
  /* Not a method (refused): it makes every int up to INT_MAX a value of the type, so a
   * caller's out-of-range value is refused, not undefined behaviour in C++. */
  LOCI_METHOD_MAX_ENUM = 0x7FFFFFFF
} loci_method;

/* Why a run stopped (the C++ StopReason, engine/graph/inference_result.h). */
typedef enum {
  LOCI_STOP_EXACT = 0,           /* an exact method finished */
  LOCI_STOP_CONVERGED = 1,       /* the largest change fell below the tolerance */
  LOCI_STOP_ITERATION_LIMIT = 2, /* ran out of iterations first */
  LOCI_STOP_TIME_LIMIT = 3,      /* ran out of time first */
  LOCI_STOP_OSCILLATION = 4,     /* the change stopped decreasing */
  LOCI_STOP_BOUND_STALLED = 5    /* a bound stopped improving (TRW-S: gap still open) */
} loci_stop_reason;

typedef struct loci_graph loci_graph;
typedef struct loci_result loci_result;

const char* loci_last_error(void);

loci_status loci_graph_new(loci_graph** out);
void loci_graph_free(loci_graph* g);
/* state_names may be NULL (states are then "0", "1", ...). */
loci_status loci_graph_add_variable(loci_graph* g, const char* name, size_t card, const char* const* state_names,
                                    uint32_t* out_id);
loci_status loci_graph_add_factor(loci_graph* g, size_t arity, const uint32_t* vars, const double* values,
                                  size_t num_values, size_t* out_index);
loci_status loci_graph_find(const loci_graph* g, const char* name, uint32_t* out_id);
size_t loci_graph_num_variables(const loci_graph* g);

/* Clamps: vars[i] = states[i] for i < num_clamps (arrays may be NULL when num_clamps = 0). */
loci_status loci_infer(const loci_graph* g, size_t num_clamps, const uint32_t* vars, const size_t* states,
                       loci_method method, int want_map, loci_result** out);
void loci_result_free(loci_result* r);
/* Writes the marginal of var into out[0..card-1]; capacity must be >= card. */
loci_status loci_result_marginal(const loci_result* r, uint32_t var, double* out, size_t capacity);
/* 1 when log Z is known (then *out is set), 0 otherwise. */
int loci_result_log_z(const loci_result* r, double* out);
/* Writes the MAP state of every variable into out[0..n-1]; fails without a MAP. */
loci_status loci_result_map(const loci_result* r, size_t* out, size_t capacity);
int loci_result_converged(const loci_result* r);

#ifdef __cplusplus
}
#endif

#include "bindings/c/loci_map.h"
#include "bindings/c/loci_search.h"

#endif
