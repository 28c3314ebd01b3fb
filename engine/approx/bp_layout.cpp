#include "engine/approx/bp_layout.h"

#include <algorithm>
#include <limits>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

namespace {

constexpr std::size_t kMax = std::numeric_limits<std::uint32_t>::max();

}  // namespace

BPLayout::BPLayout(const FactorGraph& g) {
  const std::size_t n = g.numVariables(), nf = g.numFactors();
  card.resize(n);
  role.resize(nf);
  for (std::size_t a = 0; a < nf; ++a) {
    const std::size_t k = g.factor(a).arity();
    role[a] = k == 0 ? FactorRole::Constant : k == 1 ? FactorRole::Unary : FactorRole::Message;
    maxArity = std::max(maxArity, k);
    maxTable = std::max(maxTable, g.factor(a).size());
  }
  varEdgeBegin.assign(n, 0);
  varEdgeEnd.assign(n, 0);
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
    varEdgeEnd[v] = static_cast<std::uint32_t>(edges);
    if (edges >= kMax || psi >= kMax) throw ModelTooLarge("loopy BP: too many edges");
  }
  varEdgeCap = varEdgeEnd;
  edges_ = edges;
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

std::vector<BPLayout::EdgeMove> BPLayout::append(const FactorGraph& g) {
  const std::size_t n0 = numVariables(), nf0 = numFactors();
  for (VarId v = static_cast<VarId>(n0); v < g.numVariables(); ++v)
    addVariable(static_cast<std::uint32_t>(g.variable(v).card()));
  // Room first, so that no edge appended here moves: the new edges of each variable.
  std::vector<std::uint32_t> ends;
  for (std::size_t a = nf0; a < g.numFactors(); ++a)
    if (g.factor(a).arity() >= 2)
      for (VarId v : g.factor(a).vars()) ends.push_back(static_cast<std::uint32_t>(v));
  std::sort(ends.begin(), ends.end());
  std::vector<EdgeMove> moves;
  for (std::size_t i = 0; i < ends.size();) {
    const std::uint32_t v = ends[i];
    std::size_t j = i;
    while (j < ends.size() && ends[j] == v) ++j;
    const auto more = static_cast<std::uint32_t>(j - i);
    if (varEdgeEnd[v] + more > varEdgeCap[v]) {
      // Twice what it needs: a variable that keeps growing moves O(log degree) times.
      const EdgeMove m = relocate(v, 2 * (degree(v) + more));
      if (m.count > 0) moves.push_back(m);
    }
    i = j;
  }
  for (std::size_t a = nf0; a < g.numFactors(); ++a) addFactor(g.factor(a));
  return moves;
}

void BPLayout::addVariable(std::uint32_t c) {
  if (psiOff.back() + static_cast<std::size_t>(c) >= kMax) throw ModelTooLarge("loopy BP: too many edges");
  card.push_back(c);
  maxCard = std::max<std::size_t>(maxCard, c);
  psiOff.push_back(psiOff.back() + c);
  unaryBegin.push_back(unaryBegin.back());
  const auto end = static_cast<std::uint32_t>(numSlots());
  varEdgeBegin.push_back(end);
  varEdgeEnd.push_back(end);
  varEdgeCap.push_back(end);
}

void BPLayout::addFactor(const Factor& f) {
  const auto a = static_cast<std::uint32_t>(numFactors());
  const std::size_t k = f.arity();
  role.push_back(k == 0 ? FactorRole::Constant : k == 1 ? FactorRole::Unary : FactorRole::Message);
  maxArity = std::max(maxArity, k);
  maxTable = std::max(maxTable, f.size());
  tableOff.push_back(tableOff.back() + (k == 0 ? 0 : f.size()));
  if (k == 1) {
    // At the end of its variable's list (factor order); the later variables' lists shift.
    const VarId v = f.vars()[0];
    unaryFactors.insert(unaryFactors.begin() + unaryBegin[v + 1], a);
    for (std::size_t w = v + 1; w < unaryBegin.size(); ++w) ++unaryBegin[w];
  }
  if (k < 2) {
    factorEdgeBegin.push_back(factorEdgeBegin.back());
    return;
  }
  for (std::size_t p = 0; p < k; ++p) {
    const VarId v = f.vars()[p];
    const std::uint32_t e = varEdgeEnd[v]++;  // append() made the room
    edgeFactor[e] = a;
    edgePos[e] = static_cast<std::uint32_t>(p);
    factorEdges.push_back(e);
  }
  factorEdgeBegin.push_back(static_cast<std::uint32_t>(factorEdges.size()));
  edges_ += k;
}

void BPLayout::addSlot(std::uint32_t v) {
  if (msgOff.back() + static_cast<std::size_t>(card[v]) >= kMax || numSlots() + 1 >= kMax)
    throw ModelTooLarge("loopy BP: too many message entries");
  edgeFactor.push_back(kFreeSlot);
  edgeVar.push_back(v);
  edgePos.push_back(0);
  msgOff.push_back(msgOff.back() + card[v]);
}

BPLayout::EdgeMove BPLayout::relocate(std::uint32_t v, std::uint32_t room) {
  const EdgeMove m{v, varEdgeBegin[v], static_cast<std::uint32_t>(numSlots()), degree(v)};
  for (std::uint32_t k = 0; k < room; ++k) addSlot(v);
  for (std::uint32_t k = 0; k < m.count; ++k) {
    const std::uint32_t from = m.from + k, to = m.to + k;
    edgeFactor[to] = edgeFactor[from];
    edgePos[to] = edgePos[from];
    factorEdges[factorEdgeBegin[edgeFactor[to]] + edgePos[to]] = to;
    edgeFactor[from] = kFreeSlot;
  }
  holes_ += varEdgeCap[v] - varEdgeBegin[v];
  varEdgeBegin[v] = m.to;
  varEdgeEnd[v] = m.to + m.count;
  varEdgeCap[v] = m.to + room;
  return m;
}

void BPLayout::print(std::ostream& os) const {
  os << "BPLayout: " << numVariables() << " variables, " << numFactors() << " factors, " << numEdges()
     << " edges (" << numSlots() << " slots), " << numMessageEntries() << " message entries, max arity " << maxArity
     << ", max card " << maxCard << "\n";
}

}  // namespace loci
