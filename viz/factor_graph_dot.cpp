#include "viz/factor_graph_dot.h"

#include <sstream>

#include "engine/base/error.h"
#include "viz/dot_text.h"

namespace loci::viz {

std::string factorGraphDot(const FactorGraph& g, const FactorGraphDotParams& p) {
  LOCI_REQUIRE(p.factorLabels.empty() || p.factorLabels.size() == g.numFactors(),
               "factor graph DOT: " + std::to_string(p.factorLabels.size()) + " labels for " +
                   std::to_string(g.numFactors()) + " factors");
  std::ostringstream os;
  os << "graph " << dotQuoted(p.graphName) << " {\n  node [fontname=\"Helvetica\"];\n";
  // Node ids are positional (v3, f7), so any name is safe: names appear in labels only.
  for (VarId v = 0; v < g.numVariables(); ++v) {
    const Variable& var = g.variable(v);
    const std::string label = p.showCards ? var.name() + " (" + std::to_string(var.card()) + ")" : var.name();
    os << "  v" << v << " [shape=ellipse, label=" << dotQuoted(label) << "];\n";
  }
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const std::string label = p.factorLabels.empty() ? "f" + std::to_string(a) : p.factorLabels[a];
    os << "  f" << a << " [shape=box, style=filled, fillcolor=\"#e8e8e8\", label=" << dotQuoted(label) << "];\n";
  }
  for (std::size_t a = 0; a < g.numFactors(); ++a)
    for (VarId v : g.factor(a).vars()) os << "  f" << a << " -- v" << v << ";\n";
  os << "}\n";
  return os.str();
}

}  // namespace loci::viz
