#include "engine/io/xml_reader.h"

#include <algorithm>
#include <charconv>

#include "engine/base/input_file.h"
#include "engine/io/positioned_format_error.h"

namespace loci {

namespace {

bool nameStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':'; }
bool nameChar(char c) { return nameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }
bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

void appendUtf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace

const std::string* XmlElement::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

XmlElement XmlReader::read(const std::string& path, const IoLimits& limits) {
  return XmlReader(readRegularFile(path, limits.maxFileBytes, "model file"), path, limits).document();
}

XmlElement XmlReader::parse(std::string text, std::string name, const IoLimits& limits) {
  return XmlReader(std::move(text), std::move(name), limits).document();
}

void XmlReader::fail(TextPosition at, const std::string& what) const {
  throw PositionedFormatError(name_, at.line, at.column, what);
}

void XmlReader::advance(std::size_t n) {
  for (; n > 0 && pos_ < text_.size(); --n)
    if (text_[pos_++] == '\n') {
      ++line_;
      lineStart_ = pos_;
    }
}

void XmlReader::skipSpace() {
  while (!atEnd() && space(text_[pos_])) advance();
}

void XmlReader::skipPast(std::string_view end, const char* what) {
  const TextPosition at = position();
  const std::size_t found = text_.find(end, pos_);
  if (found == std::string::npos) fail(at, std::string("unterminated ") + what);
  advance(found + end.size() - pos_);
}

void XmlReader::skipDoctype() {
  const TextPosition at = position();
  std::size_t depth = 0;
  char quote = 0;
  for (advance(9); !atEnd(); advance()) {
    const char c = text_[pos_];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[') {
      ++depth;
    } else if (c == ']' && depth > 0) {
      --depth;
    } else if (c == '>' && depth == 0) {
      advance();
      return;
    }
  }
  fail(at, "unterminated <!DOCTYPE");
}

void XmlReader::skipMisc(bool allowDoctype) {
  for (;;) {
    skipSpace();
    if (startsWith("<?")) {
      skipPast("?>", "processing instruction ('<?' without '?>')");
    } else if (startsWith("<!--")) {
      skipPast("-->", "comment ('<!--' without '-->')");
    } else if (startsWith("<!DOCTYPE")) {
      if (!allowDoctype) fail("a <!DOCTYPE is allowed only once, before the root element");
      skipDoctype();
      allowDoctype = false;
    } else {
      return;
    }
  }
}

XmlElement XmlReader::document() {
  if (startsWith("\xEF\xBB\xBF")) {  // a UTF-8 byte-order mark takes no column
    pos_ = 3;
    lineStart_ = 3;
  }
  skipMisc(true);
  if (atEnd()) fail("no root element (the file is empty or holds only comments)");
  if (text_[pos_] != '<' || startsWith("<!")) fail("expected the root element's '<'");
  XmlElement root = element();
  skipMisc(false);
  if (!atEnd()) fail("unexpected text after the root element </" + root.name + ">");
  return root;
}

std::string XmlReader::name(const char* what) {
  if (atEnd() || !nameStart(text_[pos_])) fail(std::string("expected ") + what);
  const std::size_t b = pos_;
  while (!atEnd() && nameChar(text_[pos_])) advance();
  return text_.substr(b, pos_ - b);
}

void XmlReader::entity(std::string& out) {
  const TextPosition at = position();
  const std::size_t semi = text_.find(';', pos_);
  if (semi == std::string::npos || semi - pos_ > 12) fail(at, "an '&' that starts no entity (write '&amp;')");
  const std::string_view e = std::string_view(text_).substr(pos_ + 1, semi - pos_ - 1);
  if (e == "lt") out += '<';
  else if (e == "gt") out += '>';
  else if (e == "amp") out += '&';
  else if (e == "quot") out += '"';
  else if (e == "apos") out += '\'';
  else if (e.size() > 1 && e[0] == '#') {
    const bool hex = e[1] == 'x';
    const std::string_view digits = e.substr(hex ? 2 : 1);
    unsigned long cp = 0;
    const auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
    if (digits.empty() || ec != std::errc() || p != digits.data() + digits.size() || cp == 0 || cp > 0x10FFFF)
      fail(at, "bad character reference '&" + std::string(e) + ";'");
    appendUtf8(out, cp);
  } else {
    fail(at, "unknown entity '&" + std::string(e) + ";' (XML knows &lt; &gt; &amp; &quot; &apos;)");
  }
  advance(semi + 1 - pos_);
}

std::string XmlReader::attributeValue() {
  if (atEnd() || (text_[pos_] != '"' && text_[pos_] != '\'')) fail("expected a quoted attribute value");
  const char quote = text_[pos_];
  const TextPosition at = position();
  advance();
  std::string v;
  while (!atEnd() && text_[pos_] != quote) {
    if (text_[pos_] == '<') fail("'<' in an attribute value");
    if (text_[pos_] == '&') entity(v);
    else {
      v += text_[pos_];
      advance();
    }
  }
  if (atEnd()) fail(at, "unterminated attribute value");
  advance();
  return v;
}

void XmlReader::startTag(XmlElement& e, bool& empty) {
  e.at = e.textAt = position();
  advance();  // '<'
  e.name = name("an element name after '<'");
  charged_ += 256.0 + static_cast<double>(e.name.size());
  if (charged_ > static_cast<double>(limits_.maxMemoryBytes))
    fail(e.at, "element <" + e.name + "> would take the document past the memory budget of " +
                   std::to_string(limits_.maxMemoryBytes) + " bytes");
  for (;;) {
    const bool spaced = !atEnd() && space(text_[pos_]);
    skipSpace();
    if (atEnd()) fail(e.at, "unterminated start tag <" + e.name);
    if (startsWith("/>")) {
      advance(2);
      empty = true;
      return;
    }
    if (text_[pos_] == '>') {
      advance();
      empty = false;
      return;
    }
    if (!spaced) fail("expected whitespace, '>' or '/>' in the start tag <" + e.name + ">");
    const TextPosition at = position();
    std::string key = name("an attribute name");
    if (e.attribute(key)) fail(at, "attribute '" + key + "' given twice in <" + e.name + ">");
    skipSpace();
    if (atEnd() || text_[pos_] != '=') fail("expected '=' after attribute '" + key + "'");
    advance();
    skipSpace();
    e.attributes.emplace_back(std::move(key), attributeValue());
  }
}

XmlElement XmlReader::element() {
  std::vector<XmlElement> stack(1);
  bool empty = false;
  startTag(stack.back(), empty);
  if (empty) return std::move(stack.back());
  content(stack);
  return std::move(stack.back());
}

// The content of the element on top of `stack` until it closes, children included.
void XmlReader::content(std::vector<XmlElement>& stack) {
  auto addText = [&](char c) {
    XmlElement& e = stack.back();
    if (e.text.empty()) e.textAt = position();
    e.text += c;
  };
  for (;;) {
    if (atEnd()) fail(stack.back().at, "element <" + stack.back().name + "> is not closed");
    const char c = text_[pos_];
    if (c == '&') {
      if (stack.back().text.empty()) stack.back().textAt = position();
      entity(stack.back().text);
    } else if (c != '<') {
      // A run of character data at once.
      XmlElement& e = stack.back();
      if (e.text.empty()) e.textAt = position();
      const std::size_t end = std::min(text_.find_first_of("<&", pos_), text_.size());
      e.text.append(text_, pos_, end - pos_);
      advance(end - pos_);
    } else if (startsWith("</")) {
      const TextPosition at = position();
      advance(2);
      const std::string n = name("the element name after '</'");
      skipSpace();
      if (atEnd() || text_[pos_] != '>') fail("expected '>' to end </" + n);
      advance();
      if (n != stack.back().name)
        fail(at, "</" + n + "> closes <" + stack.back().name + "> (opened on line " +
                     std::to_string(stack.back().at.line) + ")");
      if (stack.size() == 1) return;
      XmlElement done = std::move(stack.back());
      stack.pop_back();
      stack.back().children.push_back(std::move(done));
    } else if (startsWith("<!--")) {
      skipPast("-->", "comment ('<!--' without '-->')");
    } else if (startsWith("<![CDATA[")) {
      advance(9);
      const TextPosition at = position();
      const std::size_t end = text_.find("]]>", pos_);
      if (end == std::string::npos) fail(at, "unterminated CDATA section");
      while (pos_ < end) {
        addText(text_[pos_]);
        advance();
      }
      advance(3);
    } else if (startsWith("<?")) {
      skipPast("?>", "processing instruction ('<?' without '?>')");
    } else if (startsWith("<!")) {
      fail("unexpected '<!' inside an element");
    } else {
      if (stack.size() >= kMaxDepth) fail("elements nested deeper than " + std::to_string(kMaxDepth));
      stack.emplace_back();
      bool empty = false;
      startTag(stack.back(), empty);
      if (empty) {
        XmlElement done = std::move(stack.back());
        stack.pop_back();
        stack.back().children.push_back(std::move(done));
      }
    }
  }
}

}  // namespace loci
