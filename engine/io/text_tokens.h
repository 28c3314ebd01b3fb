// Tokens of a text held whole, read in place (no per-token streams or copies), for the
// UAI, .evid, .fg and BIF readers (and XMLBIF's tables): every error names
// file:line:column, and sizes are checked against the bytes left and a memory budget.
// By default tokens are separated by whitespace; a TextSyntax adds the punctuation,
// comments and quoted words of BIF.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "engine/io/io_limits.h"

namespace loci {

struct TextPosition {
  std::size_t line = 1, column = 1;
};

struct TextSyntax {
  // Lines whose first token starts with '#' are skipped before the first token (the .fg
  // header) and are an error after it.
  bool leadingHashComments = false;
  // `// ...` to the end of the line and `/* ... */` are skipped anywhere (BIF).
  bool cComments = false;
  // Each of these characters is a token of its own and ends a word (BIF: "{}()[];,|").
  std::string_view punctuation;
  // "..." is one word, taken without its quotes (no escapes; it may not span lines).
  bool quotedWords = false;
  // A UTF-8 byte-order mark at the start is skipped (BIF files saved on Windows).
  bool skipByteOrderMark = false;
  // Where the text starts in its file (XMLBIF: a table inside an element).
  TextPosition start;
};

class TextTokens {
 public:
  using Position = TextPosition;

  // `leadingComments`: TextSyntax::leadingHashComments.
  TextTokens(std::string text, std::string name, IoLimits limits = {}, bool leadingComments = false);
  TextTokens(std::string text, std::string name, IoLimits limits, const TextSyntax& syntax);
  // Reads a regular file of at most limits.maxFileBytes; throws FileError.
  static TextTokens fromFile(const std::string& path, IoLimits limits = {}, bool leadingComments = false);
  static TextTokens fromFile(const std::string& path, IoLimits limits, const TextSyntax& syntax);

  bool atEnd() const { return pos_ >= text_.size(); }
  // Whitespace-separated tokens left (counted by a scan; the reader does not move).
  std::size_t remaining() const;
  // Bytes from the next token to the end of the text.
  std::size_t bytesLeft() const { return text_.size() - pos_; }
  // Position of the next token (of the last token at the end: a truncated file blames it).
  Position position() const { return atEnd() ? last_ : next_; }
  std::size_t line() const { return position().line; }
  // Position of the token taken last.
  Position lastPosition() const { return last_; }
  const std::string& name() const { return name_; }
  const IoLimits& limits() const { return limits_; }

  // The next token; `what` names what was expected, for the end-of-file error.
  std::string_view word(const char* what) { return take(what); }
  template <class What> std::string_view take(const What& what) {
    if (atEnd()) failEnd(describe(what));
    if (syntax_.punctuation.empty() && !syntax_.quotedWords && !syntax_.cComments) {
      const std::size_t b = pos_;
      std::size_t e = b;
      while (e < text_.size() && !isSpace(text_[e])) ++e;
      last_ = next_;
      lastQuoted_ = false;
      pos_ = e;
      skipSpace();
      return std::string_view(text_).substr(b, e - b);
    }
    return takeSyntax();
  }
  // Whether the token taken last was a quoted word (so "{" in quotes is a name).
  bool lastQuoted() const { return lastQuoted_; }
  // The next token is this punctuation character (not quoted); does not move.
  bool peekIs(char c) const { return !atEnd() && text_[pos_] == c; }
  // The next token's character when it is punctuation, else 0; does not move.
  char peekPunctuation() const { return !atEnd() && isPunctuation(text_[pos_]) ? text_[pos_] : 0; }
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
  std::size_t columnOf(std::size_t pos) const;
  void skipBlockComment();
  // take() with punctuation, quoted words and C comments.
  std::string_view takeSyntax();
  bool isPunctuation(char c) const { return punctuation_[static_cast<unsigned char>(c)]; }
  // Moves pos_ to the next token (skipping whitespace and, where allowed, comments)
  // and records its position.
  void skipSpace();

  std::string name_;
  std::string text_;
  IoLimits limits_;
  TextSyntax syntax_;
  std::array<bool, 256> punctuation_{};  // syntax_.punctuation as a table: a word's scan tests every byte
  bool seenToken_ = false;
  bool lastQuoted_ = false;
  std::size_t pos_ = 0, line_ = 1;
  std::ptrdiff_t lineStart_ = 0;  // negative when the first line starts past column 1
  Position next_, last_;
  double charged_ = 0;
};

}  // namespace loci
