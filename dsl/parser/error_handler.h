// Error handling of the X3 grammar. Rules tagged with ErrorHandler rethrow an
// expectation failure as-is (parse.cpp turns it into loci::dsl::ParseError with the
// rule's name as "what was expected"); rules tagged with Annotate record their source
// range in the error handler's position cache (annotate_on_success).
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <boost/spirit/home/x3/support/utility/annotate_on_success.hpp>
#include <boost/spirit/home/x3/support/utility/error_reporting.hpp>

namespace loci::dsl::parser {

namespace x3 = boost::spirit::x3;

struct Annotate : x3::annotate_on_success {};

struct ErrorHandler : x3::annotate_on_success {
  template <typename Iterator, typename Exception, typename Context>
  x3::error_handler_result on_error(Iterator&, Iterator const&, Exception const&, Context const&) {
    return x3::error_handler_result::rethrow;
  }
};

}  // namespace loci::dsl::parser
