/* Worked example: examples/cpp/mug_search.cpp again, through the C API
 * (bindings/c/loci.h, the library loci_c).
 *
 * Two rooms A and B share a door; their categories are unknown, kitchens hold mugs more
 * often, a kitchen is seldom next to a kitchen, the house has usually one mug, and the
 * detector fired in room A. Where is the mug?
 *
 * The C API's rules: every call returns a loci_status (LOCI_OK = 0), loci_last_error()
 * says what went wrong, objects are opaque handles freed by their _free function, and
 * tables list the FIRST variable of a scope fastest.
 *
 *   build/examples/c/loci_example_c_mug_search
 *
 * prints the same table as the C++ example: name, state, exact (junction tree), loopy
 * BP; tests/examples checks that the two agree. */
#include <math.h>
#include <stdio.h>

#include "bindings/c/loci.h"

/* Returns from main with the error message when a call fails. */
#define CHECK(call)                                                   \
  do {                                                                \
    if ((call) != LOCI_OK) {                                          \
      fprintf(stderr, "mug_search: error: %s\n", loci_last_error()); \
      return 1;                                                       \
    }                                                                 \
  } while (0)

enum { CAT_A, CAT_B, MUG_A, MUG_B, DETECTOR_A, NUM_VARS };

/* The model's factors: a scope and its table (first variable fastest). */
struct table {
  size_t arity;
  uint32_t vars[2];
  size_t size;
  double values[9];
};

static const struct table TABLES[] = {
    {1, {CAT_A}, 3, {0.3, 0.4, 0.3}}, /* P(category): a prior */
    {1, {CAT_B}, 3, {0.3, 0.4, 0.3}},
    /* neighbours: entry (a, b) at a + 3 b; kitchen-kitchen rare, corridors common */
    {2, {CAT_A, CAT_B}, 9, {0.1, 1.0, 2.0, 1.0, 0.5, 2.0, 2.0, 2.0, 0.5}},
    /* P(mug | category), the mug fastest: kitchen 0.6, office 0.2, corridor 0.05 */
    {2, {MUG_A, CAT_A}, 6, {0.4, 0.6, 0.8, 0.2, 0.95, 0.05}},
    {2, {MUG_B, CAT_B}, 6, {0.4, 0.6, 0.8, 0.2, 0.95, 0.05}},
    {2, {MUG_A, MUG_B}, 4, {1.0, 1.0, 1.0, 0.2}},       /* usually one mug */
    {2, {DETECTOR_A, MUG_A}, 4, {0.9, 0.1, 0.3, 0.7}}, /* the detector: 0.7 hit, 0.1 false alarm */
};

int main(void) {
  static const char* const categories[] = {"kitchen", "office", "corridor"};
  static const char* const mug[] = {"no", "yes"};
  static const char* const detector[] = {"quiet", "fired"};
  static const char* const names[NUM_VARS] = {"category_A", "category_B", "mug_in_A", "mug_in_B", "detector_A"};
  static const char* const* const states[NUM_VARS] = {categories, categories, mug, mug, detector};
  static const size_t cards[NUM_VARS] = {3, 3, 2, 2, 2};
  loci_graph* g = NULL;
  loci_result *exact = NULL, *approx = NULL;
  double worst = 0.0, log_z = 0.0;
  uint32_t seen;
  const size_t fired = 1;

  /* (1) The graph and its variables, with state names; ids come back in order. */
  CHECK(loci_graph_new(&g));
  for (uint32_t v = 0; v < NUM_VARS; ++v) {
    uint32_t id;
    CHECK(loci_graph_add_variable(g, names[v], cards[v], states[v], &id));
  }
  /* (2) The factors. */
  for (size_t f = 0; f < sizeof TABLES / sizeof TABLES[0]; ++f)
    CHECK(loci_graph_add_factor(g, TABLES[f].arity, TABLES[f].vars, TABLES[f].values, TABLES[f].size, NULL));

  /* (3) Evidence as clamps (variable, state), passed to each run; (4) and (5) the runs. */
  CHECK(loci_graph_find(g, "detector_A", &seen));
  printf("evidence: detector_A = fired\n");
  CHECK(loci_infer(g, 1, &seen, &fired, LOCI_METHOD_JUNCTION_TREE, 0, &exact));
  CHECK(loci_infer(g, 1, &seen, &fired, LOCI_METHOD_LOOPY_BP, 0, &approx));
  printf("loopy BP: %s\n", loci_result_converged(approx) ? "converged" : "did not converge");

  /* (6) The marginals side by side. */
  printf("%-12s %-9s %14s %14s\n", "variable", "state", "exact", "loopy_bp");
  for (uint32_t v = 0; v < NUM_VARS; ++v) {
    double p[3], q[3];
    CHECK(loci_result_marginal(exact, v, p, 3));
    CHECK(loci_result_marginal(approx, v, q, 3));
    for (size_t s = 0; s < cards[v]; ++s) {
      printf("%-12s %-9s %14.10f %14.10f\n", names[v], states[v][s], p[s], q[s]);
      worst = fmax(worst, fabs(p[s] - q[s]));
    }
  }
  if (loci_result_log_z(exact, &log_z)) printf("log Z: exact %.10f\n", log_z);
  printf("largest |exact - BP|: %.3g\n", worst);
  loci_result_free(approx);
  loci_result_free(exact);
  loci_graph_free(g);
  return 0;
}
