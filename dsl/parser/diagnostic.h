// Diagnostics in the compiler style shared by syntax, semantic and grounding errors:
//   file:line:column: error: MESSAGE
//     <the offending source line>
//           ^
#pragma once

#include <map>
#include <string>

#include "dsl/parser/source_pos.h"
#include "engine/base/error.h"

namespace loci::dsl {

// The text of every loaded model file, by file name, so a diagnostic can quote the line.
using SourceTexts = std::map<std::string, std::string>;

// The full diagnostic text; `source` is the text of pos.file (may be empty: no quote).
std::string formatDiagnostic(const SourcePos& pos, const std::string& message, const std::string& source);

// An error tied to a place in a model file. `what()` is the full diagnostic.
class ModelError : public loci::Error {
 public:
  ModelError(SourcePos pos, std::string message, const std::string& source)
      : Error(formatDiagnostic(pos, message, source)), pos_(std::move(pos)), message_(std::move(message)) {}
  const SourcePos& pos() const { return pos_; }
  const std::string& file() const { return pos_.file; }
  std::size_t line() const { return pos_.line; }
  std::size_t column() const { return pos_.column; }
  // The message without position and quote.
  const std::string& message() const { return message_; }

 private:
  SourcePos pos_;
  std::string message_;
};

// The text does not follow the grammar.
class ParseError : public ModelError {
 public:
  using ModelError::ModelError;
};

// The text parses but does not make sense (unknown name, wrong arity, ...).
class SemanticError : public ModelError {
 public:
  using ModelError::ModelError;
};

// Grounding a well-formed model failed for a reason tied to a model line (for example
// a conditional whose parent variable does not exist for some binding).
class GroundingError : public ModelError {
 public:
  using ModelError::ModelError;
};

}  // namespace loci::dsl
