// loci's parse interface to the model language. The parser behind it is Boost.Spirit
// X3, but nothing here exposes Boost, so the implementation stays swappable.
#pragma once

#include <string>
#include <vector>

#include "dsl/parser/dsl_limits.h"
#include "dsl/parser/program.h"

namespace loci::dsl {

// Parses one model text. Throws ParseError (file:line:column, the line, a caret, and
// what was expected) on a syntax error or past a limit (a text longer than
// maxFileBytes, a formula nested deeper than maxNesting, a range domain with more than
// maxRangeStates states). Includes are not followed here.
Program parseModel(const std::string& text, const std::string& fileName, const DslLimits& limits = {});

// Reads and parses model files, following `include "path";` (relative to the including
// file; each file is read once). Only regular files of at most maxFileBytes are read:
// loci::FileError for a model file that is not one, and a ParseError at the include
// for an included file that is not (or is missing, or is nested deeper than
// maxIncludeDepth); otherwise as parseModel.
Program loadModels(const std::vector<std::string>& paths, const DslLimits& limits = {});

}  // namespace loci::dsl
