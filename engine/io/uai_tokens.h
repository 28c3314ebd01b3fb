// Whitespace-separated tokens of a text file with their line numbers, for the UAI
// readers: every read error names file:line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace loci {

class UaiTokens {
 public:
  // Reads the whole file; throws FormatError (line 0) when it cannot be opened.
  static UaiTokens fromFile(const std::string& path);
  UaiTokens(std::string text, std::string name);

  bool atEnd() const { return next_ >= tokens_.size(); }
  std::size_t remaining() const { return tokens_.size() - next_; }
  // Line of the next token (of the last token when at the end).
  std::size_t line() const;
  const std::string& name() const { return name_; }

  std::string_view word(const char* what);
  // A non-negative integer no larger than `max`.
  std::size_t count(const char* what, std::size_t max);
  // A finite real number.
  double real(const char* what);
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct Token {
    std::size_t begin, end, line;
  };
  const Token& take(const char* what);

  std::string name_;
  std::string text_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  std::size_t lastLine_ = 1;
};

}  // namespace loci
