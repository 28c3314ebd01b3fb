#include "engine/io/bayes_net_builder.h"

#include <cmath>

#include "engine/io/bayes_net_structure.h"
#include "engine/io/positioned_format_error.h"

namespace loci {

namespace {
constexpr std::size_t kMaxTable = std::size_t{1} << 40;
constexpr std::size_t kDefaultRow = static_cast<std::size_t>(-1);
}  // namespace

void BayesNetBuilder::fail(TextPosition at, const std::string& what) const {
  throw PositionedFormatError(file_, at.line, at.column, what);
}

void BayesNetBuilder::charge(double bytes, const std::string& what, TextPosition at) {
  charged_ += bytes;
  if (charged_ > static_cast<double>(limits_.maxMemoryBytes))
    fail(at, what + " would take the model past the memory budget of " + std::to_string(limits_.maxMemoryBytes) +
                 " bytes (raise it with --max-model-memory)");
}

void BayesNetBuilder::addVariable(const std::string& name, std::vector<std::string> states, TextPosition at) {
  if (name.empty()) fail(at, "a variable has an empty name");
  if (const auto v = g_.find(name))
    fail(at, "variable '" + name + "' is declared twice (first on line " + std::to_string(declaredAt_[*v].line) + ")");
  if (states.empty()) fail(at, "variable '" + name + "' has no states");
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].empty()) fail(at, "variable '" + name + "' has an empty state name");
    for (std::size_t j = 0; j < i; ++j)
      if (states[j] == states[i]) fail(at, "variable '" + name + "' lists state '" + states[i] + "' twice");
  }
  charge(64.0 + 32.0 * static_cast<double>(states.size()), "variable '" + name + "'", at);
  g_.addVariable(Variable(name, std::move(states)));
  declaredAt_.push_back(at);
}

VarId BayesNetBuilder::variable(std::string_view name, TextPosition at, const char* role) const {
  const auto v = g_.find(std::string(name));
  if (!v) fail(at, std::string(role) + " '" + std::string(name) + "' is not a declared variable");
  return *v;
}

std::size_t BayesNetBuilder::state(VarId v, std::string_view name, TextPosition at) const {
  const auto s = g_.variable(v).stateIndex(std::string(name));
  if (!s) fail(at, "'" + std::string(name) + "' is not a state of variable '" + g_.variable(v).name() + "'");
  return *s;
}

std::size_t BayesNetBuilder::beginCpt(VarId child, std::vector<VarId> parents, TextPosition at) {
  const std::string& name = g_.variable(child).name();
  if (const auto it = cptOf_.find(child); it != cptOf_.end())
    fail(at, "variable '" + name + "' has a second probability table (the first is on line " +
                 std::to_string(cpts_[it->second].at.line) + ")");
  Cpt c;
  c.child = child;
  for (std::size_t i = 0; i < parents.size(); ++i) {
    if (parents[i] == child) fail(at, "variable '" + name + "' is its own parent");
    for (std::size_t j = 0; j < i; ++j)
      if (parents[j] == parents[i])
        fail(at, "variable '" + name + "' lists parent '" + g_.variable(parents[i]).name() + "' twice");
    const std::size_t card = g_.variable(parents[i]).card();
    if (c.rows > kMaxTable / card) fail(at, "the table of '" + name + "' is too large (more than " + std::to_string(kMaxTable) + " entries)");
    c.rows *= card;
  }
  const std::size_t card = g_.variable(child).card();
  if (c.rows > kMaxTable / card) fail(at, "the table of '" + name + "' is too large (more than " + std::to_string(kMaxTable) + " entries)");
  charge(8.125 * static_cast<double>(c.rows * card),
         "the table of '" + name + "' (" + std::to_string(c.rows * card) + " entries)", at);
  c.parents = std::move(parents);
  c.values.assign(c.rows * card, 0.0);
  c.set.assign(c.rows, false);
  c.at = at;
  cptOf_.emplace(child, cpts_.size());
  cpts_.push_back(std::move(c));
  return cpts_.size() - 1;
}

std::string BayesNetBuilder::rowName(const Cpt& c, std::size_t row) const {
  if (row == kDefaultRow) return "the default row";
  if (c.parents.empty()) return "its table";
  std::vector<std::size_t> st(c.parents.size());
  for (std::size_t i = c.parents.size(); i-- > 0;) {
    const std::size_t card = g_.variable(c.parents[i]).card();
    st[i] = row % card;
    row /= card;
  }
  std::string s = "the row (";
  for (std::size_t i = 0; i < st.size(); ++i) {
    const Variable& p = g_.variable(c.parents[i]);
    s += (i ? ", " : "") + p.name() + "=" + p.states()[st[i]];
  }
  return s + ")";
}

void BayesNetBuilder::checkRow(const Cpt& c, std::size_t row, std::span<const double> probs, TextPosition at) const {
  const std::string& name = g_.variable(c.child).name();
  const std::size_t card = g_.variable(c.child).card();
  if (probs.size() != card)
    fail(at, "the probability of '" + name + "': " + rowName(c, row) + " has " + std::to_string(probs.size()) +
                 " values, '" + name + "' has " + std::to_string(card) + " states");
  double sum = 0;
  for (double p : probs) {
    if (!(p >= 0.0) || !std::isfinite(p))
      fail(at, "the probability of '" + name + "': " + rowName(c, row) + " has a negative or non-finite value");
    sum += p;
  }
  if (std::abs(sum - 1.0) > kCptTolerance)
    fail(at, "the probability of '" + name + "': " + rowName(c, row) + " sums to " + shortestDouble(sum) +
                 ", not 1 (tolerance " + shortestDouble(kCptTolerance) + ")");
}

void BayesNetBuilder::setRow(std::size_t cpt, std::span<const std::size_t> parentStates, std::span<const double> probs,
                             TextPosition at) {
  Cpt& c = cpts_[cpt];
  std::size_t row = 0;
  for (std::size_t i = 0; i < c.parents.size(); ++i) row = row * g_.variable(c.parents[i]).card() + parentStates[i];
  if (c.set[row])
    fail(at, "the probability of '" + g_.variable(c.child).name() + "': " + rowName(c, row) + " is given twice");
  checkRow(c, row, probs, at);
  std::copy(probs.begin(), probs.end(), c.values.begin() + static_cast<std::ptrdiff_t>(row * probs.size()));
  c.set[row] = true;
}

void BayesNetBuilder::setTable(std::size_t cpt, std::span<const double> values, bool childFastest, TextPosition at) {
  Cpt& c = cpts_[cpt];
  const std::size_t card = g_.variable(c.child).card();
  if (values.size() != c.values.size())
    fail(at, "the table of '" + g_.variable(c.child).name() + "' has " + std::to_string(values.size()) +
                 " values, its variables need " + std::to_string(c.values.size()));
  std::vector<double> row(card);
  for (std::size_t r = 0; r < c.rows; ++r) {
    for (std::size_t s = 0; s < card; ++s) row[s] = childFastest ? values[r * card + s] : values[s * c.rows + r];
    if (c.set[r])
      fail(at, "the probability of '" + g_.variable(c.child).name() + "': " + rowName(c, r) + " is given twice");
    checkRow(c, r, row, at);
    std::copy(row.begin(), row.end(), c.values.begin() + static_cast<std::ptrdiff_t>(r * card));
    c.set[r] = true;
  }
}

void BayesNetBuilder::setDefault(std::size_t cpt, std::span<const double> probs, TextPosition at) {
  Cpt& c = cpts_[cpt];
  if (c.fallback) fail(at, "the probability of '" + g_.variable(c.child).name() + "' has a second default row");
  checkRow(c, kDefaultRow, probs, at);
  c.fallback.emplace(probs.begin(), probs.end());
}

void BayesNetBuilder::checkAcyclic() const {
  // Kahn's algorithm over parent -> child edges.
  const std::size_t n = g_.numVariables();
  std::vector<std::size_t> pending(n, 0);
  std::vector<std::vector<VarId>> children(n);
  for (const Cpt& c : cpts_) {
    pending[c.child] = c.parents.size();
    for (VarId p : c.parents) children[p].push_back(c.child);
  }
  std::vector<VarId> ready;
  for (VarId v = 0; v < n; ++v)
    if (pending[v] == 0) ready.push_back(v);
  std::size_t seen = 0;
  while (!ready.empty()) {
    const VarId v = ready.back();
    ready.pop_back();
    ++seen;
    for (VarId c : children[v])
      if (--pending[c] == 0) ready.push_back(c);
  }
  if (seen == n) return;
  for (const Cpt& c : cpts_)
    if (pending[c.child] > 0)
      fail(c.at, "the parents form a directed cycle through '" + g_.variable(c.child).name() +
                     "' (a Bayesian network is acyclic)");
}

FactorGraph BayesNetBuilder::finish(TextPosition end) {
  if (g_.numVariables() == 0) fail(end, "the network declares no variable");
  for (VarId v = 0; v < g_.numVariables(); ++v)
    if (!cptOf_.count(v)) fail(declaredAt_[v], "variable '" + g_.variable(v).name() + "' has no probability table");
  for (Cpt& c : cpts_) {
    const std::size_t card = g_.variable(c.child).card();
    for (std::size_t r = 0; r < c.rows; ++r) {
      if (c.set[r]) continue;
      if (!c.fallback)
        fail(c.at, "the probability of '" + g_.variable(c.child).name() + "': " + rowName(c, r) +
                       " is missing (and there is no default row)");
      std::copy(c.fallback->begin(), c.fallback->end(), c.values.begin() + static_cast<std::ptrdiff_t>(r * card));
    }
  }
  checkAcyclic();
  FactorGraph out = g_;
  for (Cpt& c : cpts_) {
    // The child fastest, then the parents with the last one fastest: (child, p_k, ..., p_1).
    std::vector<VarId> vars{c.child};
    vars.insert(vars.end(), c.parents.rbegin(), c.parents.rend());
    std::vector<std::size_t> cards;
    for (VarId v : vars) cards.push_back(g_.variable(v).card());
    out.addFactor(Factor(std::move(vars), std::move(cards), std::move(c.values)));
  }
  return out;
}

}  // namespace loci
