// Runs the X3 grammar, turns an expectation failure into a ParseError that points at
// the missing piece, converts the syntax tree (AstConverter) and follows includes.
#include "dsl/parser/parse.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "dsl/parser/ast_converter.h"
#include "dsl/parser/config.h"
#include "dsl/parser/grammar.h"
#include "dsl/parser/line_index.h"
#include "engine/base/input_file.h"

namespace loci::dsl {

namespace {

namespace x3 = boost::spirit::x3;
using Iterator = parser::iterator_type;
using parser::isAlnumByte;
using parser::isBlankByte;
using parser::skipBlank;

// Just after the last token before `where`, skipping blanks and comments as the skipper
// does (a string is one token): where a missing ';' or ':' belongs.
Iterator endOfPreviousToken(Iterator begin, Iterator where) {
  Iterator it = begin, lastEnd = begin;
  while (it != where) {
    if (isBlankByte(static_cast<unsigned char>(*it))) {
      ++it;
    } else if (*it == '#' || (*it == '/' && std::next(it) != where && *std::next(it) == '/')) {
      while (it != where && *it != '\n') ++it;
    } else if (*it == '"') {
      ++it;
      while (it != where && *it != '"') ++it;
      if (it != where) ++it;
      lastEnd = it;
    } else {
      lastEnd = ++it;
    }
  }
  return lastEnd;
}

// The token at `it` for "found ...": a whole word, or one character; a byte outside
// printable ASCII by its value (UTF-8 is allowed in comments and strings only).
std::string tokenAt(Iterator it, Iterator end) {
  if (it == end) return "end of file";
  const auto byte = static_cast<unsigned char>(*it);
  if (byte < 0x20 || byte >= 0x7F) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", byte);
    return std::string("byte ") + hex + (byte >= 0x80 ? " (not ASCII: UTF-8 is allowed only in comments and strings)" : "");
  }
  auto word = [](char c) { return isAlnumByte(static_cast<unsigned char>(c)) || c == '_'; };
  Iterator stop = std::next(it);
  if (word(*it))
    while (stop != end && word(*stop)) ++stop;
  return "'" + std::string(it, stop) + "'";
}

}  // namespace

Program parseModel(const std::string& text, const std::string& fileName, const DslLimits& limits) {
  Program program;
  program.sources[fileName] = text;
  const LineIndex lines(text);
  Iterator first = text.begin();
  const Iterator last = text.end();
  std::ostringstream sink;
  parser::error_handler_type handler(first, last, sink, fileName);
  const parser::AstConverter converter(text, fileName, handler, lines, limits);
  if (text.size() > limits.maxFileBytes) {
    throw ParseError(converter.at(first + static_cast<std::ptrdiff_t>(limits.maxFileBytes)),
                     "the model text is longer than the limit of " + std::to_string(limits.maxFileBytes) +
                         " bytes (DslLimits::maxFileBytes)",
                     text);
  }
  parser::NestingCounter nesting{0, limits.maxNesting};
  ast::Program tree;
  const auto grammar = x3::with<x3::error_handler_tag>(std::ref(handler))[x3::with<parser::NestingTag>(
      std::ref(nesting))[programGrammar()]];
  bool ok = false;
  try {
    ok = x3::phrase_parse(first, last, grammar, parser::skipper, tree);
  } catch (const parser::NestingTooDeep<Iterator>& e) {
    throw ParseError(converter.at(e.where), nestingLimitMessage(limits), text);
  } catch (const x3::expectation_failure<Iterator>& e) {
    const Iterator where = skipBlank(e.where(), last);
    const std::string found = tokenAt(where, last);
    // When the next token is on a later line, the missing piece belongs at the end of
    // the previous token's line: point there, and say where the parser went on.
    const Iterator prev = endOfPreviousToken(text.begin(), where);
    if (prev != text.begin() && std::find(prev, where, '\n') != where)
      throw ParseError(converter.at(prev),
                       "expected " + e.which() + ", found " + found +
                           (where == last ? "" : " on line " + std::to_string(converter.at(where).line)),
                       text);
    throw ParseError(converter.at(where), "expected " + e.which() + ", found " + found, text);
  }
  first = skipBlank(first, last);
  if (!ok || first != last) {
    const auto byte = static_cast<unsigned char>(*first);
    throw ParseError(converter.at(first),
                     byte < 0x20 || byte >= 0x7F
                         ? "unexpected " + tokenAt(first, last)
                         : "expected a statement (include, domain, type, relation, const, var, evidence, cpt, "
                           "poisson, function, potential or formula)",
                     text);
  }
  for (const auto& s : tree) converter.append(s, program.statements);
  return program;
}

namespace {

struct Loader {
  const DslLimits& limits;
  Program out;
  std::set<std::string> seen;

  void load(const std::string& path, std::size_t depth) {
    std::error_code ec;
    auto canonical = std::filesystem::weakly_canonical(path, ec).string();
    if (ec) canonical = path;
    if (!seen.insert(canonical).second) return;
    Program p = parseModel(readRegularFile(path, limits.maxFileBytes, "model file"), path, limits);
    for (auto& [file, text] : p.sources) out.sources[file] = text;
    const auto dir = std::filesystem::path(path).parent_path();
    for (auto& s : p.statements) {
      if (const auto* inc = std::get_if<IncludeDecl>(&s)) include(*inc, (dir / inc->path).string(), path, depth);
      out.statements.push_back(std::move(s));
    }
  }

  void include(const IncludeDecl& inc, const std::string& target, const std::string& from, std::size_t depth) {
    const std::string& source = out.sources[from];
    if (depth + 1 >= limits.maxIncludeDepth)
      throw ParseError(inc.pos,
                       "includes nest deeper than the limit of " + std::to_string(limits.maxIncludeDepth) +
                           " files (DslLimits::maxIncludeDepth)",
                       source);
    try {
      load(target, depth + 1);
    } catch (const FileError& e) {
      if (e.file() != target) throw;
      throw ParseError(inc.pos, "cannot include '" + inc.path + "': " + e.reason(), source);
    }
  }
};

}  // namespace

Program loadModels(const std::vector<std::string>& paths, const DslLimits& limits) {
  Loader loader{limits, {}, {}};
  for (const auto& p : paths) loader.load(p, 0);
  return std::move(loader.out);
}

}  // namespace loci::dsl
