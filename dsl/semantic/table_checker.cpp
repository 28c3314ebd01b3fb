#include "dsl/semantic/table_checker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace loci::dsl {

std::optional<double> knownNumber(const Model& m, const ParameterSet* params, const Value& value) {
  const Value* named = &value;
  // A constant may name a constant (declared before it): follow the chain in a loop.
  while (named->kind == Value::Kind::Name) {
    auto it = m.constants.find(named->text);
    if (it == m.constants.end())
      throw SemanticError(named->pos, "unknown name '" + named->text + "': no constant of that name",
                          m.source(named->pos.file));
    named = &it->second.value;
  }
  const Value& v = *named;
  if (v.kind == Value::Kind::Number) return v.number;
  if (!params) return std::nullopt;
  if (v.text.find('{') != std::string::npos) return std::nullopt;  // depends on a binding
  auto x = params->lookup(v.text);
  if (!x && v.hasFallback) return v.number;
  if (!x)
    throw SemanticError(v.pos, "unknown parameter '" + v.text + "': " + params->explainMissing(v.text), m.source(v.pos.file));
  return x;
}

std::string cptRowSumProblem(const Entry& e, double sum) {
  if (!(std::abs(sum - 1.0) > 1e-6)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", sum);
  return "unnormalised cpt row " + (e.key.empty() ? std::string() : joinKey(e.key) + " ") + "sums to " + buf + ", not 1";
}

void TableChecker::fail(const SourcePos& pos, const std::string& msg) const {
  throw SemanticError(pos, msg, m_.source(pos.file));
}

void TableChecker::check(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                         const std::vector<const VarDecl*>& parents) const {
  const bool single = f.kind != FactorDecl::Kind::Potential;
  if (single && children.size() != 1)
    fail(f.pos, "wrong table shape: a " + toString(f.kind) + " has one child variable, given " + std::to_string(children.size()));
  if (f.entries.empty()) fail(f.pos, "wrong table shape: " + toString(f.kind) + " '" + f.name + "' has no entries");
  std::vector<const VarDecl*> all = children;
  all.insert(all.end(), parents.begin(), parents.end());
  configurations(f, all);  // first: every check below may walk the table
  switch (f.kind) {
    case FactorDecl::Kind::Cpt: checkCpt(f, children, parents); break;
    case FactorDecl::Kind::Poisson: checkPoisson(f, children, parents); break;
    case FactorDecl::Kind::Function: checkFunction(f, children, parents); break;
    case FactorDecl::Kind::Potential: checkPotential(f, children, parents); break;
  }
  checkStateParameters(f, all);
}

std::size_t TableChecker::configurations(const FactorDecl& f, const std::vector<const VarDecl*>& vars) const {
  std::size_t n = 1;
  for (const auto* v : vars)
    if (__builtin_mul_overflow(n, card(*v), &n) || n > limits_.maxTableEntries)
      fail(f.pos, "table of " + toString(f.kind) + " '" + f.name + "' has more than the limit of " +
                      std::to_string(limits_.maxTableEntries) + " entries (DslLimits::maxTableEntries)");
  return n;
}

void TableChecker::checkCpt(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                            const std::vector<const VarDecl*>& parents) const {
  const std::size_t c = card(*children[0]);
  if (parents.empty() && f.entries.size() == 1 && f.entries[0].key.empty()) {
    // A prior: one unkeyed row.
  } else {
    for (const auto& e : f.entries)
      if (e.key.empty()) fail(e.pos, "wrong table shape: each row of a cpt with parents needs a key of parent states");
    checkKeys(f, parents, true);
  }
  for (const auto& e : f.entries) {
    if (e.values.size() != c)
      fail(e.pos, "wrong table shape: row has " + std::to_string(e.values.size()) + " value" +
                      (e.values.size() == 1 ? "" : "s") + ", '" + children[0]->name + "' has " +
                      std::to_string(c) + " states");
    checkRow(e, true);
  }
}

void TableChecker::checkPoisson(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                                const std::vector<const VarDecl*>& parents) const {
  const auto& d = m_.domains.at(children[0]->domain);
  if (!d.isRange || d.lo != 0)
    fail(f.children[0].pos, "type mismatch: a poisson child needs a count domain 0..N, '" + children[0]->name +
                                "' has domain " + d.name);
  if (!(parents.empty() && f.entries.size() == 1 && f.entries[0].key.empty())) checkKeys(f, parents, true);
  for (const auto& e : f.entries) {
    if (e.values.size() != 1)
      fail(e.pos, "wrong table shape: a poisson entry holds one rate lambda, given " + std::to_string(e.values.size()));
    auto x = number(e.values[0]);
    if (x && !(std::isfinite(*x) && *x >= 0.0)) fail(e.values[0].pos, "poisson rate must be finite and >= 0");
  }
}

void TableChecker::checkFunction(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                                 const std::vector<const VarDecl*>& parents) const {
  if (!(parents.empty() && f.entries.size() == 1 && f.entries[0].key.empty())) checkKeys(f, parents, true);
  const auto& states = m_.domains.at(children[0]->domain).states;
  for (const auto& e : f.entries) {
    if (e.values.size() != 1)
      fail(e.pos, "wrong table shape: a function entry holds one state of '" + children[0]->name + "'");
    const std::string s = stateName(e.values[0]);
    if (std::find(states.begin(), states.end(), s) == states.end())
      fail(e.values[0].pos, "unknown state '" + s + "' of domain " + children[0]->domain);
  }
}

void TableChecker::checkPotential(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                                  const std::vector<const VarDecl*>& parents) const {
  std::vector<const VarDecl*> all = children;
  all.insert(all.end(), parents.begin(), parents.end());
  const std::size_t configs = configurations(f, all);
  if (f.entries.size() == 1 && f.entries[0].key.empty()) {
    if (f.entries[0].values.size() != configs)
      fail(f.entries[0].pos, "wrong table shape: potential '" + f.name + "' needs " + std::to_string(configs) +
                                 " values, given " + std::to_string(f.entries[0].values.size()));
  } else {
    for (const auto& e : f.entries) {
      if (e.key.empty()) fail(e.pos, "wrong table shape: each entry of a keyed potential needs a key");
      if (e.values.size() != 1)
        fail(e.pos, "wrong table shape: a keyed potential entry holds one value, given " + std::to_string(e.values.size()));
    }
    checkKeys(f, all, true);
  }
  for (const auto& e : f.entries)
    for (const auto& v : e.values) {
      auto x = number(v);
      if (x && !(std::isfinite(*x) && *x >= 0.0)) fail(v.pos, "potential values must be finite and >= 0");
    }
}

void TableChecker::checkKeys(const FactorDecl& f, const std::vector<const VarDecl*>& vars, bool allowDefault) const {
  const std::size_t configs = configurations(f, vars);
  std::set<std::vector<std::string>> seen;
  bool hasDefault = false;
  for (const auto& e : f.entries) {
    if (e.key.size() == 1 && e.key[0] == "default") {
      if (!allowDefault) fail(e.pos, "wrong table shape: a " + toString(f.kind) + " takes no default entry");
      if (hasDefault) fail(e.pos, "duplicate definition of the default entry");
      hasDefault = true;
      continue;
    }
    if (e.key.size() != vars.size())
      fail(e.pos, "wrong table shape: key " + joinKey(e.key) + " has " + std::to_string(e.key.size()) +
                      " state" + (e.key.size() == 1 ? "" : "s") + ", expected one for each of " +
                      std::to_string(vars.size()) + " variable" + (vars.size() == 1 ? "" : "s"));
    for (std::size_t i = 0; i < vars.size(); ++i) {
      const auto& states = m_.domains.at(vars[i]->domain).states;
      if (std::find(states.begin(), states.end(), e.key[i]) == states.end())
        fail(e.pos, "unknown state '" + e.key[i] + "' of domain " + vars[i]->domain + " (variable '" +
                        vars[i]->name + "')");
    }
    if (!seen.insert(e.key).second) fail(e.pos, "duplicate definition of entry " + joinKey(e.key));
  }
  if (!hasDefault && seen.size() != configs) {
    // Name the first missing configuration.
    std::vector<std::size_t> idx(vars.size(), 0);
    for (std::size_t n = 0; n < configs; ++n) {
      std::vector<std::string> key;
      for (std::size_t i = 0; i < vars.size(); ++i) key.push_back(m_.domains.at(vars[i]->domain).states[idx[i]]);
      if (!seen.count(key))
        fail(f.pos, "wrong table shape: " + toString(f.kind) + " '" + f.name + "' has no entry for " +
                        joinKey(key) + (allowDefault ? " and no default" : ""));
      for (std::size_t i = vars.size(); i-- > 0;) {
        if (++idx[i] < card(*vars[i])) break;
        idx[i] = 0;
      }
    }
  }
}

void TableChecker::checkStateParameters(const FactorDecl& f, const std::vector<const VarDecl*>& vars) const {
  if (!params_) return;
  for (const auto& e : f.entries)
    for (const auto& v : e.values) {
      if (v.kind != Value::Kind::Param || v.hasFallback) continue;
      std::vector<std::size_t> refs;  // 0-based table positions, in path order
      std::vector<std::string> pieces{""};
      bool onlyStates = true;
      for (std::size_t i = 0; i < v.text.size(); ++i) {
        if (v.text[i] != '{') {
          pieces.back() += v.text[i];
          continue;
        }
        const auto close = v.text.find('}', i);
        if (close == std::string::npos) fail(v.pos, "unclosed '{' in parameter path '" + v.text + "'");
        const std::string in = v.text.substr(i + 1, close - i - 1);
        const std::string digits = in.size() > 1 && in[0] == '$' ? in.substr(1) : "";
        if (digits.empty() || digits.size() > 3 || digits.find_first_not_of("0123456789") != std::string::npos) {
          onlyStates = false;
          break;
        }
        const std::size_t k = std::stoul(digits);
        if (k == 0 || k > vars.size())
          fail(v.pos, "'{$" + digits + "}' in parameter path '" + v.text + "': the table has " +
                          std::to_string(vars.size()) + " variables");
        refs.push_back(k - 1);
        pieces.emplace_back();
        i = close;
      }
      if (!onlyStates || refs.empty()) continue;
      std::vector<std::size_t> idx(refs.size(), 0);
      for (;;) {
        std::string path = pieces[0];
        for (std::size_t r = 0; r < refs.size(); ++r)
          path += m_.domains.at(vars[refs[r]]->domain).states[idx[r]] + pieces[r + 1];
        if (!params_->lookup(path)) fail(v.pos, "unknown parameter '" + path + "': " + params_->explainMissing(path));
        std::size_t r = 0;
        for (; r < refs.size(); ++r) {
          if (++idx[r] < m_.domains.at(vars[refs[r]]->domain).states.size()) break;
          idx[r] = 0;
        }
        if (r == refs.size()) break;
      }
    }
}

std::string TableChecker::stateName(const Value& v) const {
  if (v.kind == Value::Kind::Number) {
    if (v.number != std::floor(v.number)) fail(v.pos, "unknown state '" + std::to_string(v.number) + "'");
    return std::to_string(static_cast<long>(v.number));
  }
  return v.text;
}

void TableChecker::checkRow(const Entry& e, bool normalised) const {
  double sum = 0.0;
  bool known = true;
  for (const auto& v : e.values) {
    auto x = number(v);
    if (!x) {
      known = false;
      continue;
    }
    if (!(std::isfinite(*x) && *x >= 0.0 && *x <= 1.0))
      fail(v.pos, "cpt entries are probabilities in [0, 1]");
    sum += *x;
  }
  if (!normalised || !known) return;
  const std::string problem = cptRowSumProblem(e, sum);
  if (!problem.empty()) fail(e.pos, problem);
}

}  // namespace loci::dsl
