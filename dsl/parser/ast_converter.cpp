#include "dsl/parser/ast_converter.h"

#include <algorithm>

namespace loci::dsl::parser {

SourcePos AstConverter::at(iterator_type it) const {
  const auto lc = lines_.at(static_cast<std::size_t>(it - text_.begin()));
  return SourcePos{file_, lc.line, lc.column};
}

void AstConverter::requireLevel(std::size_t level, const x3::position_tagged& node) const {
  if (level > limits_.maxNesting) throw ParseError(pos(node), nestingLimitMessage(limits_), text_);
}

SourcePos AstConverter::pos(const x3::position_tagged& node) const {
  auto range = handler_.position_of(node);
  if (range.begin() == range.end() && node.id_first < 0) return SourcePos{file_, 0, 0};
  return at(skipBlank(range.begin(), text_.end()));
}

Value AstConverter::value(const ast::Value& v) const {
  Value out;
  out.pos = pos(v);
  if (const auto* d = boost::get<double>(&v.get())) {
    out.kind = Value::Kind::Number;
    out.number = *d;
  } else if (const auto* p = boost::get<ast::ParamRef>(&v.get())) {
    out.kind = Value::Kind::Param;
    out.text = p->path;
    if (p->fallback) {
      out.hasFallback = true;
      out.number = *p->fallback;
    }
  } else {
    out.kind = Value::Kind::Name;
    out.text = boost::get<std::string>(v.get());
  }
  return out;
}

Binder AstConverter::binder(const ast::Binder& b) const { return Binder{b.var, b.type, pos(b)}; }

std::vector<Binder> AstConverter::binders(const std::vector<ast::Binder>& bs) const {
  std::vector<Binder> out;
  for (const auto& b : bs) out.push_back(binder(b));
  return out;
}

Atom AstConverter::atom(const ast::Atom& a) const { return Atom{a.name, a.args, pos(a)}; }

Formula AstConverter::nestedChain(const ast::Chain& c, std::size_t level) const {
  const std::size_t n = c.rest.size();
  // The operators sit at levels level .. level + n - 1: name the first one too deep.
  if (level + n > limits_.maxNesting)
    throw ParseError(pos(c.rest[std::min(n - 1, limits_.maxNesting + 1 - level)]), nestingLimitMessage(limits_), text_);
  const Formula::Kind kind = c.rest.front().op == "->" ? Formula::Kind::Implies : Formula::Kind::Iff;
  auto node = [kind](Formula lhs, Formula rhs) {
    Formula f;
    f.kind = kind;
    f.pos = lhs.pos;
    f.children.reserve(2);
    f.children.push_back(std::move(lhs));
    f.children.push_back(std::move(rhs));
    return f;
  };
  if (kind == Formula::Kind::Implies) {
    // Right associative: a -> b -> c is a -> (b -> c); parts[k] sits at level + k + 1.
    Formula acc = operand(c.rest.back().operand, level + n);
    for (std::size_t k = n; k-- > 0;)
      acc = node(operand(k == 0 ? c.first : c.rest[k - 1].operand, level + k + 1), std::move(acc));
    return acc;
  }
  // Left associative: ((a <-> b) <-> c); the first operand sits deepest.
  Formula acc = operand(c.first, level + n);
  for (std::size_t k = 0; k < n; ++k) acc = node(std::move(acc), operand(c.rest[k].operand, level + n - k));
  return acc;
}

Formula AstConverter::chain(const ast::Chain& c, std::size_t level) const {
  if (c.rest.empty()) return operand(c.first, level);
  const std::string& op = c.rest.front().op;
  if (op == "->" || op == "<->") return nestedChain(c, level);
  Formula f;
  f.kind = (op == "&" || op == "and") ? Formula::Kind::And : Formula::Kind::Or;
  auto add = [&](Formula g) {
    if (g.kind == f.kind) {
      for (auto& k : g.children) f.children.push_back(std::move(k));
    } else {
      f.children.push_back(std::move(g));
    }
  };
  add(operand(c.first, level + 1));
  for (const auto& t : c.rest) add(operand(t.operand, level + 1));
  f.pos = f.children.front().pos;
  return f;
}

Formula AstConverter::operand(const ast::Operand& o, std::size_t level) const {
  requireLevel(level, o);
  struct Visitor {
    const AstConverter& c;
    std::size_t level;
    Formula operator()(const ast::Comparison& cmp) const {
      Formula f;
      f.kind = cmp.op == "==" ? Formula::Kind::Equal : Formula::Kind::NotEqual;
      f.pos = c.pos(cmp);
      if (const auto* a = boost::get<ast::Atom>(&cmp.lhs.get())) {
        f.atom = c.atom(*a);
      } else {
        f.lhsVar = boost::get<std::string>(cmp.lhs.get());
      }
      f.rhsName = cmp.rhs;
      return f;
    }
    Formula operator()(const ast::Atom& a) const {
      Formula f;
      f.pos = c.pos(a);
      if (a.args.empty() && (a.name == "true" || a.name == "false") && c.isBoolLiteral(a)) {
        f.kind = a.name == "true" ? Formula::Kind::True : Formula::Kind::False;
        return f;
      }
      f.kind = Formula::Kind::Atom;
      f.atom = c.atom(a);
      return f;
    }
    Formula operator()(const ast::Unary& u) const {
      Formula f;
      f.kind = Formula::Kind::Not;
      f.pos = c.pos(u);
      f.children.push_back(c.operand(u.operand, level + 1));
      return f;
    }
    Formula operator()(const ast::Quantified& q) const {
      Formula f;
      f.kind = q.quantifier == "forall" ? Formula::Kind::Forall : Formula::Kind::Exists;
      f.pos = c.pos(q);
      f.binders = c.binders(q.binders);
      f.children.push_back(c.chain(q.body, level + 1));
      if (q.condition) {
        f.hasCondition = true;
        f.children.push_back(c.chain(*q.condition, level + 1));
      }
      return f;
    }
    Formula operator()(const ast::Chain& ch) const { return c.chain(ch, level); }  // parentheses
  };
  return boost::apply_visitor(Visitor{*this, level}, o.get());
}

bool AstConverter::isBoolLiteral(const ast::Atom& a) const {
  auto range = handler_.position_of(a);
  std::string s(range.begin(), range.end());
  return s.find('(') == std::string::npos;
}

std::optional<Formula> AstConverter::optionalChain(const boost::optional<ast::Chain>& c) const {
  if (!c) return std::nullopt;
  return chain(*c, 0);
}

DomainDecl AstConverter::domain(const ast::Domain& d) const {
  DomainDecl out;
  out.name = d.name;
  out.pos = pos(d);
  if (const auto* r = boost::get<ast::Range>(&d.body.get())) {
    out.isRange = true;
    out.lo = r->lo;
    out.hi = r->hi;
    // The semantic pass refuses an empty or too large range (rangeSpan: no overflow).
    if (r->lo <= r->hi && rangeSpan(r->lo, r->hi) < limits_.maxRangeStates) {
      out.states.reserve(static_cast<std::size_t>(rangeSpan(r->lo, r->hi)) + 1);
      for (long v = r->lo;; ++v) {
        out.states.push_back(std::to_string(v));
        if (v == r->hi) break;
      }
    }
  } else {
    out.states = boost::get<std::vector<std::string>>(d.body.get());
  }
  return out;
}

Statement AstConverter::statement(const ast::Statement& s) const {
  struct Visitor {
    const AstConverter& c;
    Statement operator()(const ast::Include& i) const { return IncludeDecl{i.path, c.pos(i)}; }
    Statement operator()(const ast::Domain& d) const { return c.domain(d); }
    Statement operator()(const ast::TypeDecl&) const { return IncludeDecl{}; }  // expanded by caller
    Statement operator()(const ast::Relation& r) const { return RelationDecl{r.name, r.types, c.pos(r)}; }
    Statement operator()(const ast::Const& k) const { return ConstDecl{k.name, c.value(k.value), c.pos(k)}; }
    Statement operator()(const ast::Var& v) const {
      VarDecl out;
      out.name = v.name;
      out.params = c.binders(v.params);
      out.domain = v.domain.name;
      out.domainPos = c.pos(v.domain);
      out.condition = c.optionalChain(v.condition);
      out.pos = c.pos(v);
      return out;
    }
    Statement operator()(const ast::Evidence& e) const {
      return EvidenceDecl{e.name, c.binders(e.params), c.atom(e.target), c.pos(e)};
    }
    Statement operator()(const ast::Factor& f) const {
      FactorDecl out;
      out.kind = f.kind == "cpt"       ? FactorDecl::Kind::Cpt
                 : f.kind == "poisson" ? FactorDecl::Kind::Poisson
                 : f.kind == "function" ? FactorDecl::Kind::Function
                                       : FactorDecl::Kind::Potential;
      out.name = f.name;
      for (const auto& a : f.children) out.children.push_back(c.atom(a));
      for (const auto& a : f.parents) out.parents.push_back(c.atom(a));
      out.binders = c.binders(f.binders);
      out.condition = c.optionalChain(f.condition);
      for (const auto& e : f.entries) {
        Entry entry;
        entry.key = e.key;
        for (const auto& v : e.values) entry.values.push_back(c.value(v));
        entry.pos = c.pos(e);
        out.entries.push_back(std::move(entry));
      }
      out.pos = c.pos(f);
      return out;
    }
    Statement operator()(const ast::FormulaDecl& f) const {
      FormulaDecl out;
      out.name = f.name;
      out.mode = f.weight.mode == "hard"     ? FormulaDecl::Mode::Hard
                 : f.weight.mode == "weight" ? FormulaDecl::Mode::LogWeight
                                             : FormulaDecl::Mode::Probability;
      out.pos = c.pos(f);
      if (f.weight.value) {
        out.weight = c.value(*f.weight.value);
      } else {
        out.weight.kind = Value::Kind::Name;  // no value given: the semantic pass checks
        out.weight.pos = out.pos;
      }
      out.body = c.chain(f.body, 0);
      return out;
    }
  };
  return boost::apply_visitor(Visitor{*this}, s.get());
}

void AstConverter::append(const ast::Statement& s, std::vector<Statement>& out) const {
  if (const auto* t = boost::get<ast::TypeDecl>(&s.get())) {
    for (const auto& n : t->names) out.push_back(TypeDecl{n, pos(*t)});
    return;
  }
  out.push_back(statement(s));
}

}  // namespace loci::dsl::parser
