// Converts the X3 syntax tree (dsl/parser/ast.h) into loci's Program (dsl/parser/program.h),
// turning X3 positions into file:line:column (through a LineIndex: linear in the text)
// and checking the depth of formulas. Internal to the parser (it uses Boost).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/parser/ast.h"
#include "dsl/parser/config.h"
#include "dsl/parser/dsl_limits.h"
#include "dsl/parser/line_index.h"
#include "dsl/parser/program.h"

namespace loci::dsl::parser {

class AstConverter {
 public:
  AstConverter(const std::string& text, const std::string& file, error_handler_type& handler, const LineIndex& lines,
               const DslLimits& limits)
      : text_(text), file_(file), handler_(handler), lines_(lines), limits_(limits) {}

  // The file:line:column of `it` in the text.
  SourcePos at(iterator_type it) const;
  // Appends the statements of s to out (a type declaration gives one per name). Throws
  // ParseError for a formula deeper than limits.maxNesting.
  void append(const ast::Statement& s, std::vector<Statement>& out) const;

 private:
  SourcePos pos(const x3::position_tagged& node) const;
  Value value(const ast::Value& v) const;
  Binder binder(const ast::Binder& b) const;
  std::vector<Binder> binders(const std::vector<ast::Binder>& bs) const;
  Atom atom(const ast::Atom& a) const;
  // `level` is the depth in the formula tree of the node being built (0: the root).
  Formula chain(const ast::Chain& c, std::size_t level) const;
  // A chain of `->` (right associative) or `<->` (left associative): n operators nest n deep.
  Formula nestedChain(const ast::Chain& c, std::size_t level) const;
  Formula operand(const ast::Operand& o, std::size_t level) const;
  void requireLevel(std::size_t level, const x3::position_tagged& node) const;
  DomainDecl domain(const ast::Domain& d) const;
  // `true` and `false` are reserved, so an argument-less atom of that name is a literal
  // unless its text carries parentheses.
  bool isBoolLiteral(const ast::Atom& a) const;
  std::optional<Formula> optionalChain(const boost::optional<ast::Chain>& c) const;
  Statement statement(const ast::Statement& s) const;

  const std::string& text_;
  const std::string& file_;
  error_handler_type& handler_;
  const LineIndex& lines_;
  const DslLimits& limits_;
};

}  // namespace loci::dsl::parser
