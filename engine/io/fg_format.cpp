#include "engine/io/fg_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <optional>
#include <ostream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/base/error.h"
#include "engine/io/text_tokens.h"

namespace loci {

namespace {

// Reads sizes and numbers off the shared tokenizer with .fg's messages; an error
// names the token just read. `what` is built lazily: only an error needs it.
class FgTokens {
 public:
  explicit FgTokens(TextTokens t) : t_(std::move(t)) {}
  TextTokens& tokens() { return t_; }
  [[noreturn]] void fail(const std::string& what) const { t_.failAt(t_.lastPosition(), what); }

  template <class What> std::size_t nextSize(const What& what) {
    const std::string_view t = t_.take([&] { return what(); });
    if (const auto fast = plainInteger(t)) return *fast;
    std::size_t v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size())
      fail("expected " + what() + " (a non-negative integer), got '" + std::string(t) + "'");
    return v;
  }
  template <class What> double nextDouble(const What& what) {
    const std::string_view t = t_.take([&] { return what(); });
    if (const auto fast = plainDecimal(t)) return *fast;
    double v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size())
      fail("expected " + what() + " (a number), got '" + std::string(t) + "'");
    return v;
  }

 private:
  // Fast paths for the tokens of nearly every .fg file, with from_chars' exact results;
  // nullopt sends anything else (and every error) to from_chars. At most 19 digits
  // cannot overflow 64 bits.
  static std::optional<std::size_t> plainInteger(std::string_view t) {
    if (t.empty() || t.size() > 19) return std::nullopt;
    std::size_t v = 0;
    for (char c : t) {
      if (c < '0' || c > '9') return std::nullopt;
      v = v * 10 + static_cast<std::size_t>(c - '0');
    }
    return v;
  }
  // digits[.digits] with at most 15 digits in all: the digits as an integer m < 10^15
  // and the fraction's length k are exact doubles, so m / 10^k is one correctly rounded
  // division, the value from_chars gives.
  static std::optional<double> plainDecimal(std::string_view t) {
    static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const std::size_t dot = t.find('.');
    const std::size_t digits = t.size() - (dot == std::string_view::npos ? 0 : 1);
    if (digits == 0 || digits > 15 || dot == 0 || dot + 1 == t.size()) return std::nullopt;
    std::uint64_t m = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (i == dot) continue;
      if (t[i] < '0' || t[i] > '9') return std::nullopt;
      m = m * 10 + static_cast<std::uint64_t>(t[i] - '0');
    }
    const std::size_t k = dot == std::string_view::npos ? 0 : t.size() - dot - 1;
    return static_cast<double>(m) / kPow10[k];
  }

  TextTokens t_;
};

// One factor block as read: its labels sit in the reader's shared label array (one
// allocation for all factors); cards and values move into the Factor as they are.
struct RawFactor {
  std::size_t firstLabel = 0;  // labels[firstLabel .. firstLabel + cards.size())
  std::vector<std::size_t> cards;
  std::vector<double> values;
};

struct LabelInfo {
  std::size_t card = 0, line = 0;  // its cardinality, first given on this line
  VarId id = 0;                    // set once every label is known
};
using LabelMap = std::unordered_map<std::size_t, LabelInfo>;

bool canonicalLabel(const std::string& s) {
  if (s.empty() || s.size() > 18) return false;
  if (!std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  return s == "0" || s[0] != '0';
}

// One factor block: its scope, cardinalities (checked against the other factors')
// and listed entries, with the table's size charged to the budget before it is made.
void readFactor(FgTokens& tr, RawFactor& r, std::size_t f, std::vector<std::size_t>& labels, LabelMap& cardOf) {
  TextTokens& t = tr.tokens();
  auto fnName = [f] { return "factor " + std::to_string(f); };
  auto of = [&](const char* what) { return [what, &fnName] { return what + fnName(); }; };
  const std::size_t k = tr.nextSize(of("the number of variables of "));
  t.needTokens(k, 2, [&] { return fnName() + ": the number of variables"; });
  r.firstLabel = labels.size();
  labels.resize(r.firstLabel + k);
  std::size_t* label = labels.data() + r.firstLabel;
  r.cards.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    label[i] = tr.nextSize(of("a variable label of "));
    for (std::size_t j = 0; j < i; ++j)
      if (label[j] == label[i]) tr.fail(fnName() + " lists variable " + std::to_string(label[i]) + " twice");
  }
  std::size_t size = 1;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t c = tr.nextSize(of("a cardinality of "));
    if (c == 0) tr.fail(fnName() + ": variable " + std::to_string(label[i]) + " has cardinality 0");
    // try_emplace makes no node for a known label.
    auto [it, fresh] = cardOf.try_emplace(label[i], LabelInfo{c, t.lastPosition().line});
    if (!fresh && it->second.card != c)
      tr.fail(fnName() + ": variable " + std::to_string(label[i]) + " has cardinality " + std::to_string(c) +
              ", but " + std::to_string(it->second.card) + " on line " + std::to_string(it->second.line));
    if (size > (std::size_t{1} << 40) / c) tr.fail(fnName() + ": table too large");
    size *= c;
    r.cards[i] = c;
    if (fresh) t.charge(64.0 + 32.0 * static_cast<double>(c), [&] { return "variable " + std::to_string(label[i]); });
  }
  t.charge(8.0 * static_cast<double>(size),
           [&] { return "the table of " + fnName() + " (" + std::to_string(size) + " entries)"; });
  const std::size_t m = tr.nextSize(of("the number of entries of "));
  if (m > size) tr.fail(fnName() + " lists " + std::to_string(m) + " entries but its table has " + std::to_string(size));
  t.needTokens(m, 2, [&] { return fnName() + ": the number of entries"; });
  // Entries not yet listed hold -1 (a listed value is >= 0), which finds an index listed
  // twice without a second table; they become 0 at the end.
  constexpr double kUnlisted = -1.0;
  r.values.assign(size, kUnlisted);
  for (std::size_t e = 0; e < m; ++e) {
    const std::size_t idx = tr.nextSize(of("an entry index of "));
    if (idx >= size)
      tr.fail(fnName() + ": entry index " + std::to_string(idx) + " out of range (table has " + std::to_string(size) +
              " entries)");
    if (r.values[idx] != kUnlisted) tr.fail(fnName() + ": entry index " + std::to_string(idx) + " listed twice");
    const double v = tr.nextDouble([&] { return "the value of entry " + std::to_string(idx) + " of " + fnName(); });
    if (!std::isfinite(v) || v < 0.0) tr.fail(fnName() + ": entry value must be finite and >= 0");
    r.values[idx] = v;
  }
  if (m < size) std::replace(r.values.begin(), r.values.end(), kUnlisted, 0.0);
}

FactorGraph readFgTokens(TextTokens tokens) {
  FgTokens tr(std::move(tokens));
  TextTokens& t = tr.tokens();
  auto text = [](const char* s) { return [s] { return std::string(s); }; };
  const std::size_t nf = tr.nextSize(text("the number of factors"));
  t.needTokens(nf, 2, "the number of factors");  // a variable count and an entry count each
  std::vector<RawFactor> raw(nf);
  std::vector<std::size_t> labels;  // of every factor, in file order
  LabelMap cardOf;
  for (std::size_t f = 0; f < nf; ++f) readFactor(tr, raw[f], f, labels, cardOf);
  if (!t.atEnd()) {
    t.word("");
    tr.fail("unexpected text after the last factor");
  }

  // Variables in increasing label order, so ids follow the labels.
  std::vector<std::size_t> sorted;
  sorted.reserve(cardOf.size());
  for (const auto& [l, info] : cardOf) sorted.push_back(l);
  std::sort(sorted.begin(), sorted.end());
  std::vector<Variable> vars;
  vars.reserve(sorted.size());
  for (std::size_t l : sorted) {
    LabelInfo& info = cardOf.at(l);
    info.id = static_cast<VarId>(vars.size());
    vars.emplace_back(std::to_string(l), info.card);
  }
  std::vector<Factor> factors;
  factors.reserve(nf);
  for (RawFactor& r : raw) {
    std::vector<VarId> scope(r.cards.size());
    for (std::size_t i = 0; i < scope.size(); ++i) scope[i] = cardOf.at(labels[r.firstLabel + i]).id;
    factors.emplace_back(std::move(scope), std::move(r.cards), std::move(r.values));
  }
  return FactorGraph(std::move(vars), std::move(factors));
}

}  // namespace

FactorGraph readFg(std::istream& in, const std::string& source, const IoLimits& limits) {
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return readFgTokens(TextTokens(std::move(text), source, limits, true));
}

FactorGraph readFgFile(const std::string& path, const IoLimits& limits) {
  return readFgTokens(TextTokens::fromFile(path, limits, true));
}

void writeFg(std::ostream& out, const FactorGraph& g) {
  const std::size_t n = g.numVariables();
  std::vector<std::size_t> used(n, 0);
  for (const Factor& f : g.factors())
    for (VarId v : f.vars()) ++used[v];
  for (VarId v = 0; v < n; ++v)
    LOCI_REQUIRE(used[v] > 0, "fg: variable '" + g.variable(v).name() + "' is in no factor; .fg cannot represent it");
  bool byName = true;
  std::vector<std::size_t> label(n);
  for (VarId v = 0; v < n && byName; ++v) {
    const std::string& name = g.variable(v).name();
    if (!canonicalLabel(name)) {
      byName = false;
      break;
    }
    label[v] = std::stoull(name);
    if (v > 0 && label[v] <= label[v - 1]) byName = false;
  }
  if (!byName)
    for (VarId v = 0; v < n; ++v) label[v] = v;

  const auto prec = out.precision();
  out.precision(17);
  out << g.numFactors() << "\n\n";
  for (const Factor& f0 : g.factors()) {
    const Factor f = f0.toLinear();
    out << f.arity() << "\n";
    for (std::size_t i = 0; i < f.arity(); ++i) out << (i ? " " : "") << label[f.vars()[i]];
    out << "\n";
    for (std::size_t i = 0; i < f.arity(); ++i) out << (i ? " " : "") << f.cards()[i];
    out << "\n";
    std::size_t nz = 0;
    for (double v : f.values()) nz += v != 0.0;
    out << nz << "\n";
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f[i] != 0.0) out << i << " " << f[i] << "\n";
    out << "\n";
  }
  out.precision(prec);
}

void writeFgFile(const std::string& path, const FactorGraph& g) {
  std::ofstream out(path);
  if (!out) throw InvalidArgument("fg: cannot write '" + path + "'");
  writeFg(out, g);
  if (!out) throw InvalidArgument("fg: writing '" + path + "' failed");
}

}  // namespace loci
