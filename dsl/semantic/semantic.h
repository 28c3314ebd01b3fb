// The semantic pass: checks a parsed Program and builds its Model. Each problem is a
// SemanticError (dsl/parser/diagnostic.h) naming file:line:column with the line and a caret:
// unknown name, wrong arity, type mismatch, wrong table shape, unnormalised CPT row,
// unknown state, directed cycle, quantifier over an undeclared type, duplicate
// definition, bad weight. Parameter references are checked only when a
// ParameterSet is given (values in it are then also range-checked). Past a limit of
// `limits` (formula depth, range size, table size) it throws a SemanticError too.
#pragma once

#include "dsl/parser/dsl_limits.h"
#include "dsl/semantic/model.h"
#include "dsl/semantic/parameter_set.h"

namespace loci::dsl {

Model checkModel(Program program, const ParameterSet* parameters = nullptr, const DslLimits& limits = {});

}  // namespace loci::dsl
