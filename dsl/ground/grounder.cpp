#include "dsl/ground/grounder.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "engine/base/error.h"

namespace loci::dsl {

namespace {

// Bound variable -> instance name; both point into the model and the instance tables,
// which outlive a grounding run, so bindings copy no strings. A binding made by a
// quantifier also knows the instance list it ranges over and the instance's position
// there, so ground variables are found by index instead of by name.
struct Bound {
  const std::string* var;
  const std::string* name;
  const std::vector<std::string>* list = nullptr;
  std::size_t index = 0;  // *name == (*list)[index] when list is set
};
using Env = std::vector<Bound>;

const Bound* lookupBound(const Env& env, const std::string& var) {
  for (auto it = env.rbegin(); it != env.rend(); ++it)
    if (*it->var == var) return &*it;
  return nullptr;
}

const std::string* lookupEnv(const Env& env, const std::string& var) {
  const Bound* b = lookupBound(env, var);
  return b ? b->name : nullptr;
}

std::string describe(const Env& env) {
  std::string s;
  for (std::size_t i = 0; i < env.size(); ++i) {
    if (i) s += ", ";
    s += *env[i].var;
    s += '=';
    s += *env[i].name;
  }
  return s;
}

std::string groundName(const std::string& name, const std::vector<std::string>& args) {
  if (args.empty()) return name;
  std::string s = name + "(";
  for (std::size_t i = 0; i < args.size(); ++i) s += (i ? "," : "") + args[i];
  return s + ")";
}

std::string joinKey(const std::vector<std::string>& key) {
  std::string s = "(";
  for (std::size_t i = 0; i < key.size(); ++i) s += (i ? ", " : "") + key[i];
  return s + ")";
}

class Run {
 public:
  Run(const Model& m, const Instances& in, const ParameterSet* ps, const GrounderParams& p)
      : m_(m), in_(in), ps_(ps), params_(p) {}

  GroundModel run() {
    readInstances();
    for (const auto& s : m_.program.statements) {
      if (const auto* v = std::get_if<VarDecl>(&s)) groundVariables(m_.variables.at(v->name));
    }
    const auto pendingEvidence = readEvidence();
    for (const auto& f : m_.factors) groundFactor(f);
    for (const auto& f : m_.formulas) groundFormula(f);
    normaliseComponents();
    for (const auto& e : pendingEvidence) {
      addFactor(Factor({e.var}, {2}, {1.0 - e.p, e.p}),
                Provenance{declaration(e.decl->name, e.decl->pos), e.bindings, FactorRole::Evidence}, {}, {}, false);
      row(e.decl->name, "evidence").factors++;
    }
    g_.report.totalVariables = g_.graph.numVariables();
    g_.report.totalFactors = g_.graph.numFactors();
    return std::move(g_);
  }

 private:
  struct PendingEvidence {
    const EvidenceDecl* decl;
    VarId var;
    double p;
    std::string bindings;
  };
  // Directed structure of a factor for the chain components. Undirected factors (the
  // most numerous: formulas, auxiliaries) have children = their scope, read from the
  // graph instead of copied.
  struct FactorLinks {
    std::vector<VarId> children, parents;
    bool selfNormalised = false;
    bool childrenAreScope = false;
  };

  [[noreturn]] void fail(const SourcePos& pos, const std::string& msg) const {
    throw GroundingError(pos, msg, m_.source(pos.file));
  }

  std::shared_ptr<const Declaration> declaration(const std::string& name, const SourcePos& pos) {
    auto& d = declarations_[name];
    if (!d) d = std::make_shared<Declaration>(Declaration{name, pos});
    return d;
  }

  GroundingReport::Row& row(const std::string& name, const std::string& kind) {
    for (auto& r : g_.report.rows)
      if (r.templateName == name) return r;
    g_.report.rows.push_back(GroundingReport::Row{name, kind, 0, 0, 0, 0});
    return g_.report.rows.back();
  }

  static std::string pathOr(const std::string& path, const std::string& fallback) { return path.empty() ? fallback : path; }

  void readInstances() {
    for (const auto& [type, names] : in_.instances()) {
      if (!m_.types.count(type)) throw DataError(Instances::typePath(type), "unknown type '" + type + "': the model declares no such type");
      for (const auto& n : names) {
        typeOf_[n.name] = type;
        inst_[type].push_back(n.name);
      }
    }
    for (const auto& [name, tuples] : in_.relations()) {
      auto rel = m_.relations.find(name);
      if (rel == m_.relations.end()) throw DataError("/relations/" + name, "unknown relation '" + name + "'");
      const auto& types = rel->second.types;
      for (std::size_t t = 0; t < tuples.size(); ++t) {
        const auto& tup = tuples[t];
        const std::string path = pathOr(tup.path, "/relations/" + name + "/" + std::to_string(t));
        if (tup.args.size() != types.size())
          throw DataError(path, "relation '" + name + "' takes " + std::to_string(types.size()) + " argument" +
                                    (types.size() == 1 ? "" : "s") + ", given " + std::to_string(tup.args.size()));
        for (std::size_t i = 0; i < types.size(); ++i) checkInstance(tup.args[i], types[i], path + "/" + std::to_string(i));
        rels_[name].insert(tup.args);
      }
    }
  }

  void checkInstance(const std::string& name, const std::string& type, const std::string& path) const {
    auto it = typeOf_.find(name);
    if (it == typeOf_.end()) throw DataError(path, "unknown instance '" + name + "'");
    if (it->second != type) throw DataError(path, "instance '" + name + "' is a " + it->second + ", expected a " + type);
  }

  const std::vector<std::string>& instancesOf(const std::string& type) const {
    static const std::vector<std::string> none;
    auto it = inst_.find(type);
    return it == inst_.end() ? none : it->second;
  }

  // Calls fn for every binding of `binders` (extending env) that satisfies `cond`.
  void forEachBinding(const std::vector<Binder>& binders, Env& env, const Formula* cond,
                      const std::function<void()>& fn) const {
    std::function<void(std::size_t)> rec = [&](std::size_t i) {
      if (i == binders.size()) {
        if (!cond || condition(*cond, env)) fn();
        return;
      }
      const auto& list = instancesOf(binders[i].type);
      for (std::size_t k = 0; k < list.size(); ++k) {
        env.push_back(Bound{&binders[i].var, &list[k], &list, k});
        rec(i + 1);
        env.pop_back();
      }
    };
    rec(0);
  }

  // The instances bound to an atom's arguments, joined into one lookup key.
  static std::string key(const std::vector<std::string>& a) {
    std::string k;
    for (const auto& x : a) {
      k += x;
      k += '\x1f';
    }
    return k;
  }
  std::string atomKey(const Atom& a, const Env& env) const {
    std::string k;
    for (const auto& x : a.args) {
      k += *lookupEnv(env, x);
      k += '\x1f';
    }
    return k;
  }

  bool isRelation(const Atom& a) const {
    auto it = atomIsRelation_.find(&a);
    if (it == atomIsRelation_.end()) it = atomIsRelation_.emplace(&a, m_.relations.count(a.name) > 0).first;
    return it->second;
  }

  std::vector<std::string> args(const Atom& a, const Env& env) const {
    std::vector<std::string> out;
    for (const auto& x : a.args) out.push_back(*lookupEnv(env, x));
    return out;
  }

  bool condition(const Formula& f, Env& env) const {
    using K = Formula::Kind;
    switch (f.kind) {
      case K::True: return true;
      case K::False: return false;
      case K::Atom: {
        auto it = rels_.find(f.atom.name);
        return it != rels_.end() && it->second.count(args(f.atom, env));
      }
      case K::Equal: return *lookupEnv(env, f.lhsVar) == *lookupEnv(env, f.rhsName);
      case K::NotEqual: return *lookupEnv(env, f.lhsVar) != *lookupEnv(env, f.rhsName);
      case K::Not: return !condition(f.children[0], env);
      case K::And:
        for (const auto& c : f.children)
          if (!condition(c, env)) return false;
        return true;
      case K::Or:
        for (const auto& c : f.children)
          if (condition(c, env)) return true;
        return false;
      case K::Implies: return !condition(f.children[0], env) || condition(f.children[1], env);
      case K::Iff: return condition(f.children[0], env) == condition(f.children[1], env);
      case K::Forall:
      case K::Exists: {
        const bool all = f.kind == K::Forall;
        bool result = all;
        forEachBinding(f.binders, env, f.hasCondition ? &f.children[1] : nullptr, [&] {
          if (condition(f.children[0], env) != all) result = !all;
        });
        return result;
      }
    }
    return false;
  }

  void groundVariables(const VarDecl& v) {
    auto& rowRef = row(v.name, "var");
    const auto& domain = m_.domains.at(v.domain);
    VarTable& table = tables_[v.name];
    double size = 1.0;
    for (const Binder& b : v.params) {
      table.lists.push_back(&instancesOf(b.type));
      table.strides.push_back(static_cast<std::size_t>(size));
      size *= static_cast<double>(table.lists.back()->size());
    }
    if (size <= kMaxDenseTable) table.ids.assign(static_cast<std::size_t>(size), kNoVar);
    Env env;
    forEachBinding(v.params, env, v.condition ? &*v.condition : nullptr, [&] {
      std::vector<std::string> a;
      std::size_t index = 0;
      for (std::size_t k = 0; k < env.size(); ++k) {
        a.push_back(*env[k].name);
        index += env[k].index * table.strides[k];
      }
      const VarId id = g_.graph.addVariable(Variable(groundName(v.name, a), domain.states));
      g_.auxiliary.push_back(false);
      g_.variableTemplate.push_back(v.name);
      vars_[v.name][key(a)] = id;
      if (!table.ids.empty()) table.ids[index] = id;
      rowRef.variables++;
    });
  }

  std::optional<VarId> groundVar(const std::string& tmpl, const std::vector<std::string>& a) const {
    return groundVarByKey(tmpl, key(a));
  }
  std::optional<VarId> groundVarByKey(const std::string& tmpl, const std::string& k) const {
    auto t = vars_.find(tmpl);
    if (t == vars_.end()) return std::nullopt;
    auto it = t->second.find(k);
    if (it == t->second.end()) return std::nullopt;
    return it->second;
  }

  // The ground variable of a template atom under env: by instance positions in the
  // template's dense table when every argument is bound by a quantifier over the
  // parameter's type, else by name.
  std::optional<VarId> atomVar(const Atom& a, const Env& env) const {
    auto cached = atomTable_.find(&a);
    if (cached == atomTable_.end()) {
      auto t = tables_.find(a.name);
      cached = atomTable_.emplace(&a, t == tables_.end() ? nullptr : &t->second).first;
    }
    const VarTable* table = cached->second;
    if (table && !table->ids.empty() && table->lists.size() == a.args.size()) {
      std::size_t index = 0;
      bool indexed = true;
      for (std::size_t k = 0; k < a.args.size() && indexed; ++k) {
        const Bound* b = lookupBound(env, a.args[k]);
        indexed = b->list == table->lists[k];
        index += b->index * table->strides[k];
      }
      if (indexed) {
        const VarId id = table->ids[index];
        return id == kNoVar ? std::nullopt : std::optional<VarId>(id);
      }
    }
    return groundVarByKey(a.name, atomKey(a, env));
  }

  VarId requireVar(const Atom& atom, const Env& env, const std::string& decl) const {
    const auto a = args(atom, env);
    auto v = groundVar(atom.name, a);
    if (!v)
      fail(atom.pos, "'" + groundName(atom.name, a) + "' does not exist (the condition of template '" + atom.name +
                         "' excludes it), so " + decl + " cannot be grounded for " + describe(env));
    return *v;
  }

  std::vector<PendingEvidence> readEvidence() const {
    std::vector<PendingEvidence> out;
    for (const auto& [name, observations] : in_.observations()) {
      auto it = m_.evidence.find(name);
      if (it == m_.evidence.end()) throw DataError("/evidence/" + name, "unknown evidence template '" + name + "'");
      const EvidenceDecl& e = it->second;
      for (std::size_t i = 0; i < observations.size(); ++i) {
        const auto& o = observations[i];
        const std::string path = pathOr(o.path, "/evidence/" + name + "/" + std::to_string(i));
        if (o.args.size() != e.params.size())
          throw DataError(path + "/args", "evidence '" + name + "' takes " + std::to_string(e.params.size()) +
                                              " arguments, given " + std::to_string(o.args.size()));
        Env env;
        for (std::size_t k = 0; k < o.args.size(); ++k) {
          checkInstance(o.args[k], e.params[k].type, path + "/args/" + std::to_string(k));
          env.push_back(Bound{&e.params[k].var, &o.args[k]});
        }
        const auto a = args(e.target, env);
        auto v = groundVar(e.target.name, a);
        if (!v)
          throw DataError(path, "the model has no variable " + groundName(e.target.name, a) +
                                    " (the condition of template '" + e.target.name + "' excludes it)");
        if (o.p < 0.0 || o.p > 1.0) throw DataError(path + "/p", "value outside [0, 1]");
        out.push_back(PendingEvidence{&e, *v, o.p, describe(env)});
      }
    }
    return out;
  }

  std::string interpolate(const Value& v, const Env& env, const std::vector<std::string>* states) const {
    std::string out;
    for (std::size_t i = 0; i < v.text.size(); ++i) {
      if (v.text[i] == '{') {
        auto close = v.text.find('}', i);
        if (close == std::string::npos) fail(v.pos, "unclosed '{' in parameter path '" + v.text + "'");
        const std::string var = v.text.substr(i + 1, close - i - 1);
        if (!var.empty() && var[0] == '$') {
          const std::string digits = var.substr(1);
          const bool ok = !digits.empty() && digits.size() < 4 && digits.find_first_not_of("0123456789") == std::string::npos;
          const std::size_t k = ok ? std::stoul(digits) : 0;
          if (!states || k == 0 || k > states->size() || (*states)[k - 1].empty())
            fail(v.pos, "'{" + var + "}' in parameter path '" + v.text + "' names no table variable here");
          out += (*states)[k - 1];
          i = close;
          continue;
        }
        const std::string* x = lookupEnv(env, var);
        if (!x) fail(v.pos, "unknown name '" + var + "' in parameter path '" + v.text + "'");
        out += *x;
        i = close;
      } else {
        out += v.text[i];
      }
    }
    return out;
  }

  double value(const Value& v, const Env& env, const std::vector<std::string>* states = nullptr) const {
    switch (v.kind) {
      case Value::Kind::Number: return v.number;
      case Value::Kind::Name: return value(m_.constants.at(v.text).value, env);
      case Value::Kind::Param: {
        const std::string path = interpolate(v, env, states);
        auto x = ps_ ? ps_->lookup(path) : std::nullopt;
        if (!x && v.hasFallback) return v.number;
        if (!ps_ || ps_->empty()) fail(v.pos, "parameter '" + path + "' needs a parameter file (--kb FILE)");
        if (!x) fail(v.pos, "unknown parameter '" + path + "': " + ps_->explainMissing(path));
        if (!std::isfinite(*x)) fail(v.pos, "parameter '" + path + "' is not finite");
        return *x;
      }
    }
    return 0.0;
  }

  std::size_t addFactor(Factor f, Provenance prov, std::vector<VarId> children, std::vector<VarId> parents,
                        bool selfNormalised) {
    const std::size_t i = g_.graph.addFactor(std::move(f));
    g_.provenance.push_back(std::move(prov));
    anyParents_ = anyParents_ || !parents.empty();
    links_.push_back(FactorLinks{std::move(children), std::move(parents), selfNormalised, false});
    return i;
  }
  // An undirected factor: its scope is its children.
  std::size_t addUndirected(Factor f, Provenance prov) {
    const std::size_t i = g_.graph.addFactor(std::move(f));
    g_.provenance.push_back(std::move(prov));
    links_.push_back(FactorLinks{{}, {}, false, true});
    return i;
  }
  const std::vector<VarId>& childrenOf(std::size_t fi) const {
    return links_[fi].childrenAreScope ? g_.graph.factor(fi).vars() : links_[fi].children;
  }

  // Enumerates the configurations of `vars` (first fastest) and returns the state names.
  std::vector<std::vector<std::string>> configurations(const std::vector<VarId>& vars) const {
    std::vector<std::vector<std::string>> out;
    std::vector<std::size_t> idx(vars.size(), 0);
    std::vector<std::size_t> cards;
    for (VarId v : vars) cards.push_back(g_.graph.variable(v).card());
    const std::size_t n = tableSize(cards);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::string> key;
      for (std::size_t k = 0; k < vars.size(); ++k) key.push_back(g_.graph.variable(vars[k]).states()[idx[k]]);
      out.push_back(std::move(key));
      for (std::size_t k = 0; k < vars.size(); ++k) {
        if (++idx[k] < cards[k]) break;
        idx[k] = 0;
      }
    }
    return out;
  }

  const Entry* entryFor(const FactorDecl& f, const std::vector<std::string>& key) const {
    const Entry* fallback = nullptr;
    for (const auto& e : f.entries) {
      if (e.key == key || (e.key.empty() && key.empty())) return &e;
      if (e.key.size() == 1 && e.key[0] == "default") fallback = &e;
    }
    return fallback;
  }

  static double poisson(double lambda, std::size_t k, std::size_t last) {
    // Truncated: the last state takes the tail mass, so each row sums to 1.
    auto pmf = [lambda](std::size_t j) {
      if (lambda == 0.0) return j == 0 ? 1.0 : 0.0;
      return std::exp(-lambda + static_cast<double>(j) * std::log(lambda) - std::lgamma(static_cast<double>(j) + 1.0));
    };
    if (k < last) return pmf(k);
    double below = 0.0;
    for (std::size_t j = 0; j < last; ++j) below += pmf(j);
    return std::max(0.0, 1.0 - below);
  }

  void groundFactor(const FactorDecl& f) {
    auto& rowRef = row(f.name, toString(f.kind));
    Env env;
    forEachBinding(f.binders, env, f.condition ? &*f.condition : nullptr, [&] {
      std::vector<VarId> children, parents;
      for (const auto& a : f.children) children.push_back(requireVar(a, env, toString(f.kind) + " '" + f.name + "'"));
      for (const auto& a : f.parents) parents.push_back(requireVar(a, env, toString(f.kind) + " '" + f.name + "'"));
      std::vector<VarId> scope = children;
      scope.insert(scope.end(), parents.begin(), parents.end());
      std::set<VarId> unique(scope.begin(), scope.end());
      if (unique.size() != scope.size())
        fail(f.pos, "a variable appears twice in the scope of " + toString(f.kind) + " '" + f.name + "' for " + describe(env));
      std::vector<std::size_t> cards;
      for (VarId v : scope) cards.push_back(g_.graph.variable(v).card());
      std::vector<double> values(tableSize(cards), 0.0);
      const std::size_t childCard = cards[0];
      switch (f.kind) {
        case FactorDecl::Kind::Cpt:
        case FactorDecl::Kind::Poisson:
        case FactorDecl::Kind::Function: {
          const auto configs = configurations(parents);
          for (std::size_t pi = 0; pi < configs.size(); ++pi) {
            const Entry* e = entryFor(f, configs[pi]);
            if (!e) fail(f.pos, "no entry for " + joinKey(configs[pi]));
            std::vector<std::string> states{""};
            states.insert(states.end(), configs[pi].begin(), configs[pi].end());
            for (std::size_t s = 0; s < childCard; ++s) {
              double x = 0.0;
              if (f.kind == FactorDecl::Kind::Cpt) {
                states[0] = g_.graph.variable(children[0]).states()[s];
                x = value(e->values[s], env, &states);
              } else if (f.kind == FactorDecl::Kind::Poisson) {
                const double lambda = value(e->values[0], env, &states);
                if (!(lambda >= 0.0)) fail(e->values[0].pos, "poisson rate must be >= 0 (it is " + std::to_string(lambda) + ")");
                x = poisson(lambda, s, childCard - 1);
              } else {
                const Value& target = e->values[0];
                const std::string name = target.kind == Value::Kind::Number ? std::to_string(static_cast<long>(target.number)) : target.text;
                x = g_.graph.variable(children[0]).states()[s] == name ? 1.0 : 0.0;
              }
              values[s + childCard * pi] = x;
            }
            if (f.kind == FactorDecl::Kind::Cpt) {
              double sum = 0.0;
              for (std::size_t s = 0; s < childCard; ++s) {
                const double x = values[s + childCard * pi];
                if (!(x >= 0.0 && x <= 1.0)) fail(e->pos, "cpt entries are probabilities in [0, 1] (found " + std::to_string(x) + ")");
                sum += x;
              }
              if (std::abs(sum - 1.0) > 1e-6) {
                char buf[64];
                std::snprintf(buf, sizeof buf, "%.6g", sum);
                fail(e->pos, "unnormalised cpt row " + (e->key.empty() ? std::string() : joinKey(e->key) + " ") + "sums to " + buf + ", not 1");
              }
            }
          }
          break;
        }
        case FactorDecl::Kind::Potential: {
          if (f.entries.size() == 1 && f.entries[0].key.empty()) {
            for (std::size_t i = 0; i < values.size(); ++i) values[i] = value(f.entries[0].values[i], env);
          } else {
            const auto configs = configurations(scope);
            for (std::size_t i = 0; i < configs.size(); ++i) {
              const Entry* e = entryFor(f, configs[i]);
              if (!e) fail(f.pos, "no entry for " + joinKey(configs[i]));
              values[i] = value(e->values[0], env, &configs[i]);
            }
          }
          for (double x : values)
            if (!(std::isfinite(x) && x >= 0.0)) fail(f.pos, "potential '" + f.name + "' has a value outside [0, inf)");
          break;
        }
      }
      const bool self = f.kind != FactorDecl::Kind::Potential;
      addFactor(Factor(scope, cards, values), Provenance{declaration(f.name, f.pos), describe(env), FactorRole::Model}, children,
                parents, self);
      rowRef.factors++;
    });
  }

  Prop prop(const Formula& f, Env& env) const {
    using K = Formula::Kind;
    switch (f.kind) {
      case K::True: return Prop::constant(true);
      case K::False: return Prop::constant(false);
      case K::Atom: {
        if (isRelation(f.atom)) return Prop::constant(condition(f, env));
        auto v = atomVar(f.atom, env);
        return v ? Prop::literal(*v, 1) : Prop::constant(false);
      }
      case K::Equal:
      case K::NotEqual: {
        Prop p;
        if (!f.lhsVar.empty()) {
          p = Prop::constant(*lookupEnv(env, f.lhsVar) == *lookupEnv(env, f.rhsName));
        } else {
          auto v = atomVar(f.atom, env);
          if (!v) {
            p = Prop::constant(false);
          } else {
            auto s = g_.graph.variable(*v).stateIndex(f.rhsName);
            p = Prop::literal(*v, *s);
          }
        }
        return f.kind == K::Equal ? p : Prop::negation(std::move(p));
      }
      case K::Not: return Prop::negation(prop(f.children[0], env));
      case K::And:
      case K::Or: {
        std::vector<Prop> kids;
        kids.reserve(f.children.size());
        for (const auto& c : f.children) kids.push_back(prop(c, env));
        return f.kind == K::And ? Prop::conjunction(std::move(kids)) : Prop::disjunction(std::move(kids));
      }
      case K::Implies: {
        // Moved in: an initializer list would copy both subtrees.
        std::vector<Prop> kids;
        kids.reserve(2);
        kids.push_back(Prop::negation(prop(f.children[0], env)));
        kids.push_back(prop(f.children[1], env));
        return Prop::disjunction(std::move(kids));
      }
      case K::Iff: return Prop::equivalence(prop(f.children[0], env), prop(f.children[1], env));
      case K::Forall:
      case K::Exists: {
        std::vector<Prop> kids;
        forEachBinding(f.binders, env, f.hasCondition ? &f.children[1] : nullptr,
                       [&] { kids.push_back(prop(f.children[0], env)); });
        return f.kind == K::Forall ? Prop::conjunction(std::move(kids)) : Prop::disjunction(std::move(kids));
      }
    }
    return Prop::constant(true);
  }

  void groundFormula(const FormulaDecl& f) {
    auto& rowRef = row(f.name, "formula");
    // Leading universal quantifiers are the grounding bindings: one factor each.
    std::vector<const Formula*> levels;
    const Formula* body = &f.body;
    while (body->kind == Formula::Kind::Forall) {
      levels.push_back(body);
      body = &body->children[0];
    }
    double whenTrue = 1.0, whenFalse = 0.0;
    Env env0;
    if (f.mode == FormulaDecl::Mode::LogWeight) {
      whenTrue = std::exp(value(f.weight, env0));
      whenFalse = 1.0;
    } else if (f.mode == FormulaDecl::Mode::Probability) {
      whenTrue = value(f.weight, env0);
      if (!(whenTrue >= 0.0 && whenTrue <= 1.0)) fail(f.weight.pos, "formula probability must be in [0, 1]");
      whenFalse = 1.0 - whenTrue;
    }
    Env env;
    const auto decl = declaration(f.name, f.pos);
    const bool dedupe = params_.dropDuplicateHardFactors && f.mode == FormulaDecl::Mode::Hard;
    TableIndex seen;
    std::string bindings;
    std::size_t auxCount = 0;
    FormulaCompiler compiler(
        params_.formulas,
        [&]() -> VarId {
          const std::string name = "_aux_" + f.name + "[" + bindings + "]#" + std::to_string(auxCount++);
          const VarId id = g_.graph.addVariable(Variable(name, std::vector<std::string>{"false", "true"}));
          g_.auxiliary.push_back(true);
          g_.variableTemplate.push_back(f.name);
          rowRef.auxVariables++;
          return id;
        },
        [&](Factor aux) {
          addUndirected(std::move(aux), Provenance{decl, bindings, FactorRole::Auxiliary});
          rowRef.auxFactors++;
        },
        [&](VarId v) { return g_.graph.variable(v).card(); });
    std::function<void(std::size_t)> rec = [&](std::size_t level) {
      if (level < levels.size()) {
        const Formula* q = levels[level];
        forEachBinding(q->binders, env, q->hasCondition ? &q->children[1] : nullptr, [&] { rec(level + 1); });
        return;
      }
      Prop p = prop(*body, env);
      if (p.isConst() && p.value) return;  // satisfied whatever the variables: no factor
      bindings = describe(env);
      auxCount = 0;
      if (p.isConst()) {
        if (f.mode == FormulaDecl::Mode::Hard)
          fail(f.pos, "hard formula '" + f.name + "' is false for " + (bindings.empty() ? "the instances" : bindings) +
                          " whatever the variables: the model has no consistent state");
        addFactor(Factor::scalar(whenFalse), Provenance{decl, bindings, FactorRole::Model}, {}, {}, false);
        rowRef.factors++;
        return;
      }
      Prop reduced = compiler.reduce(std::move(p));
      Factor t = compiler.table(reduced, whenTrue, whenFalse);
      if (dedupe && isDuplicate(t, seen)) return;
      addUndirected(std::move(t), Provenance{decl, std::move(bindings), FactorRole::Model});
      rowRef.factors++;
    };
    rec(0);
  }

  // Factor indices by table hash: open addressing, linear probing, at most half full.
  struct TableIndex {
    std::vector<std::pair<std::uint64_t, std::size_t>> slots;  // (hash, factor index + 1); 0: empty
    std::size_t used = 0;
  };

  // A hard table equal (scope and entries) to one this formula already gave: f * f = f
  // for a 0/1 table, so dropping it leaves the distribution unchanged. Records t
  // otherwise, under the factor index it will get.
  bool isDuplicate(const Factor& t, TableIndex& seen) const {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](std::uint64_t x) { h = (h ^ x) * 1099511628211ull; };
    for (VarId v : t.vars()) mix(v);
    for (double x : t.values()) mix(x != 0.0 ? 1 : 2);
    if (2 * (seen.used + 1) > seen.slots.size()) {
      std::vector<std::pair<std::uint64_t, std::size_t>> old(std::max<std::size_t>(64, 2 * seen.slots.size()));
      old.swap(seen.slots);
      for (const auto& e : old)
        if (e.second) {
          std::size_t i = e.first & (seen.slots.size() - 1);
          while (seen.slots[i].second) i = (i + 1) & (seen.slots.size() - 1);
          seen.slots[i] = e;
        }
    }
    std::size_t i = h & (seen.slots.size() - 1);
    for (; seen.slots[i].second; i = (i + 1) & (seen.slots.size() - 1)) {
      if (seen.slots[i].first != h) continue;
      const Factor& other = g_.graph.factor(seen.slots[i].second - 1);
      if (other.vars() == t.vars() && other.values() == t.values()) return true;
    }
    seen.slots[i] = {h, g_.graph.numFactors() + 1};
    ++seen.used;
    return false;
  }

  VarId find(std::vector<VarId>& parent, VarId v) const {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  }

  void normaliseComponents() {
    // Without directed edges no component has parents: nothing to normalise or check.
    if (!anyParents_) return;
    const std::size_t n = g_.graph.numVariables();
    std::vector<VarId> parent(n);
    std::iota(parent.begin(), parent.end(), VarId{0});
    for (std::size_t fi = 0; fi < links_.size(); ++fi) {
      const auto& children = childrenOf(fi);
      for (std::size_t i = 1; i < children.size(); ++i) parent[find(parent, children[i])] = find(parent, children[0]);
    }
    std::map<VarId, std::vector<std::size_t>> factorsOf;  // component root -> factors
    std::map<VarId, std::set<VarId>> parentsOf;
    for (std::size_t fi = 0; fi < links_.size(); ++fi) {
      const auto& l = links_[fi];
      const auto& children = childrenOf(fi);
      if (children.empty()) continue;
      const VarId c = find(parent, children[0]);
      factorsOf[c].push_back(fi);
      for (VarId p : l.parents) {
        if (find(parent, p) == c)
          fail(g_.provenance[fi].pos(), "directed edge " + g_.graph.variable(p).name() + " -> " +
                                          g_.graph.variable(children[0]).name() +
                                          " inside one chain component (undirected factors also join them)");
        parentsOf[c].insert(p);
      }
    }
    // The components must form a DAG.
    std::map<VarId, int> mark;
    std::function<void(VarId)> dfs = [&](VarId c) {
      mark[c] = 1;
      for (VarId p : parentsOf[c]) {
        const VarId pc = find(parent, p);
        if (mark[pc] == 1) {
          const std::size_t fi = factorsOf[c].front();
          fail(g_.provenance[fi].pos(), "directed cycle between chain components through " + g_.graph.variable(p).name());
        }
        if (mark[pc] == 0) dfs(pc);
      }
      mark[c] = 2;
    };
    for (const auto& [c, fs] : factorsOf)
      if (mark[c] == 0) dfs(c);

    for (const auto& [c, fs] : factorsOf) {
      const auto& pa = parentsOf[c];
      if (pa.empty()) continue;
      if (fs.size() == 1 && links_[fs[0]].selfNormalised) continue;
      // Z(x_pa) = sum_{x_tau} prod_{a in A(tau)} phi_a(x_a), exactly.
      std::vector<std::size_t> cards;
      std::set<VarId> members;
      for (std::size_t fi : fs)
        for (VarId v : g_.graph.factor(fi).vars()) members.insert(v);
      for (VarId v : members) cards.push_back(g_.graph.variable(v).card());
      double states = 1.0;
      for (std::size_t k : cards) states *= static_cast<double>(k);
      const VarId some = *members.begin();
      if (states > static_cast<double>(params_.maxComponentStates))
        throw ModelTooLarge("chain component containing '" + g_.graph.variable(some).name() + "' (" +
                            std::to_string(members.size()) + " variables with its parents) needs " +
                            std::to_string(static_cast<long double>(states)) + " joint states to compute Z(x_pa), above the limit of " +
                            std::to_string(params_.maxComponentStates) + "; refusing to normalise it approximately");
      Factor prod;
      for (std::size_t fi : fs) prod *= g_.graph.factor(fi);
      Factor z = prod.sumMarginal(std::vector<VarId>(pa.begin(), pa.end()));
      for (auto& x : z.values()) x = x > 0.0 ? 1.0 / x : 1.0;  // Z = 0: the rows are already all zero
      const std::size_t first = fs.front();
      addFactor(std::move(z), Provenance{std::make_shared<Declaration>(Declaration{"chain component of " + g_.graph.variable(some).name(),
                                                                            g_.provenance[first].pos()}),
                                         "", FactorRole::Normaliser},
                {}, {}, false);
      row("(chain normalisers)", "chain").factors++;
    }
  }

  const Model& m_;
  const Instances& in_;
  const ParameterSet* ps_;
  const GrounderParams& params_;
  GroundModel g_;
  std::map<std::string, std::string> typeOf_;
  std::map<std::string, std::vector<std::string>> inst_;
  std::map<std::string, std::set<std::vector<std::string>>> rels_;
  std::map<std::string, std::unordered_map<std::string, VarId>> vars_;  // template -> key -> id
  // Per template: its variables by instance positions, first parameter fastest
  // (kNoVar: excluded by the condition); ids empty when the table would be too large.
  struct VarTable {
    std::vector<const std::vector<std::string>*> lists;
    std::vector<std::size_t> strides;
    std::vector<VarId> ids;
  };
  static constexpr VarId kNoVar = std::numeric_limits<VarId>::max();
  static constexpr double kMaxDenseTable = double(std::size_t{1} << 22);
  std::map<std::string, VarTable> tables_;
  mutable std::unordered_map<const Atom*, const VarTable*> atomTable_;
  mutable std::unordered_map<const Atom*, bool> atomIsRelation_;
  std::vector<FactorLinks> links_;
  bool anyParents_ = false;
  std::map<std::string, std::shared_ptr<const Declaration>> declarations_;
};

}  // namespace

GroundModel Grounder::ground(const Model& model, const Instances& instances, const ParameterSet* parameters) const {
  return Run(model, instances, parameters, params_).run();
}

}  // namespace loci::dsl
