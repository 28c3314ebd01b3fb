// Whitespace-separated tokens of a text held whole, read in place (no per-token
// streams or copies), for the UAI, .evid and .fg readers: every error names
// file:line:column, and sizes are checked against the bytes left and a memory budget.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "engine/io/io_limits.h"

namespace loci {

class TextTokens {
 public:
  struct Position {
    std::size_t line = 1, column = 1;
  };

  // `leadingComments`: lines whose first token starts with '#' are skipped before the
  // first token (the .fg header) and are an error after it.
  TextTokens(std::string text, std::string name, IoLimits limits = {}, bool leadingComments = false);
  // Reads a regular file of at most limits.maxFileBytes; throws FileError.
  static TextTokens fromFile(const std::string& path, IoLimits limits = {}, bool leadingComments = false);

  bool atEnd() const { return pos_ >= text_.size(); }
  // Tokens left (counted by a scan; the reader does not move).
  std::size_t remaining() const;
  // Bytes from the next token to the end of the text.
  std::size_t bytesLeft() const { return text_.size() - pos_; }
  // Position of the next token (of the last token at the end: a truncated file blames it).
  Position position() const { return atEnd() ? last_ : next_; }
  std::size_t line() const { return position().line; }
  // Position of the token taken last.
  Position lastPosition() const { return last_; }
  const std::string& name() const { return name_; }

  // The next token; `what` names what was expected, for the end-of-file error.
  std::string_view word(const char* what) { return take(what); }
  template <class What> std::string_view take(const What& what) {
    if (atEnd()) failEnd(describe(what));
    const std::size_t b = pos_;
    std::size_t e = b;
    while (e < text_.size() && !isSpace(text_[e])) ++e;
    last_ = next_;
    pos_ = e;
    skipSpace();
    return std::string_view(text_).substr(b, e - b);
  }
  // A non-negative integer no larger than `max`.
  std::size_t count(const char* what, std::size_t max);
  // A finite real number.
  double real(const char* what);

  // Throws unless `declared` items of `each` tokens can still follow: a token takes at
  // least a byte, so a count the file cannot hold is refused, at the count's
  // position, before it is allocated. `what` (a string, or a callable returning one,
  // so that readers build no message per item on the path that does not fail) names
  // the count.
  template <class What> void needTokens(std::size_t declared, std::size_t each, const What& what) const {
    // Each token takes at least a byte; counts are at most 2^40, so this cannot overflow.
    if (declared * each > bytesLeft()) failNeedTokens(declared, each, describe(what));
  }
  // Charges `bytes` to the memory budget (limits.maxMemoryBytes) of the whole read;
  // throws at the last token's position when the total would pass it.
  template <class What> void charge(double bytes, const What& what) {
    charged_ += bytes;
    if (charged_ > static_cast<double>(limits_.maxMemoryBytes)) failBudget(describe(what));
  }

  [[noreturn]] void fail(const std::string& what) const { failAt(position(), what); }
  [[noreturn]] void failAt(Position p, const std::string& what) const;

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  static std::string describe(const char* what) { return what; }
  static const std::string& describe(const std::string& what) { return what; }
  template <class F> static std::string describe(const F& what) { return what(); }
  [[noreturn]] void failEnd(const std::string& what) const;
  [[noreturn]] void failNeedTokens(std::size_t declared, std::size_t each, const std::string& what) const;
  [[noreturn]] void failBudget(const std::string& what) const;
  // Moves pos_ to the next token (skipping whitespace and, where allowed, comments)
  // and records its position.
  void skipSpace();

  std::string name_;
  std::string text_;
  IoLimits limits_;
  bool comments_;
  bool seenToken_ = false;
  std::size_t pos_ = 0, line_ = 1, lineStart_ = 0;
  Position next_, last_;
  double charged_ = 0;
};

}  // namespace loci
