// The one translation unit that instantiates the X3 grammar (slow to compile).
#include "dsl/parser/config.h"
#include "dsl/parser/grammar_def.h"

namespace loci::dsl::parser {
BOOST_SPIRIT_INSTANTIATE(program_type, iterator_type, context_type)
}  // namespace loci::dsl::parser

namespace loci::dsl {
const parser::program_type& programGrammar() { return parser::program; }
}  // namespace loci::dsl
