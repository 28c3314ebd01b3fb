// A small, strict XML reader for the subset XMLBIF uses: an optional UTF-8 byte-order
// mark and `<?xml ...?>`
// header, comments, processing instructions and a DOCTYPE (skipped, internal subset
// included), elements with attributes, character data and CDATA, and the entities
// &lt; &gt; &amp; &quot; &apos; and &#N; / &#xH;. No namespaces, no DTD validation,
// no external entities. Every error is a FormatError at file:line:column; element
// nesting is limited (kMaxDepth) and every element is charged to
// IoLimits::maxMemoryBytes, so no input can exhaust the stack or the memory.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/io/io_limits.h"
#include "engine/io/text_tokens.h"

namespace loci {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  // in document order, decoded
  std::string text;  // the character data directly inside, decoded and concatenated
  TextPosition at;       // of the '<' that opens it
  TextPosition textAt;   // of the first character of its text (at, when it has none)
  std::vector<XmlElement> children;

  // The attribute's value, or nullptr.
  const std::string* attribute(std::string_view key) const;
};

class XmlReader {
 public:
  // Deepest element nesting accepted (XMLBIF needs 4).
  static constexpr std::size_t kMaxDepth = 64;

  // The document's root element.
  static XmlElement read(const std::string& path, const IoLimits& limits = {});
  static XmlElement parse(std::string text, std::string name = "<xml>", const IoLimits& limits = {});

 private:
  XmlReader(std::string text, std::string name, IoLimits limits)
      : text_(std::move(text)), name_(std::move(name)), limits_(limits) {}
  XmlElement document();
  XmlElement element();
  void skipMisc(bool allowDoctype);
  void startTag(XmlElement& e, bool& empty);
  void content(std::vector<XmlElement>& stack);
  std::string name(const char* what);
  std::string attributeValue();
  void entity(std::string& out);
  void skipPast(std::string_view end, const char* what);
  void skipDoctype();
  void skipSpace();
  bool startsWith(std::string_view s) const { return text_.compare(pos_, s.size(), s) == 0; }
  bool atEnd() const { return pos_ >= text_.size(); }
  void advance(std::size_t n = 1);
  TextPosition position() const { return {line_, pos_ - lineStart_ + 1}; }
  [[noreturn]] void fail(TextPosition at, const std::string& what) const;
  [[noreturn]] void fail(const std::string& what) const { fail(position(), what); }

  std::string text_;
  std::string name_;
  IoLimits limits_;
  std::size_t pos_ = 0, line_ = 1, lineStart_ = 0;
  double charged_ = 0;
};

}  // namespace loci
