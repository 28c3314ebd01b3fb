// X3 parser configuration: iterator, skipper (white space and comments) and context
// types (the error handler and the nesting counter), shared by the grammar
// instantiation (grammar.cpp), its caller (parse.cpp) and the syntax-tree converter
// (ast_converter.cpp).
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <functional>
#include <iterator>
#include <string>

#include "dsl/parser/byte_class.h"
#include "dsl/parser/error_handler.h"
#include "dsl/parser/nesting_guard.h"

namespace loci::dsl::parser {

namespace x3 = boost::spirit::x3;

using iterator_type = std::string::const_iterator;

// White space, `# ...` and `// ...` comments to the end of the line.
const auto skipper = blank | x3::lexeme['#' >> *(x3::char_ - x3::eol)] |
                     x3::lexeme["//" >> *(x3::char_ - x3::eol)];
using skipper_type = std::remove_cv_t<decltype(skipper)>;

using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using error_handler_type = x3::error_handler<iterator_type>;
using handler_context_type =
    x3::context<x3::error_handler_tag, std::reference_wrapper<error_handler_type>, phrase_context_type>;
using context_type = x3::context<NestingTag, std::reference_wrapper<NestingCounter>, handler_context_type>;

// Skips white space and comments, as the skipper does, so a caret lands on a token.
inline iterator_type skipBlank(iterator_type it, iterator_type end) {
  while (it != end) {
    if (isBlankByte(static_cast<unsigned char>(*it))) {
      ++it;
    } else if (*it == '#' || (*it == '/' && std::next(it) != end && *std::next(it) == '/')) {
      while (it != end && *it != '\n') ++it;
    } else {
      break;
    }
  }
  return it;
}

}  // namespace loci::dsl::parser
