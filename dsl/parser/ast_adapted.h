// Boost.Fusion adaptation of the X3 syntax tree, so the grammar can fill its members.
#pragma once

#include <boost/fusion/include/adapt_struct.hpp>

#include "dsl/parser/ast.h"

BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::ParamRef, path, fallback)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Binder, var, type)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Atom, name, args)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Comparison, lhs, op, rhs)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Tail, op, operand)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Chain, first, rest)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Unary, op, operand)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Quantified, quantifier, binders, condition, body)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Include, path, spare)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Range, lo, hi)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Domain, name, body)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::TypeDecl, names, spare)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Relation, name, types)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Const, name, value)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::DomainRef, name, spare)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Var, name, params, domain, condition)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Evidence, name, params, target)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Entry, key, values)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Factor, kind, name, children, parents, binders, condition, entries)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::Weight, mode, value)
BOOST_FUSION_ADAPT_STRUCT(loci::dsl::ast::FormulaDecl, name, weight, body)
