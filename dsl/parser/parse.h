// loci's parse interface to the model language. The parser behind it is Boost.Spirit
// X3, but nothing here exposes Boost, so the implementation stays swappable.
#pragma once

#include <string>
#include <vector>

#include "dsl/parser/program.h"

namespace loci::dsl {

// Parses one model text. Throws ParseError (file:line:column, the line, a caret, and
// what was expected) on a syntax error. Includes are not followed here.
Program parseModel(const std::string& text, const std::string& fileName);

// Reads and parses model files, following `include "path";` (relative to the including
// file; each file is read once). Throws loci::Error when a file cannot be read, and
// ParseError as parseModel does or for an included file that does not exist.
Program loadModels(const std::vector<std::string>& paths);

}  // namespace loci::dsl
