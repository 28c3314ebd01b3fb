#include "engine/io/uai_format.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include "engine/base/error.h"
#include "engine/io/uai_tokens.h"

namespace loci {

namespace {

constexpr std::size_t kMaxCount = std::size_t{1} << 40;

// Largest |row sum - 1| of the conditional table of `child` (position in the scope).
double cptError(const Factor& f, std::size_t childPos) {
  std::size_t stride = 1;
  for (std::size_t i = 0; i < childPos; ++i) stride *= f.cards()[i];
  const std::size_t card = f.cards()[childPos];
  const std::size_t outer = f.size() / (stride * card);
  const Factor lin = f.toLinear();
  double worst = 0.0;
  for (std::size_t o = 0; o < outer; ++o)
    for (std::size_t i = 0; i < stride; ++i) {
      double s = 0.0;
      for (std::size_t c = 0; c < card; ++c) s += lin[o * stride * card + c * stride + i];
      worst = std::max(worst, std::abs(s - 1.0));
    }
  return worst;
}

}  // namespace

UaiModel UaiFormat::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

UaiModel UaiFormat::parse(const std::string& text, const std::string& name) {
  UaiTokens t(text, name);
  UaiModel m;
  {
    const std::size_t line = t.line();
    const std::string type(t.word("the network type"));
    if (type == "MARKOV") m.type = UaiNetwork::Markov;
    else if (type == "BAYES") m.type = UaiNetwork::Bayes;
    else throw FormatError(name, line, "expected MARKOV or BAYES, found '" + type + "'");
  }
  const std::size_t n = t.count("the number of variables", std::numeric_limits<VarId>::max() - 1);
  std::vector<std::size_t> cards(n);
  for (std::size_t v = 0; v < n; ++v) {
    const std::size_t line = t.line();
    cards[v] = t.count("a cardinality", kMaxCount);
    if (cards[v] == 0) throw FormatError(name, line, "variable " + std::to_string(v) + " has cardinality 0");
    m.graph.addVariable(Variable(std::to_string(v), cards[v]));
  }
  const std::size_t nf = t.count("the number of factors", kMaxCount);
  std::vector<std::vector<VarId>> scopes(nf);
  std::vector<std::size_t> scopeLines(nf);
  for (std::size_t a = 0; a < nf; ++a) {
    scopeLines[a] = t.line();
    const std::size_t k = t.count("a scope size", n);
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t line = t.line();
      const std::size_t v = t.count("a variable index", kMaxCount);
      if (v >= n)
        throw FormatError(name, line, "factor " + std::to_string(a) + " uses variable " + std::to_string(v) +
                                          ", but there are only " + std::to_string(n) + " variables");
      if (std::find(scopes[a].begin(), scopes[a].end(), v) != scopes[a].end())
        throw FormatError(name, line, "factor " + std::to_string(a) + " lists variable " + std::to_string(v) + " twice");
      scopes[a].push_back(static_cast<VarId>(v));
    }
    if (m.type == UaiNetwork::Bayes && k == 0)
      throw FormatError(name, scopeLines[a], "BAYES factor " + std::to_string(a) + " has an empty scope");
  }
  for (std::size_t a = 0; a < nf; ++a) {
    std::vector<std::size_t> fc;
    for (VarId v : scopes[a]) fc.push_back(cards[v]);
    std::size_t expected = 1;
    for (std::size_t c : fc) {
      if (expected > kMaxCount / c) t.fail("factor " + std::to_string(a) + " is too large");
      expected *= c;
    }
    const std::size_t line = t.line();
    const std::size_t count = t.count("a table entry count", kMaxCount);
    if (count != expected)
      throw FormatError(name, line, "factor " + std::to_string(a) + " has " + std::to_string(count) +
                                        " entries, its scope needs " + std::to_string(expected));
    std::vector<double> values(count);
    for (double& x : values) {
      const std::size_t vl = t.line();
      x = t.real("a table entry");
      if (x < 0) throw FormatError(name, vl, "factor " + std::to_string(a) + " has a negative entry");
    }
    // UAI's last-variable-fastest layout is first-variable-fastest on the reversed scope.
    std::vector<VarId> rev(scopes[a].rbegin(), scopes[a].rend());
    std::vector<std::size_t> revCards(fc.rbegin(), fc.rend());
    Factor f(rev, revCards, std::move(values));
    if (m.type == UaiNetwork::Bayes) {
      const VarId child = scopes[a].back();
      const double err = cptError(f, f.position(child));
      if (err > 1e-3)
        throw FormatError(name, line, "BAYES factor " + std::to_string(a) + " is not a conditional table of variable " +
                                          std::to_string(child) + " (a row sums to 1 " +
                                          (err > 0 ? "+/- " + std::to_string(err) : "") + ")");
      m.cptChild.push_back(child);
    }
    m.graph.addFactor(std::move(f));
  }
  if (!t.atEnd()) {
    const std::size_t line = t.line();
    throw FormatError(name, line, "unexpected text after the last factor table: '" + std::string(t.word("")) + "'");
  }
  return m;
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
        if (cptError(f, p) <= 1e-6) {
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

Evidence UaiFormat::readEvidence(const std::string& path, const FactorGraph& g) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseEvidence(ss.str(), g, path);
}

Evidence UaiFormat::parseEvidence(const std::string& text, const FactorGraph& g, const std::string& name) {
  UaiTokens t(text, name);
  Evidence e;
  if (t.atEnd()) return e;  // an empty file: no evidence
  // `k v x ...` has an odd number of tokens; the multi-sample form `1 k v x ...` even.
  if (t.remaining() % 2 == 0) {
    const std::size_t line = t.line();
    const std::size_t samples = t.count("the number of evidence samples", kMaxCount);
    if (samples != 1)
      throw FormatError(name, line, "expected one evidence sample, found " + std::to_string(samples));
  }
  const std::size_t line = t.line();
  const std::size_t k = t.count("the number of observed variables", g.numVariables());
  if (t.remaining() != 2 * k)
    throw FormatError(name, line, std::to_string(k) + " observed variables announced, but " +
                                      std::to_string(t.remaining()) + " numbers follow (expected " +
                                      std::to_string(2 * k) + ")");
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t vl = t.line();
    const std::size_t v = t.count("a variable index", kMaxCount);
    if (v >= g.numVariables())
      throw FormatError(name, vl, "evidence on variable " + std::to_string(v) + ", but the model has " +
                                      std::to_string(g.numVariables()) + " variables");
    const std::size_t sl = t.line();
    const std::size_t s = t.count("a state", kMaxCount);
    const std::size_t card = g.variable(static_cast<VarId>(v)).card();
    if (s >= card)
      throw FormatError(name, sl, "evidence state " + std::to_string(s) + " of variable " + std::to_string(v) +
                                      " is out of range (" + std::to_string(card) + " states)");
    if (e.hard().count(static_cast<VarId>(v)) && e.hard().at(static_cast<VarId>(v)) != s)
      throw FormatError(name, vl, "variable " + std::to_string(v) + " is observed twice with different states");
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
