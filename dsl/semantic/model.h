// A checked model: the symbol tables the semantic pass builds from a Program, read by
// the grounder. Built only by checkModel() (dsl/semantic/semantic.h).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dsl/parser/program.h"

namespace loci::dsl {

struct Model {
  Program program;
  std::map<std::string, DomainDecl> domains;  // includes the built-in `bool` = {false, true}
  std::map<std::string, TypeDecl> types;
  std::map<std::string, RelationDecl> relations;
  std::map<std::string, ConstDecl> constants;
  std::map<std::string, VarDecl> variables;
  std::map<std::string, EvidenceDecl> evidence;
  std::vector<FactorDecl> factors;
  std::vector<FormulaDecl> formulas;

  const DomainDecl& domainOf(const std::string& templateName) const {
    return domains.at(variables.at(templateName).domain);
  }
  bool isBoolean(const std::string& templateName) const { return variables.at(templateName).domain == "bool"; }
  // Text of a model file, for diagnostics ("" when unknown).
  const std::string& source(const std::string& file) const;
};

}  // namespace loci::dsl
