// How the loci CLI reports a failed run (cli/main.cpp): the error's kind and exit
// status, from the exception's type, and its text for people or, when the command was
// given --json, one JSON object on stderr (docs/cli.md):
//   {"error": {"kind": K, "message": M, "file": F, "line": L, "column": C, "path": P}}
// where the fields that do not apply are left out. Kinds (exit status):
//   usage (2)                  CLI11's parse errors and the commands' CLI::ValidationError
//   model (1)                  dsl::ModelError: file, line, column; ModelTooLarge
//   format (1)                 FormatError: file, line (column when known; path: a YAML path)
//   data (1)                   DataError: path (the JSON path), file once known; any other loci::Error
//   inconsistent_evidence (1)  InconsistentEvidence (Z = 0)
//   internal (3)               anything else
#pragma once

#include <cstddef>
#include <exception>
#include <iosfwd>
#include <string>

namespace loci {
class Error;
}

namespace loci::cli {

class ErrorReport {
 public:
  // A usage error; `help` is the command whose --help the text points to.
  static ErrorReport usage(std::string message, std::string help);
  // The report of an exception the command threw (not a CLI11 parse error).
  static ErrorReport of(const std::exception_ptr& e);

  int exitCode() const { return exitCode_; }
  const std::string& kind() const { return kind_; }
  // The text for people, or the JSON object, with a newline.
  void print(std::ostream& os, bool json) const;

  // Whether the command line asks for JSON: an argument --json before any "--".
  static bool jsonRequested(int argc, const char* const* argv);

 private:
  void classify(const Error& x);  // kind and fields from the exception's type

  std::string kind_, message_, text_;  // text_: what people read, whole
  std::string file_, path_;
  std::size_t line_ = 0, column_ = 0;  // 0: not known
  int exitCode_ = 1;
};

}  // namespace loci::cli
