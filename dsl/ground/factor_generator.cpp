#include "dsl/ground/factor_generator.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "dsl/ground/hard_table_index.h"
#include "dsl/semantic/table_checker.h"
#include "engine/base/error.h"

namespace loci::dsl {

namespace {

const Entry* entryFor(const FactorDecl& f, const std::vector<std::string>& key) {
  const Entry* fallback = nullptr;
  for (const auto& e : f.entries) {
    if (e.key == key || (e.key.empty() && key.empty())) return &e;
    if (e.key.size() == 1 && e.key[0] == "default") fallback = &e;
  }
  return fallback;
}

// The storage index (engine/graph/factor.h) in f of entry t of a table over `order`
// (first fastest), f's scope being the same variables sorted by id.
std::size_t storageIndex(const Factor& f, const std::vector<VarId>& order, const std::vector<std::size_t>& cards,
                         std::size_t t) {
  std::size_t out = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    out += (t % cards[k]) * f.stride(order[k]);
    t /= cards[k];
  }
  return out;
}

}  // namespace

void FactorGenerator::fail(const SourcePos& pos, const std::string& msg) const {
  throw GroundingError(pos, msg, m_.source(pos.file));
}

std::shared_ptr<const Declaration> FactorGenerator::declaration(const std::string& name, const SourcePos& pos) {
  auto& d = declarations_[name];
  if (!d) d = std::make_shared<Declaration>(Declaration{name, pos});
  return d;
}

void FactorGenerator::addFactor(Factor f, Provenance prov, std::vector<VarId> children, std::vector<VarId> parents,
                                bool selfNormalised) {
  g_.graph.addFactor(std::move(f));
  g_.provenance.push_back(std::move(prov));
  chains_.add(std::move(children), std::move(parents), selfNormalised);
}

void FactorGenerator::addUndirected(Factor f, Provenance prov) {
  g_.graph.addFactor(std::move(f));
  g_.provenance.push_back(std::move(prov));
  chains_.addUndirected();
}

void FactorGenerator::addEvidence(const std::vector<BoundObservation>& observations) {
  for (const auto& e : observations) {
    g_.graph.addFactor(Factor({e.var}, {2}, {1.0 - e.p, e.p}));
    g_.provenance.push_back(Provenance{declaration(e.decl->name, e.decl->pos), e.bindings, FactorRole::Evidence});
    g_.report.row(e.decl->name, "evidence").factors++;
  }
}

std::string FactorGenerator::interpolate(const Value& v, const Env& env, const std::vector<std::string>* states) const {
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

double FactorGenerator::value(const Value& v, const Env& env, const std::vector<std::string>* states,
                              ParamRead* read) const {
  switch (v.kind) {
    case Value::Kind::Number: return v.number;
    case Value::Kind::Name: return value(m_.constants.at(v.text).value, env, nullptr, read);
    case Value::Kind::Param: {
      const std::string path = interpolate(v, env, states);
      auto x = ps_ ? ps_->lookup(path) : std::nullopt;
      if (!x && v.hasFallback) x = v.number;
      if (!x && read && params_.placeholderParameters) x = read->placeholder;
      if (!x && (!ps_ || ps_->empty())) fail(v.pos, "parameter '" + path + "' needs a parameter file (--kb FILE)");
      if (!x) fail(v.pos, "unknown parameter '" + path + "': " + ps_->explainMissing(path));
      if (!std::isfinite(*x)) fail(v.pos, "parameter '" + path + "' is not finite");
      if (read) read->value = uses_.value(path, *x, v.pos);
      return *x;
    }
  }
  return 0.0;
}

std::vector<std::vector<std::string>> FactorGenerator::configurations(const std::vector<VarId>& vars) const {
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

void FactorGenerator::groundFactor(const FactorDecl& f) {
  auto& rowRef = g_.report.row(f.name, toString(f.kind));
  Env env;
  b_.forEachBinding(f.binders, env, f.condition ? &*f.condition : nullptr, [&] {
    std::vector<VarId> children, parents;
    for (const auto& a : f.children) children.push_back(b_.requireVar(a, env, toString(f.kind) + " '" + f.name + "'"));
    for (const auto& a : f.parents) parents.push_back(b_.requireVar(a, env, toString(f.kind) + " '" + f.name + "'"));
    std::vector<VarId> scope = children;
    scope.insert(scope.end(), parents.begin(), parents.end());
    std::set<VarId> unique(scope.begin(), scope.end());
    if (unique.size() != scope.size())
      fail(f.pos, "a variable appears twice in the scope of " + toString(f.kind) + " '" + f.name + "' for " + describe(env));
    std::vector<std::size_t> cards;
    for (VarId v : scope) cards.push_back(g_.graph.variable(v).card());
    std::vector<ParamUse> uses;
    std::vector<double> values = f.kind == FactorDecl::Kind::Potential ? potentialTable(f, env, scope, tableSize(cards), uses)
                                                                       : conditionalTable(f, env, children[0], parents, uses);
    storeUses(std::move(uses), scope, cards);
    const bool self = f.kind != FactorDecl::Kind::Potential;
    addFactor(Factor(scope, cards, values), Provenance{declaration(f.name, f.pos), describe(env), FactorRole::Model}, children,
              parents, self);
    rowRef.factors++;
  });
}

void FactorGenerator::storeUses(std::vector<ParamUse> uses, const std::vector<VarId>& scope,
                                const std::vector<std::size_t>& cards) {
  if (uses.empty()) return;
  const Factor layout = Factor::constant(scope, cards, 0.0);  // the storage order of the factor to come
  for (ParamUse& u : uses) {
    u.factor = g_.graph.numFactors();
    for (std::size_t& e : u.entries) e = storageIndex(layout, scope, cards, e);
    uses_.add(std::move(u));
  }
}

std::vector<double> FactorGenerator::conditionalTable(const FactorDecl& f, const Env& env, VarId child,
                                                      const std::vector<VarId>& parents, std::vector<ParamUse>& uses) const {
  const Variable& c = g_.graph.variable(child);
  const std::size_t childCard = c.card();
  const auto configs = configurations(parents);
  std::vector<double> values(childCard * configs.size(), 0.0);
  for (std::size_t pi = 0; pi < configs.size(); ++pi) {
    const Entry* e = entryFor(f, configs[pi]);
    if (!e) fail(f.pos, "no entry for " + joinKey(configs[pi]));
    std::vector<std::string> states{""};
    states.insert(states.end(), configs[pi].begin(), configs[pi].end());
    double* row = &values[childCard * pi];
    ParamUse use;
    for (std::size_t s = 0; s < childCard; ++s) use.entries.push_back(childCard * pi + s);
    if (f.kind == FactorDecl::Kind::Cpt) {
      use.role = ParamRole::CptEntry;
      for (std::size_t s = 0; s < childCard; ++s) {
        states[0] = c.states()[s];
        ParamRead read{1.0 / static_cast<double>(childCard)};
        row[s] = value(e->values[s], env, &states, &read);
        use.values.push_back(read.value);
      }
      checkCptRow(*e, row, childCard);
    } else if (f.kind == FactorDecl::Kind::Poisson) {
      use.role = ParamRole::PoissonRate;
      ParamRead read;
      const double lambda = value(e->values[0], env, &states, &read);
      if (!(lambda >= 0.0)) fail(e->values[0].pos, "poisson rate must be >= 0 (it is " + std::to_string(lambda) + ")");
      const std::vector<double> logRow = truncatedPoissonLogRow(lambda, childCard - 1);
      for (std::size_t s = 0; s < childCard; ++s) row[s] = std::exp(logRow[s]);
      use.values.push_back(read.value);
    } else {
      const Value& target = e->values[0];
      const std::string name = target.kind == Value::Kind::Number ? std::to_string(static_cast<long>(target.number)) : target.text;
      for (std::size_t s = 0; s < childCard; ++s) row[s] = c.states()[s] == name ? 1.0 : 0.0;
    }
    const bool readsParameter = std::any_of(use.values.begin(), use.values.end(),
                                            [](std::size_t v) { return v != ParamUse::kLiteral; });
    if (readsParameter) uses.push_back(std::move(use));
  }
  return values;
}

void FactorGenerator::checkCptRow(const Entry& e, const double* row, std::size_t n) const {
  double sum = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    if (!(row[s] >= 0.0 && row[s] <= 1.0)) fail(e.pos, "cpt entries are probabilities in [0, 1] (found " + std::to_string(row[s]) + ")");
    sum += row[s];
  }
  const std::string problem = cptRowSumProblem(e, sum);
  if (!problem.empty()) fail(e.pos, problem);
}

std::vector<double> FactorGenerator::potentialTable(const FactorDecl& f, const Env& env, const std::vector<VarId>& scope,
                                                    std::size_t size, std::vector<ParamUse>& uses) const {
  std::vector<double> values(size, 0.0);
  const auto read = [&](std::size_t i, const Value& v, const std::vector<std::string>* states) {
    ParamRead r;
    values[i] = value(v, env, states, &r);
    if (r.value != ParamUse::kLiteral) uses.push_back(ParamUse{ParamRole::Potential, 0, {i}, {r.value}});
  };
  if (f.entries.size() == 1 && f.entries[0].key.empty()) {
    for (std::size_t i = 0; i < values.size(); ++i) read(i, f.entries[0].values[i], nullptr);
  } else {
    const auto configs = configurations(scope);
    for (std::size_t i = 0; i < configs.size(); ++i) {
      const Entry* e = entryFor(f, configs[i]);
      if (!e) fail(f.pos, "no entry for " + joinKey(configs[i]));
      read(i, e->values[0], &configs[i]);
    }
  }
  for (double x : values)
    if (!(std::isfinite(x) && x >= 0.0)) fail(f.pos, "potential '" + f.name + "' has a value outside [0, inf)");
  return values;
}

Prop FactorGenerator::prop(const Formula& f, Env& env) const {
  using K = Formula::Kind;
  switch (f.kind) {
    case K::True: return Prop::constant(true);
    case K::False: return Prop::constant(false);
    case K::Atom: {
      if (b_.isRelation(f.atom)) return Prop::constant(b_.condition(f, env));
      auto v = b_.atomVar(f.atom, env);
      return v ? Prop::literal(*v, 1) : Prop::constant(false);
    }
    case K::Equal:
    case K::NotEqual: {
      Prop p;
      if (!f.lhsVar.empty()) {
        p = Prop::constant(*lookupEnv(env, f.lhsVar) == *lookupEnv(env, f.rhsName));
      } else {
        auto v = b_.atomVar(f.atom, env);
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
      b_.forEachBinding(f.binders, env, f.hasCondition ? &f.children[1] : nullptr,
                     [&] { kids.push_back(prop(f.children[0], env)); });
      return f.kind == K::Forall ? Prop::conjunction(std::move(kids)) : Prop::disjunction(std::move(kids));
    }
  }
  return Prop::constant(true);
}

void FactorGenerator::groundFormula(const FormulaDecl& f) {
  auto& rowRef = g_.report.row(f.name, "formula");
  // Leading universal quantifiers are the grounding bindings: one factor each.
  std::vector<const Formula*> levels;
  const Formula* body = &f.body;
  while (body->kind == Formula::Kind::Forall) {
    levels.push_back(body);
    body = &body->children[0];
  }
  double whenTrue = 1.0, whenFalse = 0.0;
  Env env0;
  ParamRead weight;
  if (f.mode == FormulaDecl::Mode::LogWeight) {
    weight.placeholder = 0.0;
    whenTrue = std::exp(value(f.weight, env0, nullptr, &weight));
    whenFalse = 1.0;
  } else if (f.mode == FormulaDecl::Mode::Probability) {
    weight.placeholder = 0.5;
    whenTrue = value(f.weight, env0, nullptr, &weight);
    if (!(whenTrue >= 0.0 && whenTrue <= 1.0)) fail(f.weight.pos, "formula probability must be in [0, 1]");
    whenFalse = 1.0 - whenTrue;
  }
  const ParamRole weightRole = f.mode == FormulaDecl::Mode::LogWeight ? ParamRole::LogWeight : ParamRole::Probability;
  Env env;
  const auto decl = declaration(f.name, f.pos);
  const bool dedupe = params_.dropDuplicateHardFactors && f.mode == FormulaDecl::Mode::Hard;
  HardTableIndex seen;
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
  // The entries where the formula holds, for the value it reads (when it reads one;
  // none for a formula false whatever the variables).
  const auto recordWeight = [&](const Prop* reduced) {
    if (weight.value == ParamUse::kLiteral) return;
    ParamUse use{weightRole, g_.graph.numFactors(), {}, {weight.value}};
    if (reduced) {
      const Factor holds = compiler.table(*reduced, 1.0, 0.0);
      for (std::size_t e = 0; e < holds.size(); ++e)
        if (holds[e] > 0.0) use.entries.push_back(e);
    }
    uses_.add(std::move(use));
  };
  std::function<void(std::size_t)> rec = [&](std::size_t level) {
    if (level < levels.size()) {
      const Formula* q = levels[level];
      b_.forEachBinding(q->binders, env, q->hasCondition ? &q->children[1] : nullptr, [&] { rec(level + 1); });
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
      recordWeight(nullptr);
      addFactor(Factor::scalar(whenFalse), Provenance{decl, bindings, FactorRole::Model}, {}, {}, false);
      rowRef.factors++;
      return;
    }
    Prop reduced = compiler.reduce(std::move(p));
    Factor t = compiler.table(reduced, whenTrue, whenFalse);
    if (dedupe && seen.isDuplicate(t, g_.graph)) return;
    recordWeight(&reduced);
    addUndirected(std::move(t), Provenance{decl, std::move(bindings), FactorRole::Model});
    rowRef.factors++;
  };
  rec(0);
}

}  // namespace loci::dsl
