// The semantic pass. Checks run in declaration order; the first problem throws.
#include "dsl/semantic/semantic.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "dsl/semantic/table_checker.h"

namespace loci::dsl {

const std::string& Model::source(const std::string& file) const {
  static const std::string none;
  auto it = program.sources.find(file);
  return it == program.sources.end() ? none : it->second;
}

namespace {

using Scope = std::map<std::string, std::string>;  // bound variable -> type

class Checker {
 public:
  Checker(Model& m, const ParameterSet* params, const DslLimits& limits)
      : m_(m), params_(params), limits_(limits), tables_(m, params, limits) {}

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

  // An atom of a formula: a relation, or (outside conditions) a bool variable template.
  // Leaves are checked apart from formula() and never inlined into it: their message
  // temporaries would otherwise widen every frame of formula()'s recursion (several KB
  // a level under ASan, which overflowed 8 MB at a raised nesting limit of 4,000).
  [[gnu::noinline]] void atomFormula(const Formula& f, const Scope& scope, bool condition) const {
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
  }

  // `x == y`, `x != y` of instances, or a template compared with a state.
  [[gnu::noinline]] void comparison(const Formula& f, const Scope& scope, bool condition) const {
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
  }

  // condition: only relations and comparisons of instances (known at grounding time).
  // `depth` is f's level in its formula; the parser bounds it too, but a Program may be
  // built by hand, and the grounder's passes recurse as deep.
  void formula(const Formula& f, const Scope& scope, bool condition, std::size_t depth = 0) const {
    using K = Formula::Kind;
    if (depth > limits_.maxNesting) fail(f.pos, nestingLimitMessage(limits_));
    switch (f.kind) {
      case K::True:
      case K::False: return;
      case K::Atom: return atomFormula(f, scope, condition);
      case K::Equal:
      case K::NotEqual: return comparison(f, scope, condition);
      case K::Forall:
      case K::Exists: {
        Scope inner = bind(f.binders, scope, "quantifier");
        if (f.hasCondition) formula(f.children[1], inner, true, depth + 1);
        formula(f.children[0], inner, condition, depth + 1);
        return;
      }
      default:
        for (const auto& c : f.children) formula(c, scope, condition, depth + 1);
    }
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
    const std::string range = std::to_string(d.lo) + ".." + std::to_string(d.hi);
    if (d.isRange && d.lo > d.hi) fail(d.pos, "empty range " + range);
    if (d.isRange && rangeSpan(d.lo, d.hi) >= limits_.maxRangeStates)
      fail(d.pos, "range " + range + " is too large: more than the limit of " + std::to_string(limits_.maxRangeStates) +
                      " states (DslLimits::maxRangeStates)");
    if (d.isRange && d.states.size() != rangeSpan(d.lo, d.hi) + 1)
      fail(d.pos, "range " + range + " has " + std::to_string(rangeSpan(d.lo, d.hi) + 1) + " states, its domain lists " +
                      std::to_string(d.states.size()));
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
    knownNumber(m_, params_, c.value);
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

  void statement(const FactorDecl& f) {
    declare(f.name, f.pos, toString(f.kind));
    Scope scope = bind(f.binders, {}, toString(f.kind));
    if (f.condition) formula(*f.condition, scope, true);
    std::vector<const VarDecl*> children, parents;
    for (const auto& a : f.children) children.push_back(&templateAtom(a, scope));
    for (const auto& a : f.parents) parents.push_back(&templateAtom(a, scope));
    tables_.check(f, children, parents);
    for (const auto* p : parents)
      for (const auto* c : children) edges_.push_back({p->name, c->name, f.pos});
    m_.factors.push_back(f);
  }

  void statement(const FormulaDecl& f) {
    declare(f.name, f.pos, "formula");
    if (f.mode == FormulaDecl::Mode::Hard) {
      if (f.weight.kind != Value::Kind::Name || !f.weight.text.empty())
        fail(f.weight.pos, "a hard formula takes no weight");
    } else {
      if (f.weight.kind == Value::Kind::Name && f.weight.text.empty())
        fail(f.pos, std::string("missing value after '") + (f.mode == FormulaDecl::Mode::LogWeight ? "weight" : "prob") + "'");
      auto x = knownNumber(m_, params_, f.weight);
      if (x && !std::isfinite(*x)) fail(f.weight.pos, "formula weight must be finite");
      if (x && f.mode == FormulaDecl::Mode::Probability && !(*x >= 0.0 && *x <= 1.0))
        fail(f.weight.pos, "formula probability must be in [0, 1]");
    }
    formula(f.body, {}, false);
    m_.formulas.push_back(f);
  }

  // Depth-first over the template edges, with an explicit stack: a chain of templates
  // may be as long as the model.
  void checkCycles() const {
    std::map<std::string, std::vector<const Edge*>> out;
    for (const auto& e : edges_) out[e.from].push_back(&e);
    std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
    struct Frame {
      const std::string* vertex;
      std::size_t next = 0;  // the next edge of vertex to follow
    };
    for (const auto& root : edges_) {
      if (state[root.from] != 0) continue;
      std::vector<Frame> stack{{&root.from}};
      std::vector<const Edge*> path;  // the edges from root to stack.back()
      state[root.from] = 1;
      while (!stack.empty()) {
        const std::string& v = *stack.back().vertex;
        const auto& edges = out[v];
        if (stack.back().next == edges.size()) {
          state[v] = 2;
          stack.pop_back();
          if (!path.empty()) path.pop_back();
          continue;
        }
        const Edge* e = edges[stack.back().next++];
        if (state[e->to] == 1) {
          path.push_back(e);
          std::string cyc = e->to;
          std::size_t start = 0;
          for (std::size_t i = 0; i < path.size(); ++i)
            if (path[i]->from == e->to) { start = i; break; }
          for (std::size_t i = start; i < path.size(); ++i) cyc += " -> " + path[i]->to;
          fail(e->pos, "directed cycle: " + cyc);
        }
        if (state[e->to] == 0) {
          state[e->to] = 1;
          path.push_back(e);
          stack.push_back({&e->to});
        }
      }
    }
  }

 private:
  struct Edge {
    std::string from, to;
    SourcePos pos;
  };
  Model& m_;
  const ParameterSet* params_;
  const DslLimits& limits_;
  TableChecker tables_;
  std::map<std::string, SourcePos> names_;
  std::vector<Edge> edges_;
};

}  // namespace

Model checkModel(Program program, const ParameterSet* parameters, const DslLimits& limits) {
  Model m;
  m.program = std::move(program);
  Checker(m, parameters, limits).statements();
  return m;
}

}  // namespace loci::dsl
