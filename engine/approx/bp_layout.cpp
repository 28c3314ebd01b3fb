#include "engine/approx/bp_layout.h"

#include <limits>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

BPLayout::BPLayout(const FactorGraph& g) {
  const std::size_t n = g.numVariables(), nf = g.numFactors();
  constexpr std::size_t kMax = std::numeric_limits<std::uint32_t>::max();
  card.resize(n);
  role.resize(nf);
  for (std::size_t a = 0; a < nf; ++a) {
    const std::size_t k = g.factor(a).arity();
    role[a] = k == 0 ? FactorRole::Constant : k == 1 ? FactorRole::Unary : FactorRole::Message;
    maxArity = std::max(maxArity, k);
    maxTable = std::max(maxTable, g.factor(a).size());
  }
  varEdgeBegin.assign(n + 1, 0);
  psiOff.assign(n + 1, 0);
  unaryBegin.assign(n + 1, 0);
  std::size_t edges = 0, psi = 0;
  for (VarId v = 0; v < n; ++v) {
    card[v] = static_cast<std::uint32_t>(g.variable(v).card());
    maxCard = std::max<std::size_t>(maxCard, card[v]);
    psiOff[v] = static_cast<std::uint32_t>(psi);
    psi += card[v];
    varEdgeBegin[v] = static_cast<std::uint32_t>(edges);
    unaryBegin[v] = static_cast<std::uint32_t>(unaryFactors.size());
    for (std::size_t a : g.factorsOf(v)) {
      if (role[a] == FactorRole::Message) {
        edgeFactor.push_back(static_cast<std::uint32_t>(a));
        edgeVar.push_back(v);
        edgePos.push_back(static_cast<std::uint32_t>(g.factor(a).position(v)));
        ++edges;
      } else {
        unaryFactors.push_back(static_cast<std::uint32_t>(a));
      }
    }
    if (edges >= kMax || psi >= kMax) throw ModelTooLarge("loopy BP: too many edges");
  }
  varEdgeBegin[n] = static_cast<std::uint32_t>(edges);
  psiOff[n] = static_cast<std::uint32_t>(psi);
  unaryBegin[n] = static_cast<std::uint32_t>(unaryFactors.size());

  msgOff.resize(edges + 1);
  std::size_t off = 0;
  for (std::size_t e = 0; e < edges; ++e) {
    msgOff[e] = static_cast<std::uint32_t>(off);
    off += card[edgeVar[e]];
    if (off >= kMax) throw ModelTooLarge("loopy BP: too many message entries");
  }
  msgOff[edges] = static_cast<std::uint32_t>(off);

  factorEdgeBegin.assign(nf + 1, 0);
  std::size_t fe = 0;
  for (std::size_t a = 0; a < nf; ++a) {
    factorEdgeBegin[a] = static_cast<std::uint32_t>(fe);
    if (role[a] == FactorRole::Message) fe += g.factor(a).arity();
  }
  factorEdgeBegin[nf] = static_cast<std::uint32_t>(fe);
  factorEdges.resize(fe);
  for (std::size_t e = 0; e < edges; ++e) factorEdges[factorEdgeBegin[edgeFactor[e]] + edgePos[e]] = static_cast<std::uint32_t>(e);

  tableOff.assign(nf + 1, 0);
  std::size_t t = 0;
  for (std::size_t a = 0; a < nf; ++a) {
    tableOff[a] = t;
    if (role[a] != FactorRole::Constant) t += g.factor(a).size();
  }
  tableOff[nf] = t;
}

void BPLayout::print(std::ostream& os) const {
  os << "BPLayout: " << numVariables() << " variables, " << numFactors() << " factors, " << numEdges()
     << " edges, " << numMessageEntries() << " message entries, max arity " << maxArity << ", max card " << maxCard
     << "\n";
}

}  // namespace loci
