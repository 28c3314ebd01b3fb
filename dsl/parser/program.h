// The parsed form of a model file in loci's own types (no Boost): what parseModel()
// returns and what the semantic pass and the grounder read. Every node has its
// SourcePos. The grammar is documented in docs/model-language.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "dsl/parser/diagnostic.h"
#include "dsl/parser/source_pos.h"

namespace loci::dsl {

// A number, a named constant, or a reference into a parameter YAML document,
// `param("path")` or `param("path", fallback)`. In a path, `{x}` is the instance bound
// to x and `{$k}` the state of the k-th variable of the table (children, then parents)
// at the entry being filled.
struct Value {
  enum class Kind { Number, Name, Param };
  Kind kind = Kind::Number;
  double number = 0.0;  // Number; Param: the fallback when hasFallback
  bool hasFallback = false;
  std::string text;  // the name, or the parameter path
  SourcePos pos;
};

// `x: Object`: a variable ranging over the instances of a type.
struct Binder {
  std::string var;
  std::string type;
  SourcePos pos;
};

// `name(arg, ...)`: a variable template or relation applied to bound variables.
struct Atom {
  std::string name;
  std::vector<std::string> args;
  SourcePos pos;
};

// A first-order formula (also used for `where` conditions).
struct Formula {
  enum class Kind {
    True, False,
    Atom,        // atom: a boolean template or a relation test
    Equal,       // lhs == rhs: two bound variables, or a template atom and a state
    NotEqual,
    Not, And, Or, Implies, Iff,
    Forall, Exists,
  };
  Kind kind = Kind::True;
  Atom atom;                     // Atom; Equal/NotEqual with a template atom on the left
  std::string lhsVar, rhsName;   // Equal/NotEqual: lhsVar empty when `atom` is the left side
  std::vector<Formula> children;  // Not: 1; And/Or: >= 2; Implies/Iff: 2; quantifiers: body, then condition
  std::vector<Binder> binders;    // quantifiers
  bool hasCondition = false;      // quantifiers: children[1] is the `where` condition
  SourcePos pos;
};

struct IncludeDecl {
  std::string path;
  SourcePos pos;
};

struct DomainDecl {
  std::string name;
  std::vector<std::string> states;  // for a range lo..hi, the states "lo", ..., "hi"
  bool isRange = false;
  long lo = 0, hi = 0;
  SourcePos pos;
};

// hi - lo for lo <= hi, exact over the whole range of long (the number of states of
// lo..hi is one more, which overflows only for the full range).
std::uint64_t rangeSpan(long lo, long hi);

struct TypeDecl {
  std::string name;
  SourcePos pos;
};

struct RelationDecl {
  std::string name;
  std::vector<std::string> types;
  SourcePos pos;
};

struct ConstDecl {
  std::string name;
  Value value;
  SourcePos pos;
};

// `var On(x: Object, y: Object): bool where x != y;`
struct VarDecl {
  std::string name;
  std::vector<Binder> params;
  std::string domain;
  SourcePos domainPos;
  std::optional<Formula> condition;
  SourcePos pos;
};

// `evidence perceived_on(x: Object, y: Object) -> On(x, y);`
struct EvidenceDecl {
  std::string name;
  std::vector<Binder> params;
  Atom target;
  SourcePos pos;
};

// One row or entry of a table: a key of states (empty: no key), and its values.
struct Entry {
  std::vector<std::string> key;  // {"default"} for the default entry
  std::vector<Value> values;
  SourcePos pos;
};

// cpt / poisson / function / potential.
struct FactorDecl {
  enum class Kind { Cpt, Poisson, Function, Potential };
  Kind kind = Kind::Cpt;
  std::string name;
  std::vector<Atom> children;  // left of `|` (one for cpt, poisson, function)
  std::vector<Atom> parents;   // right of `|`
  std::vector<Binder> binders;
  std::optional<Formula> condition;
  std::vector<Entry> entries;
  SourcePos pos;
};

// `formula ax3 hard: forall x: Object, y: Object. On_t(x, y) -> !On_t(y, x);`
struct FormulaDecl {
  enum class Mode { Hard, LogWeight, Probability };
  std::string name;
  Mode mode = Mode::Hard;
  Value weight;  // LogWeight: w (factor e^w when true); Probability: p (p when true, 1-p when false)
  Formula body;
  SourcePos pos;
};

using Statement = std::variant<IncludeDecl, DomainDecl, TypeDecl, RelationDecl, ConstDecl, VarDecl,
                               EvidenceDecl, FactorDecl, FormulaDecl>;

struct Program {
  std::vector<Statement> statements;
  SourceTexts sources;  // file name -> text, for diagnostics
};

std::string toString(FactorDecl::Kind k);
// "(a, b)": a table key, or any configuration of states, as diagnostics print it.
std::string joinKey(const std::vector<std::string>& key);

}  // namespace loci::dsl
