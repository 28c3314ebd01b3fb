#include "engine/io/bif_format.h"

#include <fstream>
#include <optional>
#include <ostream>

#include "engine/base/error.h"
#include "engine/io/bayes_net_builder.h"
#include "engine/io/bayes_net_structure.h"
#include "engine/io/text_tokens.h"

namespace loci {

namespace {

constexpr std::string_view kPunctuation = "{}()[];,|";

TextSyntax bifSyntax() {
  TextSyntax s;
  s.cComments = true;
  s.punctuation = kPunctuation;
  s.quotedWords = true;
  s.skipByteOrderMark = true;
  return s;
}

// Whether the token just taken is the punctuation `c` (a quoted "{" is a name).
bool is(const TextTokens& t, std::string_view tok, char c) {
  return !t.lastQuoted() && tok.size() == 1 && tok[0] == c;
}

bool isPunct(const TextTokens& t, std::string_view tok) {
  return !t.lastQuoted() && tok.size() == 1 && kPunctuation.find(tok[0]) != std::string_view::npos;
}

void expect(TextTokens& t, char c) {
  const std::string what = std::string("'") + c + "'";
  const std::string_view tok = t.word(what.c_str());
  if (!is(t, tok, c)) t.failAt(t.lastPosition(), "expected " + what + ", found '" + std::string(tok) + "'");
}

// A name: a word or a quoted word, not punctuation.
std::string name(TextTokens& t, const char* what) {
  const std::string_view tok = t.word(what);
  if (isPunct(t, tok)) t.failAt(t.lastPosition(), std::string("expected ") + what + ", found '" + std::string(tok) + "'");
  return std::string(tok);
}

// Skips the rest of a `property ...;` (end ';') or of a block whose '{' was taken
// (end '}'), nested braces included.
void skipTo(TextTokens& t, char end) {
  const auto at = t.lastPosition();
  std::size_t depth = 0;
  for (;;) {
    if (t.atEnd()) t.failAt(at, std::string("unterminated ") + (end == ';' ? "property (no ';')" : "block (no '}')"));
    const std::string_view tok = t.word("");
    if (is(t, tok, '{')) {
      ++depth;
    } else if (is(t, tok, '}')) {
      if (depth == 0 && end == '}') return;
      if (depth == 0) t.failAt(t.lastPosition(), "a property ends at '}' without its ';'");
      --depth;
    } else if (end == ';' && depth == 0 && is(t, tok, ';')) {
      return;
    }
  }
}

// Probabilities up to ';' (commas optional), at most `max` of them.
std::vector<double> values(TextTokens& t, std::size_t max) {
  std::vector<double> v;
  for (;;) {
    if (const char c = t.peekPunctuation()) {
      t.word("");
      if (c == ';') return v;
      if (c != ',') t.failAt(t.lastPosition(), std::string("expected a probability or ';', found '") + c + "'");
      continue;
    }
    if (v.size() == max) t.fail("more than " + std::to_string(max) + " probabilities before ';'");
    v.push_back(t.real("a probability"));
    if (v.back() < 0) t.failAt(t.lastPosition(), "a probability is negative");
  }
}

// Words up to `close` (commas optional).
std::vector<std::pair<std::string, TextPosition>> list(TextTokens& t, char close, const char* what) {
  std::vector<std::pair<std::string, TextPosition>> out;
  for (;;) {
    if (t.peekIs(close)) {
      t.word("");
      return out;
    }
    if (t.peekIs(',')) {
      t.word("','");
      continue;
    }
    const auto at = t.position();
    out.emplace_back(name(t, what), at);
  }
}

// How a name is written: bare when it is a word, else quoted.
std::string written(const std::string& s, const std::string& what) {
  bool bare = !s.empty();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '"' || c == '\n' || c == '\r')
      throw InvalidArgument("BIF cannot write " + what + " '" + s + "' (it holds a quote or a line break)");
    if (c == ' ' || c == '\t' || c == '\f' || c == '\v' || kPunctuation.find(c) != std::string_view::npos ||
        (c == '/' && i + 1 < s.size() && (s[i + 1] == '/' || s[i + 1] == '*')))
      bare = false;
  }
  return bare ? s : "\"" + s + "\"";
}

}  // namespace

FactorGraph BifFormat::read(const std::string& path, const IoLimits& limits) {
  TextTokens t = TextTokens::fromFile(path, limits, bifSyntax());
  return parseTokens(t);
}

FactorGraph BifFormat::parse(const std::string& text, const std::string& name, const IoLimits& limits) {
  TextTokens t(text, name, limits, bifSyntax());
  return parseTokens(t);
}

FactorGraph BifFormat::parseTokens(TextTokens& t) {
  BayesNetBuilder b(t.name(), t.limits());
  while (!t.atEnd()) {
    const std::string_view kw = t.word("a block");
    const std::string k = t.lastQuoted() ? "\"" + std::string(kw) + "\"" : std::string(kw);
    if (k == "network") {
      name(t, "the network's name");
      expect(t, '{');
      skipTo(t, '}');
    } else if (k == "variable") {
      readVariable(t, b);
    } else if (k == "probability") {
      readProbability(t, b);
    } else {
      t.failAt(t.lastPosition(), "expected 'network', 'variable' or 'probability', found '" + k + "'");
    }
  }
  return b.finish(t.position());
}

void BifFormat::readVariable(TextTokens& t, BayesNetBuilder& b) {
  const auto at = t.position();
  const std::string var = name(t, "a variable name");
  expect(t, '{');
  std::optional<std::vector<std::string>> states;
  for (;;) {
    const std::string_view kw = t.word("'type', 'property' or '}'");
    if (is(t, kw, '}')) break;
    if (!t.lastQuoted() && kw == "property") {
      skipTo(t, ';');
      continue;
    }
    if (t.lastQuoted() || kw != "type")
      t.failAt(t.lastPosition(), "expected 'type', 'property' or '}' in variable '" + var + "', found '" +
                                     std::string(kw) + "'");
    if (states) t.failAt(t.lastPosition(), "variable '" + var + "' has a second type");
    const auto typeAt = t.position();
    if (name(t, "'discrete'") != "discrete")
      t.failAt(typeAt, "variable '" + var + "' is not discrete (only 'type discrete' is supported)");
    expect(t, '[');
    const auto countAt = t.position();
    const std::size_t n = t.count("the number of states", std::size_t{1} << 40);
    t.needTokens(n, 1, "the number of states");
    expect(t, ']');
    expect(t, '{');
    states.emplace();
    for (auto& [s, p] : list(t, '}', "a state name")) states->push_back(std::move(s));
    if (states->size() != n)
      t.failAt(countAt, "variable '" + var + "' declares " + std::to_string(n) + " states but lists " +
                            std::to_string(states->size()));
    expect(t, ';');
  }
  if (!states) t.failAt(at, "variable '" + var + "' has no 'type discrete [ n ] { ... };'");
  b.addVariable(var, std::move(*states), at);
}

void BifFormat::readProbability(TextTokens& t, BayesNetBuilder& b) {
  const auto at = t.lastPosition();
  expect(t, '(');
  const auto childAt = t.position();
  const VarId child = b.variable(name(t, "the child variable"), childAt, "the child");
  std::vector<std::pair<std::string, TextPosition>> parentNames;
  if (t.peekIs('|')) {
    t.word("'|'");
    parentNames = list(t, ')', "a parent variable");
    if (parentNames.empty()) t.failAt(t.lastPosition(), "'|' with no parent variable after it");
  } else {
    parentNames = list(t, ')', "a parent variable");  // JavaBayes: ( child parent ... )
  }
  std::vector<VarId> parents;
  for (const auto& [p, pAt] : parentNames) parents.push_back(b.variable(p, pAt, "the parent"));
  const std::size_t cpt = b.beginCpt(child, parents, at);
  expect(t, '{');
  readEntries(t, b, cpt, parents);
}

void BifFormat::readEntries(TextTokens& t, BayesNetBuilder& b, std::size_t cpt, const std::vector<VarId>& parents) {
  const std::size_t card = b.childCard(cpt);
  for (;;) {
    const auto at = t.position();
    const std::string_view kw = t.word("a row, 'table', 'default' or '}'");
    if (is(t, kw, '}')) return;
    const std::string k = t.lastQuoted() ? "" : std::string(kw);
    if (k == "property") {
      skipTo(t, ';');
    } else if (k == "table") {
      b.setTable(cpt, values(t, card * b.rows(cpt)), false, at);
    } else if (k == "default") {
      b.setDefault(cpt, values(t, card), at);
    } else if (k == "(") {
      const auto states = list(t, ')', "a parent state");
      if (states.size() != parents.size())
        t.failAt(at, "a row names " + std::to_string(states.size()) + " parent states, the table has " +
                         std::to_string(parents.size()) + " parents");
      std::vector<std::size_t> st;
      for (std::size_t i = 0; i < states.size(); ++i) st.push_back(b.state(parents[i], states[i].first, states[i].second));
      b.setRow(cpt, st, values(t, card), at);
    } else {
      t.failAt(at, "expected a row '( ... )', 'table', 'default' or '}', found '" + std::string(kw) + "'");
    }
  }
}

void BifFormat::write(std::ostream& os, const FactorGraph& g, const std::string& networkName) {
  const BayesNetStructure bn = findBayesNet(g);
  if (!bn.isBayesNet()) throw InvalidArgument("BIF: the factor graph is not a Bayesian network: " + bn.refusal);
  os << "network " << written(networkName, "the network name") << " {\n}\n";
  for (const Variable& v : g.variables()) {
    os << "variable " << written(v.name(), "variable") << " {\n  type discrete [ " << v.card() << " ] { ";
    for (std::size_t s = 0; s < v.card(); ++s) os << (s ? ", " : "") << written(v.states()[s], "state");
    os << " };\n}\n";
  }
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const CptRows r = cptRows(g.factor(a), bn.child[a]);
    const Variable& child = g.variable(r.child);
    os << "probability ( " << written(child.name(), "variable");
    for (std::size_t i = 0; i < r.parents.size(); ++i)
      os << (i ? ", " : " | ") << written(g.variable(r.parents[i]).name(), "variable");
    os << " ) {\n";
    std::vector<std::size_t> st(r.parents.size(), 0);
    for (std::size_t row = 0; row * child.card() < r.values.size(); ++row) {
      if (r.parents.empty()) {
        os << "  table ";
      } else {
        os << "  (";
        for (std::size_t i = 0; i < st.size(); ++i)
          os << (i ? ", " : "") << written(g.variable(r.parents[i]).states()[st[i]], "state");
        os << ") ";
      }
      for (std::size_t c = 0; c < child.card(); ++c) os << (c ? ", " : "") << shortestDouble(r.values[row * child.card() + c]);
      os << ";\n";
      for (std::size_t l = st.size(); l-- > 0;) {
        if (++st[l] < g.variable(r.parents[l]).card()) break;
        st[l] = 0;
      }
    }
    os << "}\n";
  }
}

void BifFormat::writeFile(const std::string& path, const FactorGraph& g) {
  std::ofstream out(path);
  if (!out) throw InvalidArgument("BIF: cannot write '" + path + "'");
  write(out, g);
  if (!out) throw InvalidArgument("BIF: writing '" + path + "' failed");
}

}  // namespace loci
