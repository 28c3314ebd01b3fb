// Character classes of the model language, defined for all 256 byte values. X3's own
// (x3::space, x3::alpha, ...) call std::isspace & co. on a plain char, which is
// undefined for bytes above 0x7F (and fails an assertion in Boost's debug builds).
#pragma once

#include <boost/spirit/home/x3.hpp>

namespace loci::dsl::parser {

namespace x3 = boost::spirit::x3;

constexpr bool isBlankByte(unsigned char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
constexpr bool isAlphaByte(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
constexpr bool isAlnumByte(unsigned char c) { return isAlphaByte(c) || (c >= '0' && c <= '9'); }

// An X3 parser of one byte for which Test holds.
template <bool (*Test)(unsigned char)>
struct ByteClass : x3::char_parser<ByteClass<Test>> {
  using attribute_type = char;
  static bool const has_attribute = true;
  template <typename Char, typename Context>
  bool test(Char ch, Context const&) const {
    return Test(static_cast<unsigned char>(ch));
  }
};

const ByteClass<isBlankByte> blank = {};
const ByteClass<isAlphaByte> alpha = {};
const ByteClass<isAlnumByte> alnum = {};

}  // namespace loci::dsl::parser
