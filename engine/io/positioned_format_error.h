// A FormatError that also names the column: "file:line:column: what", for the readers
// that tokenize a whole text (engine/io/text_tokens.h). Caught as a FormatError.
#pragma once

#include <string>

#include "engine/base/error.h"

namespace loci {

class PositionedFormatError : public FormatError {
 public:
  PositionedFormatError(const std::string& file, std::size_t line, std::size_t column, const std::string& what)
      : FormatError(file, line, what),
        message_(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what),
        column_(column) {}
  const char* what() const noexcept override { return message_.c_str(); }
  std::size_t column() const { return column_; }

 private:
  std::string message_;
  std::size_t column_;
};

}  // namespace loci
