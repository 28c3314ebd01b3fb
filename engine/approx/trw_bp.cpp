#include "engine/approx/trw_bp.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <ostream>
#include <utility>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"
#include "engine/base/stopwatch.h"
#include "engine/graph/arc_consistency.h"
#include "engine/graph/hidden_variable_encoding.h"
#include "engine/graph/pairwise_log_model.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// log sum exp of x[0..n); -inf when every entry is.
double logSumExp(const double* x, std::size_t n) {
  const double mx = *std::max_element(x, x + n);
  if (mx == kNegInf) return kNegInf;
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += std::exp(x[i] - mx);
  return mx + std::log(s);
}

// Entropy and expectation of `logValue` under the normalised log distribution lb.
void entropyAndMean(const double* lb, const double* logValue, std::size_t n, double& entropy, double& mean) {
  entropy = mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (lb[i] == kNegInf) continue;  // 0 log 0 = 0, and 0 * theta = 0 even where theta = -inf
    const double b = std::exp(lb[i]);
    entropy -= b * lb[i];
    mean += b * logValue[i];
  }
}

// Union-find over variables for Kruskal.
struct Forest {
  std::vector<std::uint32_t> parent;
  explicit Forest(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t root(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  bool join(std::uint32_t a, std::uint32_t b) {
    a = root(a);
    b = root(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

}  // namespace

TreeReweightedBP::TreeReweightedBP(const FactorGraph& g, const Evidence& e, Params p) : p_(p) {
  for (const Variable& v : g.variables()) names_.push_back(v.name());
  LOCI_REQUIRE(p_.damping >= 0.0 && p_.damping < 1.0, "trw: damping must be in [0, 1)");
  LOCI_REQUIRE(p_.tolerance > 0.0, "trw: the tolerance must be positive");
  LOCI_REQUIRE(p_.spanningTrees >= 1, "trw: at least one spanning tree is needed for the edge appearance probabilities");
  // Factors of arity > 2 become hidden variables (hidden_variable_encoding.h): the
  // encoding has the same Z and marginals, so its TRW bound bounds g's log Z.
  zeroReason_ = zeroProbabilityReason(g, e);
  std::optional<HiddenVariableEncoding> encoded;
  try {
    encoded.emplace(e.empty() ? g : condition(g, e));
  } catch (const InconsistentEvidence& x) {
    inconsistent(x.what());
  }
  encoded_ = encoded->graph();
  original_ = encoded->numOriginalVariables();
  for (VarId h = static_cast<VarId>(original_); h < encoded_.numVariables(); ++h)
    names_.push_back(encoded_.variable(h).name());
  buildPairwise(encoded_);
  sampleAppearance();
}

void TreeReweightedBP::buildPairwise(const FactorGraph& gc) {
  const std::size_t n = gc.numVariables();
  PairwiseLogModel pm(gc, "trw");
  card_ = std::move(pm.card);
  psiOff_ = std::move(pm.psiOff);
  logPsi_ = std::move(pm.logPsi);
  thetaOff_ = std::move(pm.thetaOff);
  theta_ = std::move(pm.theta);
  logConstant_ = pm.logConstant;
  for (const PairwiseLogModel::Edge& e : pm.edges) edges_.push_back(Edge{e.u, e.v, 1.0});
  slots_.assign(n, {});
  msgU_.resize(edges_.size());
  msgV_.resize(edges_.size());
  std::size_t off = 0;
  for (std::uint32_t k = 0; k < edges_.size(); ++k) {
    slots_[edges_[k].u].push_back(Slot{k, true});
    slots_[edges_[k].v].push_back(Slot{k, false});
    msgU_[k] = off;
    off += card_[edges_[k].u];
    msgV_[k] = off;
    off += card_[edges_[k].v];
  }
  // Uniform messages, normalised to LSE 0.
  msg_.assign(off, 0.0);
  for (std::uint32_t k = 0; k < edges_.size(); ++k) {
    std::fill_n(msg_.begin() + msgU_[k], card_[edges_[k].u], -std::log(double(card_[edges_[k].u])));
    std::fill_n(msg_.begin() + msgV_[k], card_[edges_[k].v], -std::log(double(card_[edges_[k].v])));
  }
}

void TreeReweightedBP::sampleAppearance() {
  const std::size_t m = edges_.size();
  if (m == 0) return;
  SeededRandom rng(p_.seed);
  std::vector<std::size_t> count(m, 0);
  std::size_t trees = 0;
  std::vector<std::uint32_t> order(m);
  // One minimum spanning forest under random weights (a shuffled Kruskal), `first` first.
  auto addTree = [&](std::uint32_t first) {
    std::iota(order.begin(), order.end(), 0u);
    rng.shuffle(order);
    // Consistency edges (a hidden end, v >= original_) first (see the header).
    std::stable_partition(order.begin(), order.end(), [&](std::uint32_t k) { return edges_[k].v >= original_; });
    Forest forest(card_.size());
    if (first < m && forest.join(edges_[first].u, edges_[first].v)) ++count[first];
    for (std::uint32_t k : order)
      if (k != first && forest.join(edges_[k].u, edges_[k].v)) ++count[k];
    ++trees;
  };
  for (std::size_t t = 0; t < p_.spanningTrees; ++t) addTree(static_cast<std::uint32_t>(m));
  for (std::uint32_t k = 0; k < m; ++k)
    if (count[k] == 0) addTree(k);
  for (std::uint32_t k = 0; k < m; ++k) edges_[k].rho = double(count[k]) / double(trees);
}

void TreeReweightedBP::cavity(VarId w, std::uint32_t e, std::vector<double>& out) const {
  const std::size_t c = card_[w];
  out.assign(logPsi_.begin() + psiOff_[w], logPsi_.begin() + psiOff_[w] + c);
  for (const Slot& s : slots_[w]) {
    const double* m = msg_.data() + (s.isU ? msgU_[s.edge] : msgV_[s.edge]);
    const double w8 = s.edge == e ? edges_[e].rho - 1.0 : edges_[s.edge].rho;
    for (std::size_t x = 0; x < c; ++x) out[x] = m[x] == kNegInf ? kNegInf : out[x] + w8 * m[x];
  }
}

double TreeReweightedBP::updateMessage(std::uint32_t e, bool intoU) {
  const Edge& ed = edges_[e];
  const VarId from = intoU ? ed.v : ed.u, to = intoU ? ed.u : ed.v;
  cavity(from, e, cav_);
  const std::size_t cf = card_[from], ct = card_[to];
  const double* t = theta_.data() + thetaOff_[e];
  const double inv = 1.0 / ed.rho;
  out_.assign(ct, 0.0);
  std::vector<double>& terms = terms_;
  terms.resize(cf);
  for (std::size_t xt = 0; xt < ct; ++xt) {
    for (std::size_t xf = 0; xf < cf; ++xf) {
      const double th = intoU ? t[xt * cf + xf] : t[xf * ct + xt];
      terms[xf] = (th == kNegInf || cav_[xf] == kNegInf) ? kNegInf : th * inv + cav_[xf];
    }
    out_[xt] = logSumExp(terms.data(), cf);
  }
  double* m = msg_.data() + (intoU ? msgU_[e] : msgV_[e]);
  double z = logSumExp(out_.data(), ct);
  if (z == kNegInf) inconsistent("the message into " + names_[to] + " is zero");
  for (double& x : out_) x -= z;
  if (p_.damping > 0.0) {
    for (std::size_t x = 0; x < ct; ++x)
      out_[x] = (out_[x] == kNegInf || m[x] == kNegInf) ? kNegInf
                                                         : (1.0 - p_.damping) * out_[x] + p_.damping * m[x];
    z = logSumExp(out_.data(), ct);
    if (z == kNegInf) inconsistent("the message into " + names_[to] + " is zero");
    for (double& x : out_) x -= z;
  }
  double diff = 0.0;
  for (std::size_t x = 0; x < ct; ++x) {
    diff = std::max(diff, std::abs(std::exp(out_[x]) - std::exp(m[x])));
    m[x] = out_[x];
  }
  return diff;
}

double TreeReweightedBP::pass() {
  double mx = 0.0;
  for (VarId v = 0; v < card_.size(); ++v)
    for (const Slot& s : slots_[v]) mx = std::max(mx, updateMessage(s.edge, s.isU));
  return mx;
}

InferenceResult TreeReweightedBP::run() {
  const Stopwatch clock;
  InferenceResult r;
  r.method = "trw";
  r.stop = StopReason::IterationLimit;
  if (logConstant_ == kNegInf) inconsistent("a constant factor is zero");
  if (edges_.empty()) {
    r.stop = StopReason::Converged;
  }
  while (!edges_.empty() && r.iterations < p_.maxIterations) {
    if (clock.seconds() >= p_.maxSeconds) {
      r.stop = StopReason::TimeLimit;
      break;
    }
    r.maxDiff = pass();
    ++r.iterations;
    r.updates += 2 * edges_.size();
    if (r.maxDiff <= p_.tolerance) {
      r.stop = StopReason::Converged;
      break;
    }
  }
  fillResult(r);
  // Arc consistency on the encoding is generalised arc consistency on the model.
  if (ArcConsistency::anyZero(r.marginals)) r.underflow = ArcConsistency::keptZeros(ArcConsistency::run(encoded_), r.marginals);
  r.seconds = clock.seconds();
  return r;
}

double TreeReweightedBP::logBelief(VarId v, std::vector<double>& out) const {
  const std::size_t c = card_[v];
  out.assign(logPsi_.begin() + psiOff_[v], logPsi_.begin() + psiOff_[v] + c);
  for (const Slot& s : slots_[v]) {
    const double* m = msg_.data() + (s.isU ? msgU_[s.edge] : msgV_[s.edge]);
    for (std::size_t x = 0; x < c; ++x) out[x] = m[x] == kNegInf ? kNegInf : out[x] + edges_[s.edge].rho * m[x];
  }
  const double z = logSumExp(out.data(), c);
  if (z == kNegInf) inconsistent("the belief of " + names_[v] + " is zero");
  for (double& x : out) x -= z;
  return z;
}

// Marginals and the TRW bound (see the header) from the current messages.
void TreeReweightedBP::fillResult(InferenceResult& r) const {
  const std::size_t n = card_.size();
  double logZ = logConstant_;
  std::vector<double> lb, cu, cv, pair;
  r.marginals.resize(original_);  // the hidden variables' beliefs are not reported
  for (VarId v = 0; v < n; ++v) {
    logBelief(v, lb);
    double h = 0.0, mean = 0.0;
    entropyAndMean(lb.data(), logPsi_.data() + psiOff_[v], card_[v], h, mean);
    double rhoSum = 0.0;
    for (const Slot& s : slots_[v]) rhoSum += edges_[s.edge].rho;
    logZ += mean + (1.0 - rhoSum) * h;
    if (v >= original_) continue;
    r.marginals[v].resize(card_[v]);
    for (std::size_t x = 0; x < card_[v]; ++x) r.marginals[v][x] = std::exp(lb[x]);
  }
  for (std::uint32_t k = 0; k < edges_.size(); ++k) {
    const Edge& ed = edges_[k];
    cavity(ed.u, k, cu);
    cavity(ed.v, k, cv);
    const std::size_t nu = card_[ed.u], nv = card_[ed.v];
    const double* t = theta_.data() + thetaOff_[k];
    pair.resize(nu * nv);
    for (std::size_t xu = 0; xu < nu; ++xu)
      for (std::size_t xv = 0; xv < nv; ++xv) {
        const double th = t[xu * nv + xv];
        pair[xu * nv + xv] = (th == kNegInf || cu[xu] == kNegInf || cv[xv] == kNegInf) ? kNegInf
                                                                                        : th / ed.rho + cu[xu] + cv[xv];
      }
    const double z = logSumExp(pair.data(), pair.size());
    if (z == kNegInf) inconsistent("the pair belief of " + names_[ed.u] + ", " + names_[ed.v] + " is zero");
    for (double& x : pair) x -= z;
    double h = 0.0, mean = 0.0;
    entropyAndMean(pair.data(), t, pair.size(), h, mean);
    logZ += mean + ed.rho * h;
  }
  r.logZ = logZ;
}

void TreeReweightedBP::inconsistent(const std::string& where) const {
  throw InconsistentEvidence("trw: " + where + ": " + zeroReason_);
}

void TreeReweightedBP::print(std::ostream& os) const {
  os << "TreeReweightedBP: " << original_ << " variables (" << card_.size() - original_ << " hidden), " << edges_.size() << " edges, damping " << p_.damping
     << ", tolerance " << p_.tolerance << ", " << p_.spanningTrees << " spanning trees\n";
  for (const Edge& e : edges_)
    os << "  " << names_[e.u] << " -- " << names_[e.v] << "  rho " << e.rho << "\n";
}

}  // namespace loci
