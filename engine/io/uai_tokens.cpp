#include "engine/io/uai_tokens.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/base/error.h"

namespace loci {

UaiTokens UaiTokens::fromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return UaiTokens(ss.str(), path);
}

UaiTokens::UaiTokens(std::string text, std::string name) : name_(std::move(name)), text_(std::move(text)) {
  std::size_t line = 1, i = 0;
  const std::size_t n = text_.size();
  while (i < n) {
    const char c = text_[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else {
      const std::size_t b = i;
      while (i < n && !std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
      tokens_.push_back({b, i, line});
    }
  }
  lastLine_ = tokens_.empty() ? 1 : tokens_.back().line;  // a truncated file: blame its last token
}

std::size_t UaiTokens::line() const { return atEnd() ? lastLine_ : tokens_[next_].line; }

void UaiTokens::fail(const std::string& what) const { throw FormatError(name_, line(), what); }

const UaiTokens::Token& UaiTokens::take(const char* what) {
  if (atEnd()) fail(std::string("unexpected end of file: expected ") + what);
  return tokens_[next_++];
}

std::string_view UaiTokens::word(const char* what) {
  const Token& t = take(what);
  return std::string_view(text_).substr(t.begin, t.end - t.begin);
}

std::size_t UaiTokens::count(const char* what, std::size_t max) {
  const Token& t = take(what);
  const char* b = text_.data() + t.begin;
  const char* e = text_.data() + t.end;
  const std::string tok(b, e);
  auto bad = [&](const std::string& why) { throw FormatError(name_, t.line, why); };
  if (*b == '-') bad(std::string(what) + " is negative: '" + tok + "'");
  unsigned long long v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e) bad(std::string("expected ") + what + " (a non-negative integer), found '" + tok + "'");
  if (v > max) bad(std::string(what) + " " + tok + " is out of range (at most " + std::to_string(max) + ")");
  return static_cast<std::size_t>(v);
}

double UaiTokens::real(const char* what) {
  const Token& t = take(what);
  const char* b = text_.data() + t.begin;
  const char* e = text_.data() + t.end;
  if (b != e && *b == '+') ++b;  // from_chars rejects a leading '+'
  double v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  const std::string tok(text_.data() + t.begin, text_.data() + t.end);
  if (ec == std::errc::result_out_of_range && p == e) v = std::strtod(tok.c_str(), nullptr);  // underflow -> 0
  else if (ec != std::errc() || p != e) v = std::nan("");
  if (!std::isfinite(v))
    throw FormatError(name_, t.line, std::string("expected ") + what + " (a finite number), found '" + tok + "'");
  return v;
}

}  // namespace loci
