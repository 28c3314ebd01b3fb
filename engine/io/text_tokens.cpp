#include "engine/io/text_tokens.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "engine/base/error.h"
#include "engine/base/input_file.h"
#include "engine/io/positioned_format_error.h"

namespace loci {

namespace {
TextSyntax hashComments(bool leadingComments) {
  TextSyntax s;
  s.leadingHashComments = leadingComments;
  return s;
}
}  // namespace

TextTokens::TextTokens(std::string text, std::string name, IoLimits limits, bool leadingComments)
    : TextTokens(std::move(text), std::move(name), limits, hashComments(leadingComments)) {}

TextTokens::TextTokens(std::string text, std::string name, IoLimits limits, const TextSyntax& syntax)
    : name_(std::move(name)), text_(std::move(text)), limits_(limits), syntax_(syntax), line_(syntax.start.line),
      lineStart_(1 - static_cast<std::ptrdiff_t>(syntax.start.column)) {
  for (char c : syntax_.punctuation) punctuation_[static_cast<unsigned char>(c)] = true;
  if (syntax_.skipByteOrderMark && text_.rfind("\xEF\xBB\xBF", 0) == 0) {
    pos_ = 3;
    lineStart_ += 3;  // the mark takes no column
  }
  skipSpace();
}

TextTokens TextTokens::fromFile(const std::string& path, IoLimits limits, bool leadingComments) {
  return fromFile(path, limits, hashComments(leadingComments));
}

TextTokens TextTokens::fromFile(const std::string& path, IoLimits limits, const TextSyntax& syntax) {
  return TextTokens(readRegularFile(path, limits.maxFileBytes, "model file"), path, limits, syntax);
}

std::size_t TextTokens::columnOf(std::size_t pos) const {
  return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(pos) - lineStart_ + 1);
}

void TextTokens::skipSpace() {
  const std::size_t n = text_.size();
  while (pos_ < n) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      lineStart_ = static_cast<std::ptrdiff_t>(++pos_);
    } else if (isSpace(c)) {
      ++pos_;
    } else if (c == '#' && syntax_.leadingHashComments) {
      if (seenToken_)
        throw PositionedFormatError(name_, line_, columnOf(pos_), "comment after the header ('#' lines must come first)");
      while (pos_ < n && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && syntax_.cComments && pos_ + 1 < n && text_[pos_ + 1] == '/') {
      while (pos_ < n && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && syntax_.cComments && pos_ + 1 < n && text_[pos_ + 1] == '*') {
      skipBlockComment();
    } else {
      break;
    }
  }
  if (pos_ < n) seenToken_ = true;
  next_ = {line_, columnOf(pos_)};
}

void TextTokens::skipBlockComment() {
  const Position start{line_, columnOf(pos_)};
  const std::size_t n = text_.size();
  for (pos_ += 2; pos_ < n; ++pos_) {
    if (text_[pos_] == '*' && pos_ + 1 < n && text_[pos_ + 1] == '/') {
      pos_ += 2;
      return;
    }
    if (text_[pos_] == '\n') {
      ++line_;
      lineStart_ = static_cast<std::ptrdiff_t>(pos_ + 1);
    }
  }
  failAt(start, "unterminated comment ('/*' without '*/')");
}

std::string_view TextTokens::takeSyntax() {
  const std::size_t n = text_.size();
  std::size_t b = pos_, e = pos_;
  lastQuoted_ = false;
  if (isPunctuation(text_[b])) {
    e = b + 1;
  } else if (syntax_.quotedWords && text_[b] == '"') {
    e = ++b;
    while (e < n && text_[e] != '"' && text_[e] != '\n') ++e;
    if (e >= n || text_[e] != '"') failAt(next_, "unterminated quoted name (a '\"' without its closing '\"' on the line)");
    lastQuoted_ = true;
  } else {
    auto commentStarts = [&](std::size_t i) {
      return syntax_.cComments && text_[i] == '/' && i + 1 < n && (text_[i + 1] == '/' || text_[i + 1] == '*');
    };
    while (e < n && !isSpace(text_[e]) && !isPunctuation(text_[e]) && !(syntax_.quotedWords && text_[e] == '"') &&
           !commentStarts(e))
      ++e;
  }
  last_ = next_;
  pos_ = lastQuoted_ ? e + 1 : e;
  skipSpace();
  return std::string_view(text_).substr(b, e - b);
}

std::size_t TextTokens::remaining() const {
  std::size_t k = 0;
  bool in = false;
  for (std::size_t i = pos_; i < text_.size(); ++i) {
    const bool space = isSpace(text_[i]);
    if (!space && !in) ++k;
    in = !space;
  }
  return k;
}

void TextTokens::failAt(Position p, const std::string& what) const {
  throw PositionedFormatError(name_, p.line, p.column, what);
}

void TextTokens::failEnd(const std::string& what) const { failAt(last_, "unexpected end of file: expected " + what); }

void TextTokens::failNeedTokens(std::size_t declared, std::size_t each, const std::string& what) const {
  failAt(last_, what + " " + std::to_string(declared) + " needs at least " + std::to_string(declared * each) +
                    " more numbers, but only " + std::to_string(bytesLeft()) + " bytes remain in the file");
}

void TextTokens::failBudget(const std::string& what) const {
  failAt(last_, what + " would take the model past the memory budget of " + std::to_string(limits_.maxMemoryBytes) +
                    " bytes (raise it with --max-model-memory)");
}

std::size_t TextTokens::count(const char* what, std::size_t max) {
  const std::string_view t = take(what);
  const Position p = last_;
  auto bad = [&](const std::string& why) { failAt(p, why); };
  if (t.front() == '-') bad(std::string(what) + " is negative: '" + std::string(t) + "'");
  unsigned long long v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size())
    bad(std::string("expected ") + what + " (a non-negative integer), found '" + std::string(t) + "'");
  if (v > max) bad(std::string(what) + " " + std::string(t) + " is out of range (at most " + std::to_string(max) + ")");
  return static_cast<std::size_t>(v);
}

double TextTokens::real(const char* what) {
  const std::string_view tok = take(what);
  const char* b = tok.data();
  const char* e = b + tok.size();
  if (*b == '+') ++b;  // from_chars rejects a leading '+'
  double v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && p == e) v = std::strtod(std::string(tok).c_str(), nullptr);  // underflow -> 0
  else if (ec != std::errc() || p != e) v = std::nan("");
  if (!std::isfinite(v))
    failAt(last_, std::string("expected ") + what + " (a finite number), found '" + std::string(tok) + "'");
  return v;
}

}  // namespace loci
