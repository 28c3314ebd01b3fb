/* An outside C program against an installed loci: a three-variable loop through the C
 * API, its junction tree marginals against enumeration written out here; exits 1 on a
 * mismatch. */
#include <math.h>
#include <stdio.h>

#include "bindings/c/loci.h"

#define CHECK(call)                                              \
  do {                                                           \
    if ((call) != LOCI_OK) {                                     \
      fprintf(stderr, "%s: %s\n", #call, loci_last_error());     \
      return 1;                                                  \
    }                                                            \
  } while (0)

int main(void) {
  /* Pairwise tables over (0,1), (1,2), (2,0), binary variables; first variable fastest. */
  const uint32_t scopes[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  const double tables[3][4] = {{1.0, 0.3, 0.5, 2.0}, {0.7, 1.5, 1.1, 0.2}, {2.5, 0.4, 0.9, 1.3}};
  loci_graph* g = NULL;
  loci_result* r = NULL;
  double want[3][2] = {{0}}, z = 0.0, worst = 0.0;
  CHECK(loci_graph_new(&g));
  for (int v = 0; v < 3; ++v) {
    const char* names[3] = {"a", "b", "c"};
    uint32_t id;
    CHECK(loci_graph_add_variable(g, names[v], 2, NULL, &id));
  }
  for (int f = 0; f < 3; ++f) CHECK(loci_graph_add_factor(g, 2, scopes[f], tables[f], 4, NULL));
  CHECK(loci_infer(g, 0, NULL, NULL, LOCI_METHOD_JUNCTION_TREE, 0, &r));
  for (int joint = 0; joint < 8; ++joint) {
    const int x[3] = {joint & 1, (joint >> 1) & 1, (joint >> 2) & 1};
    double p = 1.0;
    for (int f = 0; f < 3; ++f) p *= tables[f][x[scopes[f][0]] + 2 * x[scopes[f][1]]];
    z += p;
    for (int v = 0; v < 3; ++v) want[v][x[v]] += p;
  }
  for (uint32_t v = 0; v < 3; ++v) {
    double got[2];
    CHECK(loci_result_marginal(r, v, got, 2));
    for (int s = 0; s < 2; ++s) worst = fmax(worst, fabs(got[s] - want[v][s] / z));
  }
  printf("C API junction tree vs enumeration: max difference %.3g\n", worst);
  loci_result_free(r);
  loci_graph_free(g);
  return worst < 1e-9 ? 0 : 1;
}
