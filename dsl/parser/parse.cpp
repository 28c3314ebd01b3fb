// Runs the X3 grammar, turns an expectation failure into a ParseError that points at
// the missing piece, converts the syntax tree (AstConverter) and follows includes.
#include "dsl/parser/parse.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "dsl/parser/ast_converter.h"
#include "dsl/parser/config.h"
#include "dsl/parser/grammar.h"

namespace loci::dsl {

namespace {

namespace x3 = boost::spirit::x3;
using Iterator = parser::iterator_type;
using parser::skipBlank;

// Just after the last token before `where`, skipping blanks and comments as the skipper
// does (a string is one token): where a missing ';' or ':' belongs.
Iterator endOfPreviousToken(Iterator begin, Iterator where) {
  Iterator it = begin, lastEnd = begin;
  while (it != where) {
    if (std::isspace(static_cast<unsigned char>(*it))) {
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

// The token at `it` for "found ...": a whole word, or one character.
std::string tokenAt(Iterator it, Iterator end) {
  if (it == end) return "end of file";
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  Iterator stop = std::next(it);
  if (word(*it))
    while (stop != end && word(*stop)) ++stop;
  return "'" + std::string(it, stop) + "'";
}

}  // namespace

Program parseModel(const std::string& text, const std::string& fileName) {
  Program program;
  program.sources[fileName] = text;
  Iterator first = text.begin();
  const Iterator last = text.end();
  std::ostringstream sink;
  parser::error_handler_type handler(first, last, sink, fileName);
  parser::AstConverter converter(text, fileName, handler);
  ast::Program tree;
  const auto grammar = x3::with<x3::error_handler_tag>(std::ref(handler))[programGrammar()];
  bool ok = false;
  try {
    ok = x3::phrase_parse(first, last, grammar, parser::skipper, tree);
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
    throw ParseError(converter.at(first),
                     "expected a statement (include, domain, type, relation, const, var, evidence, cpt, "
                     "poisson, function, potential or formula)",
                     text);
  }
  for (const auto& s : tree) converter.append(s, program.statements);
  return program;
}

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw loci::Error("cannot read model file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void loadInto(const std::string& path, Program& out, std::set<std::string>& seen) {
  std::error_code ec;
  auto canonical = std::filesystem::weakly_canonical(path, ec).string();
  if (ec) canonical = path;
  if (!seen.insert(canonical).second) return;
  Program p = parseModel(readFile(path), path);
  for (auto& [file, text] : p.sources) out.sources[file] = text;
  const auto dir = std::filesystem::path(path).parent_path();
  for (auto& s : p.statements) {
    if (const auto* inc = std::get_if<IncludeDecl>(&s)) {
      const auto target = (dir / inc->path).string();
      if (!std::filesystem::exists(target)) {
        throw ParseError(inc->pos, "cannot read included file '" + inc->path + "'", out.sources[path]);
      }
      loadInto(target, out, seen);
    }
    out.statements.push_back(std::move(s));
  }
}

}  // namespace

Program loadModels(const std::vector<std::string>& paths) {
  Program out;
  std::set<std::string> seen;
  for (const auto& p : paths) loadInto(p, out, seen);
  return out;
}

}  // namespace loci::dsl
