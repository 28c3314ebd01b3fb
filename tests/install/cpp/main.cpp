// An outside program against an installed loci: a small loopy factor graph, its junction
// tree marginals against enumeration written out here, and the shipped knowledge base and
// axiom model found through the data resolver. Prints the data files found; exits 1 on a
// mismatch.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/base/data_files.h"
#include "engine/exact/junction_tree.h"
#include "engine/graph/factor_graph.h"
#include "kb/default/knowledge_base.h"

namespace {

struct Table {
  std::vector<loci::VarId> vars;
  std::vector<double> values;  // first variable fastest
};

// Sum over every joint state of the product of the tables: the marginals, by enumeration.
std::vector<std::vector<double>> enumerate(const std::vector<std::size_t>& cards, const std::vector<Table>& tables) {
  std::vector<std::vector<double>> m;
  for (std::size_t c : cards) m.emplace_back(c, 0.0);
  std::vector<std::size_t> x(cards.size(), 0);
  double z = 0.0;
  for (;;) {
    double p = 1.0;
    for (const Table& t : tables) {
      std::size_t index = 0, stride = 1;
      for (loci::VarId v : t.vars) index += x[v] * stride, stride *= cards[v];
      p *= t.values[index];
    }
    z += p;
    for (std::size_t v = 0; v < cards.size(); ++v) m[v][x[v]] += p;
    std::size_t v = 0;
    while (v < cards.size() && ++x[v] == cards[v]) x[v++] = 0;
    if (v == cards.size()) break;
  }
  for (auto& mv : m)
    for (double& p : mv) p /= z;
  return m;
}

}  // namespace

int main() {
  const std::vector<std::size_t> cards = {2, 3, 2, 2};
  const std::vector<std::vector<loci::VarId>> scopes = {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  loci::FactorGraph g;
  for (std::size_t v = 0; v < cards.size(); ++v) g.addVariable(loci::Variable("x" + std::to_string(v), cards[v]));
  std::vector<Table> tables;
  for (const auto& scope : scopes) {
    Table t{scope, {}};
    std::vector<std::size_t> scopeCards;
    std::size_t size = 1;
    for (loci::VarId v : scope) scopeCards.push_back(cards[v]), size *= cards[v];
    for (std::size_t i = 0; i < size; ++i) t.values.push_back(u(rng));
    g.addFactor(loci::Factor(scope, scopeCards, t.values));
    tables.push_back(t);
  }
  const loci::InferenceResult jt = loci::JunctionTree().run(g);
  const auto want = enumerate(cards, tables);
  double worst = 0.0;
  for (std::size_t v = 0; v < cards.size(); ++v)
    for (std::size_t s = 0; s < cards[v]; ++s) worst = std::max(worst, std::abs(jt.marginals[v][s] - want[v][s]));
  std::printf("junction tree vs enumeration: max difference %.3g\n", worst);
  if (!(worst < 1e-9)) return 1;

  const std::string kbFile = loci::KnowledgeBase::defaultFile();
  const loci::KnowledgeBase kb = loci::KnowledgeBase::load({kbFile});
  std::printf("knowledge: %s (%zu categories)\n", kbFile.c_str(), kb.knowledge().numCategories());
  const std::string axioms = loci::DataFiles::find("models/spatial_axioms.loci");
  const loci::dsl::Model model = loci::dsl::checkModel(loci::dsl::loadModels({axioms}));
  std::printf("model: %s (%zu formulas)\n", axioms.c_str(), model.formulas.size());
  return kb.knowledge().numCategories() > 0 && !model.formulas.empty() ? 0 : 1;
}
