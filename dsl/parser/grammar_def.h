// The model-language grammar (Boost.Spirit X3). The rule names are what a syntax error
// says was expected, so every operand of an expectation (`a > b`) is a named rule or a
// literal (X3 names anything else by its mangled C++ type). docs/model-language.md
// gives the same grammar in EBNF.
#pragma once

#include <boost/spirit/home/x3.hpp>

#include "dsl/parser/ast.h"
#include "dsl/parser/ast_adapted.h"
#include "dsl/parser/byte_class.h"
#include "dsl/parser/error_handler.h"
#include "dsl/parser/grammar.h"
#include "dsl/parser/nesting_guard.h"

namespace loci::dsl::parser {

namespace x3 = boost::spirit::x3;
using x3::char_;
using x3::lexeme;
using x3::lit;

// Numbers never read "inf" or "nan": those are identifiers.
struct NumberPolicies : x3::real_policies<double> {
  template <typename Iterator, typename Attribute>
  static bool parse_nan(Iterator&, Iterator const&, Attribute&) { return false; }
  template <typename Iterator, typename Attribute>
  static bool parse_inf(Iterator&, Iterator const&, Attribute&) { return false; }
};
const x3::real_parser<double, NumberPolicies> real = {};

// A keyword: the word, not followed by an identifier character.
inline auto kw(const char* word) { return lexeme[lit(word) >> !(alnum | '_')]; }
inline auto kwString(const char* word) { return lexeme[x3::string(word) >> !(alnum | '_')]; }

// Words that cannot be identifiers (they would be ambiguous inside formulas).
struct Reserved : x3::symbols<> {
  Reserved() { add("not")("and")("or")("forall")("exists")("true")("false")("where")("for"); }
};
const Reserved reserved;

struct IdentifierClass;
struct IdentifiersClass;
struct TypeNamesClass;
struct StatesClass;
struct NumberClass;
struct IntegerClass;
struct ValueListClass;
struct AtomListClass;
struct NameClass;
struct StateClass;
struct QuotedClass;
struct ParamRefClass : Annotate {};
struct ValueClass : Annotate {};
struct BinderClass : Annotate {};
struct BindersClass;
struct AtomClass : Annotate {};
struct BoolLitClass : Annotate {};
struct TermClass : Annotate {};
struct ComparisonClass : Annotate {};
struct OperandClass : Annotate {};
struct PrimaryClass : Annotate {};
struct UnaryClass : Annotate {};
struct QuantifiedClass : Annotate {};
struct AndTailClass : Annotate {};
struct OrTailClass : Annotate {};
struct ImpliesTailClass : Annotate {};
struct IffTailClass : Annotate {};
struct ConjClass : Annotate {};
struct DisjClass : Annotate {};
struct ImpliesClass : Annotate {};
struct FormulaClass : Annotate {};
struct IncludeClass : Annotate {};
struct RangeClass;
struct DomainBodyClass;
struct DomainClass : Annotate {};
struct TypeDeclClass : Annotate {};
struct RelationClass : Annotate {};
struct ConstClass : Annotate {};
struct DomainRefClass : Annotate {};
struct ParamsClass;
struct VarClass : Annotate {};
struct EvidenceClass : Annotate {};
struct KeyClass;
struct ValuesClass;
struct EntryClass : Annotate {};
struct FactorKindClass;
struct FactorClass : Annotate {};
struct WeightClass;
struct FormulaDeclClass : Annotate {};
struct StatementClass : Annotate {};
struct ProgramClass : ErrorHandler {};

const x3::rule<IdentifierClass, std::string> identifier = "identifier";
const x3::rule<IdentifiersClass, std::vector<std::string>> identifiers = "identifier";
const x3::rule<TypeNamesClass, std::vector<std::string>> type_names = "type name";
const x3::rule<StatesClass, std::vector<std::string>> states = "state name";
const x3::rule<NumberClass, double> number = "a number";
const x3::rule<IntegerClass, long> integer = "a 64-bit integer";
const x3::rule<ValueListClass, std::vector<ast::Value>> value_list = "value (number, constant or param(\"path\"))";
const x3::rule<AtomListClass, std::vector<ast::Atom>> atom_list = "atom name(args)";
const x3::rule<NameClass, std::string> name = "name";
const x3::rule<StateClass, std::string> state = "state name";
const x3::rule<QuotedClass, std::string> quoted = "quoted string";
const x3::rule<ParamRefClass, ast::ParamRef> param_ref = "param(\"path\")";
const x3::rule<ValueClass, ast::Value> value = "value (number, constant or param(\"path\"))";
const x3::rule<BinderClass, ast::Binder> binder = "binder (name: Type)";
const x3::rule<BindersClass, std::vector<ast::Binder>> binders = "binders (name: Type, ...)";
const x3::rule<AtomClass, ast::Atom> atom = "atom name(args)";
const x3::rule<BoolLitClass, ast::Atom> bool_lit = "true or false";
const x3::rule<TermClass, ast::Term> term = "term";
const x3::rule<ComparisonClass, ast::Comparison> comparison = "comparison";
const x3::rule<OperandClass, ast::Operand> operand = "formula";
const x3::rule<PrimaryClass, ast::Operand> primary = "atom, comparison or (formula)";
const x3::rule<UnaryClass, ast::Unary> unary = "negation";
const x3::rule<QuantifiedClass, ast::Quantified> quantified = "quantified formula";
const x3::rule<AndTailClass, ast::Tail> and_tail = "conjunction";
const x3::rule<OrTailClass, ast::Tail> or_tail = "disjunction";
const x3::rule<ImpliesTailClass, ast::Tail> implies_tail = "implication";
const x3::rule<IffTailClass, ast::Tail> iff_tail = "equivalence";
const x3::rule<ConjClass, ast::Chain> conj = "formula";
const x3::rule<DisjClass, ast::Chain> disj = "formula";
const x3::rule<ImpliesClass, ast::Chain> implies = "formula";
const x3::rule<FormulaClass, ast::Chain> formula = "formula";
const x3::rule<IncludeClass, ast::Include> include = "include";
const x3::rule<RangeClass, ast::Range> range = "range lo..hi";
const x3::rule<DomainBodyClass, ast::DomainBody> domain_body = "range lo..hi or {state, ...}";
const x3::rule<DomainClass, ast::Domain> domain = "domain";
const x3::rule<TypeDeclClass, ast::TypeDecl> type_decl = "type";
const x3::rule<RelationClass, ast::Relation> relation = "relation";
const x3::rule<ConstClass, ast::Const> constant = "const";
const x3::rule<DomainRefClass, ast::DomainRef> domain_ref = "domain name";
const x3::rule<ParamsClass, std::vector<ast::Binder>> params = "parameter list (name: Type, ...)";
const x3::rule<VarClass, ast::Var> var = "var";
const x3::rule<EvidenceClass, ast::Evidence> evidence = "evidence";
const x3::rule<KeyClass, std::vector<std::string>> key = "key (state or (state, ...))";
const x3::rule<ValuesClass, std::vector<ast::Value>> values = "value or [value, ...]";
const x3::rule<EntryClass, ast::Entry> entry = "table entry";
const x3::rule<FactorKindClass, std::string> factor_kind = "cpt, poisson, function or potential";
const x3::rule<FactorClass, ast::Factor> factor = "factor";
const x3::rule<WeightClass, ast::Weight> weight = "hard, weight W or prob P";
const x3::rule<FormulaDeclClass, ast::FormulaDecl> formula_decl = "formula";
const x3::rule<StatementClass, ast::Statement> statement = "statement";
const program_type program = "model";

const auto identifier_def = lexeme[(alpha | char_('_')) >> *(alnum | char_('_'))] - lexeme[reserved >> !(alnum | '_')];
const auto identifiers_def = identifier % ',';
const auto type_names_def = identifier % ',';
const auto state_def = lexeme[+(alnum | char_('_'))];
const auto states_def = state % ',';
const auto number_def = real;
const auto integer_def = x3::long_;
const auto value_list_def = value % ',';
const auto atom_list_def = atom % ',';
const auto quoted_def = lexeme['"' > *(char_ - '"' - x3::eol) > '"'];
const auto param_ref_def = kw("param") > '(' > quoted > -(',' > number) > ')';
// A name in a value may be a reserved word: function tables map to `true`/`false`.
const auto name_def = lexeme[(alpha | char_('_')) >> *(alnum | char_('_'))];
const auto value_def = number | param_ref | name;
const auto binder_def = identifier >> ':' > identifier;
const auto binders_def = binder % ',';
const auto atom_def = identifier >> '(' >> -(identifier % ',') > ')';

// `true` and `false` are atoms without arguments.
const auto bool_lit_def = (kwString("true") | kwString("false")) >> x3::attr(std::vector<std::string>());
const auto term_def = atom | identifier;
const auto comparison_def = term >> (x3::string("==") | x3::string("!=")) > state;
const auto primary_def = ('(' > formula > ')') | bool_lit | comparison | atom;
const auto unary_def = (x3::string("!") | kwString("not")) > operand;
const auto quantified_def = (kwString("forall") | kwString("exists")) > binders > -(kw("where") > formula) > '.' > formula;
// Every formula level passes here: `(`, negations and quantifiers each nest one deeper.
const auto operand_def = nested[unary | quantified | primary];
const auto and_tail_def = (x3::string("&") | kwString("and")) > operand;
const auto conj_def = operand >> *and_tail;
const auto or_tail_def = (x3::string("|") | kwString("or")) > conj;
const auto disj_def = conj >> *or_tail;
const auto implies_tail_def = x3::string("->") > disj;
const auto implies_def = disj >> *implies_tail;
const auto iff_tail_def = x3::string("<->") > implies;
const auto formula_def = implies >> *iff_tail;

const auto include_def = kw("include") > quoted > x3::attr(std::string()) > ';';
const auto range_def = integer >> ".." > integer;
const auto domain_body_def = range | ('{' > states > '}');
const auto domain_def = kw("domain") > identifier > '=' > domain_body > ';';
const auto type_decl_def = kw("type") > identifiers > x3::attr(std::string()) > ';';
const auto relation_def = kw("relation") > identifier > '(' > type_names > ')' > ';';
const auto constant_def = kw("const") > identifier > '=' > value > ';';
const auto domain_ref_def = identifier >> x3::attr(std::string());
const auto params_def = '(' > -(binder % ',') > ')';
const auto var_def = kw("var") > identifier > params > ':' > domain_ref > -(kw("where") > formula) > ';';
const auto evidence_def = kw("evidence") > identifier > params > "->" > atom > ';';
const auto key_def = ('(' > states > ')') | x3::repeat(1)[state];
const auto values_def = ('[' > value_list > ']') | x3::repeat(1)[value];
const auto entry_def = -(&(key >> ':') >> key >> ':') >> values >> -(lit(',') | ';');
const auto factor_kind_def =
    kwString("cpt") | kwString("poisson") | kwString("function") | kwString("potential");
const auto factor_def = factor_kind > identifier > ':' > atom_list > -('|' > atom_list) >
                        -(kw("for") > binders) > -(kw("where") > formula) > '{' > *entry > '}';
const auto weight_def = (kwString("hard") | kwString("weight") | kwString("prob")) > -value;
const auto formula_decl_def = kw("formula") > identifier > weight > ':' > formula > ';';
const auto statement_def =
    include | domain | type_decl | relation | constant | var | evidence | factor | formula_decl;
const auto program_def = *statement;

BOOST_SPIRIT_DEFINE(identifier, identifiers, type_names, state, states, number, integer, value_list, atom_list, name, quoted, param_ref, value, binder, binders, atom, bool_lit, term, comparison,
                    primary, unary, quantified, operand, and_tail, conj, or_tail, disj, implies_tail, implies,
                    iff_tail, formula, include, range, domain_body, domain, type_decl, relation, constant,
                    domain_ref, params, var, evidence, key, values, entry, factor_kind, factor, weight,
                    formula_decl, statement, program)

}  // namespace loci::dsl::parser

namespace loci::dsl {
inline const parser::program_type& programGrammarDef() { return parser::program; }
}  // namespace loci::dsl
