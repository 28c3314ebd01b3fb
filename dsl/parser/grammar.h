// Declaration of the model-language grammar (defined in grammar_def.h, instantiated
// once in grammar.cpp, because X3 is slow to compile).
#pragma once

#include <boost/spirit/home/x3.hpp>

#include "dsl/parser/ast.h"

namespace loci::dsl::parser {

namespace x3 = boost::spirit::x3;

struct ProgramClass;
using program_type = x3::rule<ProgramClass, ast::Program>;
BOOST_SPIRIT_DECLARE(program_type)

}  // namespace loci::dsl::parser

namespace loci::dsl {
const parser::program_type& programGrammar();
}
