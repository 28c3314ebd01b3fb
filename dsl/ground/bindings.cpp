#include "dsl/ground/bindings.h"

#include "engine/base/error.h"

namespace loci::dsl {

namespace {

std::string pathOr(const std::string& path, const std::string& fallback) { return path.empty() ? fallback : path; }

// The instances bound to an atom's arguments, joined into one lookup key.
std::string key(const std::vector<std::string>& a) {
  std::string k;
  for (const auto& x : a) {
    k += x;
    k += '\x1f';
  }
  return k;
}

}  // namespace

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

Bindings::Bindings(const Model& m, const Instances& in) : m_(m) {
  for (const auto& [type, names] : in.instances()) {
    if (!m_.types.count(type)) throw DataError(Instances::typePath(type), "unknown type '" + type + "': the model declares no such type");
    for (const auto& n : names) {
      typeOf_[n.name] = type;
      inst_[type].push_back(n.name);
    }
  }
  for (const auto& [name, tuples] : in.relations()) {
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

void Bindings::fail(const SourcePos& pos, const std::string& msg) const {
  throw GroundingError(pos, msg, m_.source(pos.file));
}

void Bindings::checkInstance(const std::string& name, const std::string& type, const std::string& path) const {
  auto it = typeOf_.find(name);
  if (it == typeOf_.end()) throw DataError(path, "unknown instance '" + name + "'");
  if (it->second != type) throw DataError(path, "instance '" + name + "' is a " + it->second + ", expected a " + type);
}

const std::vector<std::string>& Bindings::instancesOf(const std::string& type) const {
  static const std::vector<std::string> none;
  auto it = inst_.find(type);
  return it == inst_.end() ? none : it->second;
}

void Bindings::forEachBinding(const std::vector<Binder>& binders, Env& env, const Formula* cond,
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

std::string Bindings::atomKey(const Atom& a, const Env& env) const {
  std::string k;
  for (const auto& x : a.args) {
    k += *lookupEnv(env, x);
    k += '\x1f';
  }
  return k;
}

bool Bindings::isRelation(const Atom& a) const {
  auto it = atomIsRelation_.find(&a);
  if (it == atomIsRelation_.end()) it = atomIsRelation_.emplace(&a, m_.relations.count(a.name) > 0).first;
  return it->second;
}

std::vector<std::string> Bindings::args(const Atom& a, const Env& env) const {
  std::vector<std::string> out;
  for (const auto& x : a.args) out.push_back(*lookupEnv(env, x));
  return out;
}

bool Bindings::condition(const Formula& f, Env& env) const {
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

std::size_t Bindings::addVariables(const VarDecl& v, GroundModel& g) {
  std::size_t count = 0;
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
    const VarId id = g.graph.addVariable(Variable(groundName(v.name, a), domain.states));
    g.auxiliary.push_back(false);
    g.variableTemplate.push_back(v.name);
    vars_[v.name][key(a)] = id;
    if (!table.ids.empty()) table.ids[index] = id;
    count++;
  });
  return count;
}

std::optional<VarId> Bindings::groundVar(const std::string& tmpl, const std::vector<std::string>& a) const {
  return groundVarByKey(tmpl, key(a));
}

std::optional<VarId> Bindings::groundVarByKey(const std::string& tmpl, const std::string& k) const {
  auto t = vars_.find(tmpl);
  if (t == vars_.end()) return std::nullopt;
  auto it = t->second.find(k);
  if (it == t->second.end()) return std::nullopt;
  return it->second;
}

// By instance positions in the template's dense table when every argument is bound by
// a quantifier over the parameter's type, else by name.
std::optional<VarId> Bindings::atomVar(const Atom& a, const Env& env) const {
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

VarId Bindings::requireVar(const Atom& atom, const Env& env, const std::string& decl) const {
  const auto a = args(atom, env);
  auto v = groundVar(atom.name, a);
  if (!v)
    fail(atom.pos, "'" + groundName(atom.name, a) + "' does not exist (the condition of template '" + atom.name +
                       "' excludes it), so " + decl + " cannot be grounded for " + describe(env));
  return *v;
}

std::vector<BoundObservation> Bindings::observations(const Instances& in) const {
  std::vector<BoundObservation> out;
  for (const auto& [name, observations] : in.observations()) {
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
      out.push_back(BoundObservation{&e, *v, o.p, describe(env)});
    }
  }
  return out;
}

}  // namespace loci::dsl
