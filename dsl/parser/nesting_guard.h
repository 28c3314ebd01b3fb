// The parser's nesting limit (DslLimits::maxNesting): `nested[p]` parses p one level
// deeper and throws NestingTooDeep, holding where, past the limit. X3 descends by
// recursion, so without it a few thousand `(` or `!` overflow the stack.
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <cstddef>
#include <functional>

namespace loci::dsl::parser {

namespace x3 = boost::spirit::x3;

struct NestingTag;

struct NestingCounter {
  std::size_t depth = 0;
  std::size_t limit = 0;
};

template <typename Iterator>
struct NestingTooDeep {
  Iterator where;
};

template <typename Subject>
struct NestedDirective : x3::unary_parser<Subject, NestedDirective<Subject>> {
  using base_type = x3::unary_parser<Subject, NestedDirective<Subject>>;
  static bool const is_pass_through_unary = true;
  constexpr NestedDirective(Subject const& s) : base_type(s) {}

  template <typename Iterator, typename Context, typename RContext, typename Attribute>
  bool parse(Iterator& first, Iterator const& last, Context const& context, RContext& rcontext,
             Attribute& attr) const {
    NestingCounter& counter = x3::get<NestingTag>(context).get();
    if (counter.depth >= counter.limit) {
      Iterator where = first;
      x3::skip_over(where, last, context);
      throw NestingTooDeep<Iterator>{where};
    }
    ++counter.depth;
    struct Leave {
      NestingCounter& c;
      ~Leave() { --c.depth; }
    } leave{counter};
    return this->subject.parse(first, last, context, rcontext, attr);
  }
};

struct NestedGen {
  template <typename Subject>
  constexpr NestedDirective<typename x3::extension::as_parser<Subject>::value_type> operator[](
      Subject const& subject) const {
    return {x3::as_parser(subject)};
  }
};

constexpr NestedGen nested = {};

}  // namespace loci::dsl::parser
