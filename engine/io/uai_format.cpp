#include "engine/io/uai_format.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>

#include "engine/base/error.h"
#include "engine/io/bayes_net_structure.h"
#include "engine/io/text_tokens.h"

namespace loci {

namespace {

constexpr std::size_t kMaxCount = std::size_t{1} << 40;

// Bytes a variable of `card` states is charged (its name and state names).
double variableBytes(std::size_t card) { return 64.0 + 32.0 * static_cast<double>(card); }

}  // namespace

UaiModel UaiFormat::read(const std::string& path, const IoLimits& limits) {
  return parseTokens(TextTokens::fromFile(path, limits));
}

UaiModel UaiFormat::parse(const std::string& text, const std::string& name, const IoLimits& limits) {
  return parseTokens(TextTokens(text, name, limits));
}

UaiModel UaiFormat::parseTokens(TextTokens&& t) {
  UaiModel m;
  {
    const auto at = t.position();
    const std::string type(t.word("the network type"));
    if (type == "MARKOV") m.type = UaiNetwork::Markov;
    else if (type == "BAYES") m.type = UaiNetwork::Bayes;
    else t.failAt(at, "expected MARKOV or BAYES, found '" + type + "'");
  }
  const std::size_t n = t.count("the number of variables", std::numeric_limits<VarId>::max() - 1);
  t.needTokens(n, 1, "the number of variables");
  std::vector<std::size_t> cards(n);
  for (std::size_t v = 0; v < n; ++v) {
    const auto at = t.position();
    cards[v] = t.count("a cardinality", kMaxCount);
    if (cards[v] == 0) t.failAt(at, "variable " + std::to_string(v) + " has cardinality 0");
    t.charge(variableBytes(cards[v]),
             [&] { return "variable " + std::to_string(v) + " of cardinality " + std::to_string(cards[v]); });
    m.graph.addVariable(Variable(std::to_string(v), cards[v]));
  }
  const std::size_t nf = t.count("the number of factors", kMaxCount);
  t.needTokens(nf, 2, "the number of factors");  // a scope size and an entry count each
  const auto scopes = readScopes(t, m.type, n, nf);
  for (std::size_t a = 0; a < nf; ++a) readTable(t, m, cards, scopes[a], a);
  if (!t.atEnd()) {
    const auto at = t.position();
    t.failAt(at, "unexpected text after the last factor table: '" + std::string(t.word("")) + "'");
  }
  return m;
}

std::vector<std::vector<VarId>> UaiFormat::readScopes(TextTokens& t, UaiNetwork type, std::size_t n, std::size_t nf) {
  std::vector<std::vector<VarId>> scopes(nf);
  for (std::size_t a = 0; a < nf; ++a) {
    const auto scopeAt = t.position();
    const std::size_t k = t.count("a scope size", n);
    t.needTokens(k, 1, "a scope size");
    scopes[a].reserve(k);
    for (std::size_t i = 0; i < k; ++i) {
      const auto at = t.position();
      const std::size_t v = t.count("a variable index", kMaxCount);
      if (v >= n)
        t.failAt(at, "factor " + std::to_string(a) + " uses variable " + std::to_string(v) + ", but there are only " +
                         std::to_string(n) + " variables");
      if (std::find(scopes[a].begin(), scopes[a].end(), v) != scopes[a].end())
        t.failAt(at, "factor " + std::to_string(a) + " lists variable " + std::to_string(v) + " twice");
      scopes[a].push_back(static_cast<VarId>(v));
    }
    if (type == UaiNetwork::Bayes && k == 0)
      t.failAt(scopeAt, "BAYES factor " + std::to_string(a) + " has an empty scope");
  }
  return scopes;
}

void UaiFormat::readTable(TextTokens& t, UaiModel& m, const std::vector<std::size_t>& cards,
                          const std::vector<VarId>& scope, std::size_t a) {
  std::vector<std::size_t> fc;
  fc.reserve(scope.size());
  for (VarId v : scope) fc.push_back(cards[v]);
  std::size_t expected = 1;
  for (std::size_t c : fc) {
    if (expected > kMaxCount / c) t.fail("factor " + std::to_string(a) + " is too large");
    expected *= c;
  }
  const auto at = t.position();
  const std::size_t count = t.count("a table entry count", kMaxCount);
  if (count != expected)
    t.failAt(at, "factor " + std::to_string(a) + " has " + std::to_string(count) + " entries, its scope needs " +
                     std::to_string(expected));
  t.needTokens(count, 1, [a] { return "factor " + std::to_string(a) + ": a table entry count"; });
  t.charge(8.0 * static_cast<double>(count), [a] { return "the table of factor " + std::to_string(a); });
  std::vector<double> values(count);
  for (double& x : values) {
    x = t.real("a table entry");
    if (x < 0) t.failAt(t.lastPosition(), "factor " + std::to_string(a) + " has a negative entry");
  }
  // UAI's last-variable-fastest layout is first-variable-fastest on the reversed scope.
  std::vector<VarId> rev(scope.rbegin(), scope.rend());
  std::vector<std::size_t> revCards(fc.rbegin(), fc.rend());
  Factor f(std::move(rev), std::move(revCards), std::move(values));
  if (m.type == UaiNetwork::Bayes) {
    const VarId child = scope.back();
    const double err = cptRowError(f, f.position(child));
    if (err > 1e-3)
      t.failAt(at, "BAYES factor " + std::to_string(a) + " is not a conditional table of variable " +
                       std::to_string(child) + " (a row sums to 1 " + (err > 0 ? "+/- " + std::to_string(err) : "") +
                       ")");
    m.cptChild.push_back(child);
  }
  m.graph.addFactor(std::move(f));
}

void UaiFormat::write(std::ostream& os, const FactorGraph& g, UaiNetwork type, const std::vector<VarId>& cptChild) {
  LOCI_REQUIRE(cptChild.empty() || cptChild.size() == g.numFactors(),
               "UAI writer: need one CPT child per factor");
  // The scope order in the file: for BAYES the child goes last.
  std::vector<std::vector<VarId>> scopes(g.numFactors());
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const Factor& f = g.factor(a);
    scopes[a] = f.vars();
    if (type != UaiNetwork::Bayes) continue;
    LOCI_REQUIRE(f.arity() > 0, "UAI writer: BAYES factor " + std::to_string(a) + " has an empty scope");
    std::size_t childPos = f.arity();
    if (!cptChild.empty()) {
      childPos = f.position(cptChild[a]);
    } else {
      for (std::size_t p = f.arity(); p-- > 0;)
        if (cptRowError(f, p) <= 1e-6) {
          childPos = p;
          break;
        }
      LOCI_REQUIRE(childPos < f.arity(), "UAI writer: factor " + std::to_string(a) + " is not a conditional table");
    }
    std::rotate(scopes[a].begin() + static_cast<std::ptrdiff_t>(childPos),
                scopes[a].begin() + static_cast<std::ptrdiff_t>(childPos) + 1, scopes[a].end());
  }
  os << (type == UaiNetwork::Bayes ? "BAYES" : "MARKOV") << "\n" << g.numVariables() << "\n";
  for (std::size_t v = 0; v < g.numVariables(); ++v)
    os << (v ? " " : "") << g.variable(static_cast<VarId>(v)).card();
  os << "\n" << g.numFactors() << "\n";
  for (const auto& s : scopes) {
    os << s.size();
    for (VarId v : s) os << " " << v;
    os << "\n";
  }
  const auto flags = os.flags();
  const auto prec = os.precision();
  os << std::setprecision(17);
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const Factor f = g.factor(a).toLinear();
    os << "\n" << f.size() << "\n";
    // Walk the file's layout (last scope variable fastest) and pick loci's entries.
    const auto& s = scopes[a];
    std::vector<std::size_t> stride(s.size()), card(s.size()), st(s.size(), 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      stride[i] = f.stride(s[i]);
      card[i] = f.cards()[f.position(s[i])];
    }
    std::size_t idx = 0;
    for (std::size_t e = 0; e < f.size(); ++e) {
      os << (e ? " " : "") << f[idx];
      for (std::size_t l = s.size(); l-- > 0;) {
        if (++st[l] < card[l]) {
          idx += stride[l];
          break;
        }
        st[l] = 0;
        idx -= (card[l] - 1) * stride[l];
      }
    }
    os << "\n";
  }
  os.flags(flags);
  os.precision(prec);
}

void UaiFormat::writeFile(const std::string& path, const FactorGraph& g, UaiNetwork type,
                          const std::vector<VarId>& cptChild) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path);
  write(out, g, type, cptChild);
  if (!out) throw Error("writing " + path + " failed");
}

Evidence UaiFormat::readEvidence(const std::string& path, const FactorGraph& g, const IoLimits& limits) {
  return parseEvidenceTokens(TextTokens::fromFile(path, limits), g);
}

Evidence UaiFormat::parseEvidence(const std::string& text, const FactorGraph& g, const std::string& name,
                                  const IoLimits& limits) {
  return parseEvidenceTokens(TextTokens(text, name, limits), g);
}

Evidence UaiFormat::parseEvidenceTokens(TextTokens&& t, const FactorGraph& g) {
  Evidence e;
  if (t.atEnd()) return e;  // an empty file: no evidence
  // `k v x ...` has an odd number of tokens; the multi-sample form `1 k v x ...` even.
  const std::size_t tokens = t.remaining();
  if (tokens % 2 == 0) {
    const auto at = t.position();
    const std::size_t samples = t.count("the number of evidence samples", kMaxCount);
    if (samples != 1) t.failAt(at, "expected one evidence sample, found " + std::to_string(samples));
  }
  const auto at = t.position();
  const std::size_t k = t.count("the number of observed variables", g.numVariables());
  const std::size_t left = tokens - (tokens % 2 == 0 ? 2 : 1);
  if (left != 2 * k)
    t.failAt(at, std::to_string(k) + " observed variables announced, but " + std::to_string(left) +
                     " numbers follow (expected " + std::to_string(2 * k) + ")");
  for (std::size_t i = 0; i < k; ++i) {
    const auto vAt = t.position();
    const std::size_t v = t.count("a variable index", kMaxCount);
    if (v >= g.numVariables())
      t.failAt(vAt, "evidence on variable " + std::to_string(v) + ", but the model has " +
                        std::to_string(g.numVariables()) + " variables");
    const auto sAt = t.position();
    const std::size_t s = t.count("a state", kMaxCount);
    const std::size_t card = g.variable(static_cast<VarId>(v)).card();
    if (s >= card)
      t.failAt(sAt, "evidence state " + std::to_string(s) + " of variable " + std::to_string(v) +
                        " is out of range (" + std::to_string(card) + " states)");
    if (e.hard().count(static_cast<VarId>(v)) && e.hard().at(static_cast<VarId>(v)) != s)
      t.failAt(vAt, "variable " + std::to_string(v) + " is observed twice with different states");
    e.clamp(static_cast<VarId>(v), s);
  }
  return e;
}

void UaiFormat::writeEvidence(std::ostream& os, const Evidence& e) {
  LOCI_REQUIRE(e.soft().empty(), "UAI evidence: likelihood (soft) evidence has no UAI form");
  os << e.hard().size();
  for (auto [v, s] : e.hard()) os << " " << v << " " << s;
  os << "\n";
}

}  // namespace loci
