// The semantic pass. Checks run in declaration order; the first problem throws.
#include "dsl/semantic/semantic.h"

#include <cmath>
#include <functional>
#include <set>

namespace loci::dsl {

const std::string& Model::source(const std::string& file) const {
  static const std::string none;
  auto it = program.sources.find(file);
  return it == program.sources.end() ? none : it->second;
}

namespace {

using Scope = std::map<std::string, std::string>;  // bound variable -> type

std::string joinStates(const std::vector<std::string>& key) {
  std::string s = "(";
  for (std::size_t i = 0; i < key.size(); ++i) s += (i ? ", " : "") + key[i];
  return s + ")";
}

class Checker {
 public:
  Checker(Model& m, const ParameterSet* params) : m_(m), params_(params) {}

  [[noreturn]] void fail(const SourcePos& pos, const std::string& msg) const {
    throw SemanticError(pos, msg, m_.source(pos.file));
  }

  void declare(const std::string& name, const SourcePos& pos, const std::string& what) {
    auto [it, fresh] = names_.emplace(name, pos);
    if (!fresh) fail(pos, "duplicate definition of " + what + " '" + name + "' (first defined at " + it->second.str() + ")");
  }

  void requireType(const std::string& type, const SourcePos& pos, const std::string& context) const {
    if (!m_.types.count(type)) fail(pos, context + " over undeclared type '" + type + "'");
  }

  Scope bind(const std::vector<Binder>& binders, Scope scope, const std::string& context) const {
    std::set<std::string> here;
    for (const auto& b : binders) {
      requireType(b.type, b.pos, context);
      if (!here.insert(b.var).second) fail(b.pos, "duplicate definition of variable '" + b.var + "'");
      scope[b.var] = b.type;
    }
    return scope;
  }

  // Checks the arguments of a template or relation atom against its declared types.
  void checkArgs(const Atom& a, const std::vector<std::string>& types, const Scope& scope, const std::string& what) const {
    if (a.args.size() != types.size()) {
      fail(a.pos, "wrong arity: " + what + " '" + a.name + "' takes " + std::to_string(types.size()) +
                      " argument" + (types.size() == 1 ? "" : "s") + ", given " + std::to_string(a.args.size()));
    }
    for (std::size_t i = 0; i < a.args.size(); ++i) {
      auto it = scope.find(a.args[i]);
      if (it == scope.end()) fail(a.pos, "unknown name '" + a.args[i] + "': not a bound variable");
      if (it->second != types[i]) {
        fail(a.pos, "type mismatch: argument " + std::to_string(i + 1) + " of '" + a.name + "' is " + types[i] +
                        ", '" + a.args[i] + "' is " + it->second);
      }
    }
  }

  std::vector<std::string> paramTypes(const VarDecl& v) const {
    std::vector<std::string> t;
    for (const auto& b : v.params) t.push_back(b.type);
    return t;
  }

  // A template atom (in a factor scope, evidence target, or formula).
  const VarDecl& templateAtom(const Atom& a, const Scope& scope) const {
    auto it = m_.variables.find(a.name);
    if (it == m_.variables.end()) {
      if (m_.relations.count(a.name)) fail(a.pos, "'" + a.name + "' is a relation, not a variable template");
      fail(a.pos, "unknown name '" + a.name + "': no variable template of that name");
    }
    checkArgs(a, paramTypes(it->second), scope, "variable template");
    return it->second;
  }

  // condition: only relations and comparisons of instances (known at grounding time).
  void formula(const Formula& f, const Scope& scope, bool condition) const {
    using K = Formula::Kind;
    switch (f.kind) {
      case K::True:
      case K::False: return;
      case K::Atom: {
        auto rel = m_.relations.find(f.atom.name);
        if (rel != m_.relations.end()) {
          checkArgs(f.atom, rel->second.types, scope, "relation");
          return;
        }
        if (condition) {
          if (m_.variables.count(f.atom.name))
            fail(f.atom.pos, "a condition may test only relations and compare instances; '" + f.atom.name +
                                 "' is a variable template");
          fail(f.atom.pos, "unknown name '" + f.atom.name + "': no relation of that name");
        }
        const VarDecl& v = templateAtom(f.atom, scope);
        if (v.domain != "bool")
          fail(f.atom.pos, "type mismatch: '" + f.atom.name + "' has domain " + v.domain +
                               ", not bool; compare it with a state (" + f.atom.name + "(...) == STATE)");
        return;
      }
      case K::Equal:
      case K::NotEqual: {
        if (f.lhsVar.empty()) {
          if (condition)
            fail(f.atom.pos, "a condition may test only relations and compare instances; '" + f.atom.name +
                                 "' is a variable template");
          const VarDecl& v = templateAtom(f.atom, scope);
          const auto& states = m_.domains.at(v.domain).states;
          if (std::find(states.begin(), states.end(), f.rhsName) == states.end())
            fail(f.pos, "unknown state '" + f.rhsName + "' of domain " + v.domain);
          return;
        }
        auto l = scope.find(f.lhsVar);
        if (l == scope.end()) fail(f.pos, "unknown name '" + f.lhsVar + "': not a bound variable");
        auto r = scope.find(f.rhsName);
        if (r == scope.end()) fail(f.pos, "unknown name '" + f.rhsName + "': not a bound variable");
        if (l->second != r->second)
          fail(f.pos, "type mismatch: '" + f.lhsVar + "' is " + l->second + ", '" + f.rhsName + "' is " + r->second);
        return;
      }
      case K::Forall:
      case K::Exists: {
        Scope inner = bind(f.binders, scope, "quantifier");
        if (f.hasCondition) formula(f.children[1], inner, true);
        formula(f.children[0], inner, condition);
        return;
      }
      default:
        for (const auto& c : f.children) formula(c, scope, condition);
    }
  }

  // A literal or constant value (nullopt for a parameter reference, checked at grounding
  // or against the ParameterSet when given).
  std::optional<double> number(const Value& v) const {
    switch (v.kind) {
      case Value::Kind::Number: return v.number;
      case Value::Kind::Name: {
        auto it = m_.constants.find(v.text);
        if (it == m_.constants.end()) fail(v.pos, "unknown name '" + v.text + "': no constant of that name");
        return number(it->second.value);
      }
      case Value::Kind::Param: {
        if (!params_) return std::nullopt;
        if (v.text.find('{') != std::string::npos) return std::nullopt;  // depends on a binding
        auto x = params_->lookup(v.text);
        if (!x && v.hasFallback) return v.number;
        if (!x) fail(v.pos, "unknown parameter '" + v.text + "': " + params_->explainMissing(v.text));
        return x;
      }
    }
    return std::nullopt;
  }

  void statements() {
    m_.domains["bool"] = DomainDecl{"bool", {"false", "true"}, false, 0, 0, SourcePos{"<built-in>", 0, 0}};
    names_["bool"] = SourcePos{"<built-in>", 0, 0};
    for (const auto& s : m_.program.statements) std::visit([&](const auto& d) { statement(d); }, s);
    checkCycles();
  }

  void statement(const IncludeDecl&) {}

  void statement(const DomainDecl& d) {
    declare(d.name, d.pos, "domain");
    if (d.isRange && d.lo > d.hi) fail(d.pos, "empty range " + std::to_string(d.lo) + ".." + std::to_string(d.hi));
    if (d.isRange && d.hi - d.lo >= 100000) fail(d.pos, "range " + std::to_string(d.lo) + ".." + std::to_string(d.hi) + " is too large");
    std::set<std::string> seen;
    for (const auto& s : d.states) {
      if (s == "default") fail(d.pos, "'default' is reserved and cannot name a state");
      if (!seen.insert(s).second) fail(d.pos, "duplicate definition of state '" + s + "' in domain " + d.name);
    }
    m_.domains[d.name] = d;
  }

  void statement(const TypeDecl& t) {
    declare(t.name, t.pos, "type");
    m_.types[t.name] = t;
  }

  void statement(const RelationDecl& r) {
    declare(r.name, r.pos, "relation");
    for (const auto& t : r.types) requireType(t, r.pos, "relation");
    m_.relations[r.name] = r;
  }

  void statement(const ConstDecl& c) {
    declare(c.name, c.pos, "constant");
    number(c.value);
    m_.constants[c.name] = c;
  }

  void statement(const VarDecl& v) {
    declare(v.name, v.pos, "variable template");
    Scope scope = bind(v.params, {}, "variable template");
    if (!m_.domains.count(v.domain)) fail(v.domainPos, "unknown name '" + v.domain + "': no domain of that name");
    if (v.condition) formula(*v.condition, scope, true);
    m_.variables[v.name] = v;
  }

  void statement(const EvidenceDecl& e) {
    declare(e.name, e.pos, "evidence template");
    Scope scope = bind(e.params, {}, "evidence template");
    const VarDecl& v = templateAtom(e.target, scope);
    if (v.domain != "bool") fail(e.target.pos, "type mismatch: evidence target '" + v.name + "' must be bool, it has domain " + v.domain);
    m_.evidence[e.name] = e;
  }

  std::size_t card(const VarDecl& v) const { return m_.domains.at(v.domain).states.size(); }

  // Checks the keys of a keyed table over `vars` (one state per variable); returns the
  // number of configurations and whether a default entry exists.
  void checkKeys(const FactorDecl& f, const std::vector<const VarDecl*>& vars, bool allowDefault) const {
    std::size_t configs = 1;
    for (const auto* v : vars) configs *= card(*v);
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
        fail(e.pos, "wrong table shape: key " + joinStates(e.key) + " has " + std::to_string(e.key.size()) +
                        " state" + (e.key.size() == 1 ? "" : "s") + ", expected one for each of " +
                        std::to_string(vars.size()) + " variable" + (vars.size() == 1 ? "" : "s"));
      for (std::size_t i = 0; i < vars.size(); ++i) {
        const auto& states = m_.domains.at(vars[i]->domain).states;
        if (std::find(states.begin(), states.end(), e.key[i]) == states.end())
          fail(e.pos, "unknown state '" + e.key[i] + "' of domain " + vars[i]->domain + " (variable '" +
                          vars[i]->name + "')");
      }
      if (!seen.insert(e.key).second) fail(e.pos, "duplicate definition of entry " + joinStates(e.key));
    }
    if (!hasDefault && seen.size() != configs) {
      // Name the first missing configuration.
      std::vector<std::size_t> idx(vars.size(), 0);
      for (std::size_t n = 0; n < configs; ++n) {
        std::vector<std::string> key;
        for (std::size_t i = 0; i < vars.size(); ++i) key.push_back(m_.domains.at(vars[i]->domain).states[idx[i]]);
        if (!seen.count(key))
          fail(f.pos, "wrong table shape: " + toString(f.kind) + " '" + f.name + "' has no entry for " +
                          joinStates(key) + (allowDefault ? " and no default" : ""));
        for (std::size_t i = vars.size(); i-- > 0;) {
          if (++idx[i] < card(*vars[i])) break;
          idx[i] = 0;
        }
      }
    }
  }

  void statement(const FactorDecl& f) {
    declare(f.name, f.pos, toString(f.kind));
    Scope scope = bind(f.binders, {}, toString(f.kind));
    if (f.condition) formula(*f.condition, scope, true);
    std::vector<const VarDecl*> children, parents;
    for (const auto& a : f.children) children.push_back(&templateAtom(a, scope));
    for (const auto& a : f.parents) parents.push_back(&templateAtom(a, scope));
    const bool single = f.kind != FactorDecl::Kind::Potential;
    if (single && children.size() != 1)
      fail(f.pos, "wrong table shape: a " + toString(f.kind) + " has one child variable, given " + std::to_string(children.size()));
    if (f.entries.empty()) fail(f.pos, "wrong table shape: " + toString(f.kind) + " '" + f.name + "' has no entries");
    switch (f.kind) {
      case FactorDecl::Kind::Cpt: {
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
        break;
      }
      case FactorDecl::Kind::Poisson: {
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
        break;
      }
      case FactorDecl::Kind::Function: {
        if (!(parents.empty() && f.entries.size() == 1 && f.entries[0].key.empty())) checkKeys(f, parents, true);
        const auto& states = m_.domains.at(children[0]->domain).states;
        for (const auto& e : f.entries) {
          if (e.values.size() != 1)
            fail(e.pos, "wrong table shape: a function entry holds one state of '" + children[0]->name + "'");
          const std::string s = stateName(e.values[0]);
          if (std::find(states.begin(), states.end(), s) == states.end())
            fail(e.values[0].pos, "unknown state '" + s + "' of domain " + children[0]->domain);
        }
        break;
      }
      case FactorDecl::Kind::Potential: {
        std::vector<const VarDecl*> all = children;
        all.insert(all.end(), parents.begin(), parents.end());
        std::size_t configs = 1;
        for (const auto* v : all) configs *= card(*v);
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
        break;
      }
    }
    std::vector<const VarDecl*> tableVars = children;
    tableVars.insert(tableVars.end(), parents.begin(), parents.end());
    checkStateParameters(f, tableVars);
    for (const auto* p : parents)
      for (const auto* c : children) edges_.push_back({p->name, c->name, f.pos});
    m_.factors.push_back(f);
  }

  // With a ParameterSet, a path whose only placeholders are table states {$k} is
  // checked for every state of the variables it names ({x} needs instances: grounding).
  void checkStateParameters(const FactorDecl& f, const std::vector<const VarDecl*>& vars) const {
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

  std::string stateName(const Value& v) const {
    if (v.kind == Value::Kind::Number) {
      if (v.number != std::floor(v.number)) fail(v.pos, "unknown state '" + std::to_string(v.number) + "'");
      return std::to_string(static_cast<long>(v.number));
    }
    return v.text;
  }

  void checkRow(const Entry& e, bool normalised) const {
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
    if (normalised && known && std::abs(sum - 1.0) > 1e-6) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", sum);
      fail(e.pos, "unnormalised cpt row " + (e.key.empty() ? std::string("") : joinStates(e.key) + " ") +
                      "sums to " + buf + ", not 1");
    }
  }

  void statement(const FormulaDecl& f) {
    declare(f.name, f.pos, "formula");
    if (f.mode == FormulaDecl::Mode::Hard) {
      if (f.weight.kind != Value::Kind::Name || !f.weight.text.empty())
        fail(f.weight.pos, "a hard formula takes no weight");
    } else {
      if (f.weight.kind == Value::Kind::Name && f.weight.text.empty())
        fail(f.pos, std::string("missing value after '") + (f.mode == FormulaDecl::Mode::LogWeight ? "weight" : "prob") + "'");
      auto x = number(f.weight);
      if (x && !std::isfinite(*x)) fail(f.weight.pos, "formula weight must be finite");
      if (x && f.mode == FormulaDecl::Mode::Probability && !(*x >= 0.0 && *x <= 1.0))
        fail(f.weight.pos, "formula probability must be in [0, 1]");
    }
    formula(f.body, {}, false);
    m_.formulas.push_back(f);
  }

  void checkCycles() const {
    std::map<std::string, std::vector<const Edge*>> out;
    for (const auto& e : edges_) out[e.from].push_back(&e);
    std::map<std::string, int> state;  // 0 new, 1 on stack, 2 done
    std::vector<const Edge*> path;
    std::function<void(const std::string&)> dfs = [&](const std::string& v) {
      state[v] = 1;
      for (const Edge* e : out[v]) {
        path.push_back(e);
        if (state[e->to] == 1) {
          std::string cyc = e->to;
          std::size_t start = 0;
          for (std::size_t i = 0; i < path.size(); ++i)
            if (path[i]->from == e->to) { start = i; break; }
          for (std::size_t i = start; i < path.size(); ++i) cyc += " -> " + path[i]->to;
          fail(e->pos, "directed cycle: " + cyc);
        }
        if (state[e->to] == 0) dfs(e->to);
        path.pop_back();
      }
      state[v] = 2;
    };
    for (const auto& e : edges_)
      if (state[e.from] == 0) dfs(e.from);
  }

 private:
  struct Edge {
    std::string from, to;
    SourcePos pos;
  };
  Model& m_;
  const ParameterSet* params_;
  std::map<std::string, SourcePos> names_;
  std::vector<Edge> edges_;
};

}  // namespace

Model checkModel(Program program, const ParameterSet* parameters) {
  Model m;
  m.program = std::move(program);
  Checker(m, parameters).statements();
  return m;
}

}  // namespace loci::dsl
