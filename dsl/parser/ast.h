// The X3 syntax tree of the model language: what the grammar synthesises. Internal to
// dsl/ (it uses Boost); ast_converter.h converts it into dsl/parser/program.h. Every
// node derives from x3::position_tagged, filled by annotate_on_success (error_handler.h).
#pragma once

#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <boost/spirit/home/x3/support/ast/variant.hpp>
#include <string>
#include <vector>

namespace loci::dsl::ast {

namespace x3 = boost::spirit::x3;

// Single-member structs confuse X3's attribute collapsing, so these carry a spare
// member filled by x3::attr.
struct ParamRef : x3::position_tagged {
  std::string path;
  boost::optional<double> fallback;
};

struct Value : x3::variant<double, ParamRef, std::string>, x3::position_tagged {
  using base_type::base_type;
  using base_type::operator=;
};

struct Binder : x3::position_tagged {
  std::string var;
  std::string type;
};

struct Atom : x3::position_tagged {
  std::string name;
  std::vector<std::string> args;
};

struct Chain;
struct Unary;
struct Quantified;


// Left side of a comparison: a template atom or a bound variable.
struct Term : x3::variant<Atom, std::string>, x3::position_tagged {
  using base_type::base_type;
  using base_type::operator=;
};

struct Comparison : x3::position_tagged {
  Term lhs;
  std::string op;  // "==" | "!="
  std::string rhs;
};

struct Operand : x3::variant<Comparison, Atom, x3::forward_ast<Unary>, x3::forward_ast<Quantified>,
                             x3::forward_ast<Chain>>,
                 x3::position_tagged {
  using base_type::base_type;
  using base_type::operator=;
};

struct Tail : x3::position_tagged {
  std::string op;
  Operand operand;
};

// first op operand op operand ...: one precedence level of binary operators.
struct Chain : x3::position_tagged {
  Operand first;
  std::vector<Tail> rest;
};

struct Unary : x3::position_tagged {
  std::string op;
  Operand operand;
};

struct Quantified : x3::position_tagged {
  std::string quantifier;  // "forall" | "exists"
  std::vector<Binder> binders;
  boost::optional<Chain> condition;
  Chain body;
};

struct Include : x3::position_tagged {
  std::string path;
  std::string spare;
};

struct Range {
  long lo = 0;
  long hi = 0;
};

struct DomainBody : x3::variant<Range, std::vector<std::string>> {
  using base_type::base_type;
  using base_type::operator=;
};

struct Domain : x3::position_tagged {
  std::string name;
  DomainBody body;
};

struct TypeDecl : x3::position_tagged {
  std::vector<std::string> names;
  std::string spare;
};

struct Relation : x3::position_tagged {
  std::string name;
  std::vector<std::string> types;
};

struct Const : x3::position_tagged {
  std::string name;
  Value value;
};

struct DomainRef : x3::position_tagged {
  std::string name;
  std::string spare;
};

struct Var : x3::position_tagged {
  std::string name;
  std::vector<Binder> params;
  DomainRef domain;
  boost::optional<Chain> condition;
};

struct Evidence : x3::position_tagged {
  std::string name;
  std::vector<Binder> params;
  Atom target;
};

struct Entry : x3::position_tagged {
  std::vector<std::string> key;
  std::vector<Value> values;
};

struct Factor : x3::position_tagged {
  std::string kind;
  std::string name;
  std::vector<Atom> children;
  std::vector<Atom> parents;
  std::vector<Binder> binders;
  boost::optional<Chain> condition;
  std::vector<Entry> entries;
};

struct Weight {
  std::string mode;  // "hard" | "weight" | "prob"
  boost::optional<Value> value;
};

struct FormulaDecl : x3::position_tagged {
  std::string name;
  Weight weight;
  Chain body;
};

struct Statement : x3::variant<Include, Domain, TypeDecl, Relation, Const, Var, Evidence, Factor, FormulaDecl>,
                   x3::position_tagged {
  using base_type::base_type;
  using base_type::operator=;
};

using Program = std::vector<Statement>;

}  // namespace loci::dsl::ast
