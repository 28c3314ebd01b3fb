// Worked example: a model built in code with the C++ API, then queried.
//
// A robot looks for a mug in two rooms, A and B, that share a door. It does not know
// what kind of room either is; it knows that kitchens hold mugs more often than offices
// or corridors, that a kitchen is seldom next to another kitchen, that the house has
// usually only one mug, and that its detector fired while it looked into room A.
// Where is the mug?
//
// The steps: (1) variables with named states, (2) factors as tables, (3) evidence,
// (4) exact marginals with the junction tree, (5) approximate ones with loopy belief
// propagation, (6) the two side by side. The model has a loop (category A - category
// B - mug B - mug A - category A), so BP is close to, but not exactly, the answer.
//
//   build/examples/cpp/loci_example_mug_search [MODEL.fg]
//
// prints the variables in id order, one row per state: name, state, exact, BP. With a
// path it also saves the model (without the evidence) in libDAI's .fg format, which
// `loci infer MODEL.fg` reads; tests/examples checks the printed marginals against an
// enumeration of that file.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "engine/approx/loopy_bp.h"
#include "engine/exact/junction_tree.h"
#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/io/model_file.h"

namespace {

loci::FactorGraph buildModel() {
  loci::FactorGraph g;
  // (1) Variables: a name and its states. addVariable returns the id (0, 1, ...).
  const std::vector<std::string> categories = {"kitchen", "office", "corridor"};
  const loci::VarId catA = g.addVariable(loci::Variable("category_A", categories));
  const loci::VarId catB = g.addVariable(loci::Variable("category_B", categories));
  const loci::VarId mugA = g.addVariable(loci::Variable("mug_in_A", {"no", "yes"}));
  const loci::VarId mugB = g.addVariable(loci::Variable("mug_in_B", {"no", "yes"}));
  const loci::VarId seenA = g.addVariable(loci::Variable("detector_A", {"quiet", "fired"}));

  // (2) Factors: a scope, its cardinalities and a table listed with the FIRST variable
  // changing fastest. Tables need not be normalised; they are potentials.
  g.addFactor(loci::Factor({catA}, {3}, {0.3, 0.4, 0.3}));  // P(category): a prior
  g.addFactor(loci::Factor({catB}, {3}, {0.3, 0.4, 0.3}));
  // Neighbours: a kitchen next to a kitchen is rare, a corridor next to anything common.
  // Entry (a, b) is at a + 3 b.
  g.addFactor(loci::Factor({catA, catB}, {3, 3},
                           {0.1, 1.0, 2.0,     // b = kitchen
                            1.0, 0.5, 2.0,     // b = office
                            2.0, 2.0, 0.5}));  // b = corridor
  // P(mug | category), the mug changing fastest: kitchen 0.6, office 0.2, corridor 0.05.
  g.addFactor(loci::Factor({mugA, catA}, {2, 3}, {0.4, 0.6, 0.8, 0.2, 0.95, 0.05}));
  g.addFactor(loci::Factor({mugB, catB}, {2, 3}, {0.4, 0.6, 0.8, 0.2, 0.95, 0.05}));
  // Usually one mug: two mugs at once is five times less likely than the product says.
  g.addFactor(loci::Factor({mugA, mugB}, {2, 2}, {1.0, 1.0, 1.0, 0.2}));
  // The detector: fires for a mug with 0.7, falsely with 0.1.
  g.addFactor(loci::Factor({seenA, mugA}, {2, 2}, {0.9, 0.1, 0.3, 0.7}));
  return g;
}

int run(int argc, char** argv) {
  const loci::FactorGraph g = buildModel();
  if (argc > 1) loci::writeModelFile(argv[1], g);  // .fg or .uai, by the extension

  // (3) Evidence: the detector in A fired. Clamps name a variable and a state index.
  const loci::VarId seen = g.id("detector_A");
  loci::Evidence e;
  e.clamp(seen, *g.variable(seen).stateIndex("fired"));
  std::printf("evidence: detector_A = fired\n");

  // (4) Exact: the junction tree. Every algorithm takes a Params struct with defaults.
  const loci::InferenceResult exact = loci::JunctionTree().run(g, e);

  // (5) Approximate: loopy BP, here with the residual schedule and a tight tolerance.
  loci::LoopyBPParams bp;
  bp.schedule = loci::BPSchedule::Residual;
  bp.tolerance = 1e-12;
  const loci::InferenceResult approx = loci::LoopyBP(g, e, bp).run();
  std::printf("loopy BP: %s after %zu passes\n", approx.converged() ? "converged" : "did not converge",
              approx.iterations);

  // (6) The marginals side by side; log Z too (BP's is the Bethe approximation).
  std::printf("%-12s %-9s %14s %14s\n", "variable", "state", "exact", "loopy_bp");
  double worst = 0.0;
  for (loci::VarId v = 0; v < g.numVariables(); ++v) {
    const loci::Variable& var = g.variable(v);
    for (std::size_t s = 0; s < var.card(); ++s) {
      std::printf("%-12s %-9s %14.10f %14.10f\n", var.name().c_str(), var.states()[s].c_str(),
                  exact.marginals[v][s], approx.marginals[v][s]);
      worst = std::max(worst, std::abs(exact.marginals[v][s] - approx.marginals[v][s]));
    }
  }
  std::printf("log Z: exact %.10f, Bethe %.10f\n", *exact.logZ, *approx.logZ);
  std::printf("largest |exact - BP|: %.3g\n", worst);
  return approx.converged() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // loci's errors derive from std::exception via loci::Error
    std::fprintf(stderr, "mug_search: error: %s\n", e.what());
    return 1;
  }
}
