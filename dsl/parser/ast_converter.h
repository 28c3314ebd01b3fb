// Converts the X3 syntax tree (dsl/parser/ast.h) into loci's Program (dsl/parser/program.h),
// turning X3 positions into file:line:column. Internal to the parser (it uses Boost).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dsl/parser/ast.h"
#include "dsl/parser/config.h"
#include "dsl/parser/program.h"

namespace loci::dsl::parser {

class AstConverter {
 public:
  AstConverter(const std::string& text, const std::string& file, error_handler_type& handler)
      : text_(text), file_(file), handler_(handler) {}

  // The file:line:column of `it` in the text.
  SourcePos at(iterator_type it) const;
  // Appends the statements of s to out (a type declaration gives one per name).
  void append(const ast::Statement& s, std::vector<Statement>& out) const;

 private:
  SourcePos pos(const x3::position_tagged& node) const;
  Value value(const ast::Value& v) const;
  Binder binder(const ast::Binder& b) const;
  std::vector<Binder> binders(const std::vector<ast::Binder>& bs) const;
  Atom atom(const ast::Atom& a) const;
  Formula chain(const ast::Chain& c) const;
  Formula operand(const ast::Operand& o) const;
  // `true` and `false` are reserved, so an argument-less atom of that name is a literal
  // unless its text carries parentheses.
  bool isBoolLiteral(const ast::Atom& a) const;
  std::optional<Formula> optionalChain(const boost::optional<ast::Chain>& c) const;
  Statement statement(const ast::Statement& s) const;

  const std::string& text_;
  const std::string& file_;
  error_handler_type& handler_;
};

}  // namespace loci::dsl::parser
