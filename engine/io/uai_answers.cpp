#include "engine/io/uai_answers.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include "engine/base/error.h"
#include "engine/io/text_tokens.h"

namespace loci {

namespace {

constexpr std::size_t kMax = std::size_t{1} << 40;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void header(TextTokens& t, const std::string& expected) {
  const std::size_t line = t.line();
  const std::string w(t.word(expected.c_str()));
  if (w != expected) throw FormatError(t.name(), line, "expected '" + expected + "', found '" + w + "'");
}

void noTrailing(TextTokens& t) {
  if (t.atEnd()) return;
  const std::size_t line = t.line();
  throw FormatError(t.name(), line, "unexpected text after the answer: '" + std::string(t.word("")) + "'");
}

}  // namespace

void UaiAnswers::writeMar(std::ostream& os, const std::vector<std::vector<double>>& marginals) {
  const auto prec = os.precision();
  os << "MAR\n" << marginals.size();
  os << std::setprecision(17);
  for (const auto& m : marginals) {
    os << " " << m.size();
    for (double p : m) os << " " << p;
  }
  os << "\n";
  os.precision(prec);
}

void UaiAnswers::writePr(std::ostream& os, double logZ) {
  const auto prec = os.precision();
  os << "PR\n" << std::setprecision(17) << logZ / std::log(10.0) << "\n";
  os.precision(prec);
}

void UaiAnswers::writeMap(std::ostream& os, const std::vector<std::size_t>& assignment) {
  os << "MAP\n" << assignment.size();
  for (std::size_t s : assignment) os << " " << s;
  os << "\n";
}

std::vector<std::vector<double>> UaiAnswers::readMar(const std::string& path) { return parseMar(slurp(path), path); }
double UaiAnswers::readPrLog10(const std::string& path) { return parsePrLog10(slurp(path), path); }
std::vector<std::size_t> UaiAnswers::readMap(const std::string& path) { return parseMap(slurp(path), path); }

std::vector<std::vector<double>> UaiAnswers::parseMar(const std::string& text, const std::string& name) {
  TextTokens t(text, name);
  header(t, "MAR");
  const std::size_t n = t.count("the number of variables", kMax);
  t.needTokens(n, 2, "the number of variables");
  std::vector<std::vector<double>> out(n);
  for (auto& m : out) {
    const std::size_t line = t.line();
    const std::size_t card = t.count("a cardinality", kMax);
    if (card == 0) throw FormatError(name, line, "a variable has cardinality 0");
    t.needTokens(card, 1, "a cardinality");
    m.resize(card);
    for (double& p : m) {
      const std::size_t pl = t.line();
      p = t.real("a probability");
      if (p < 0 || p > 1 + 1e-6) throw FormatError(name, pl, "probability out of [0, 1]");
    }
  }
  noTrailing(t);
  return out;
}

double UaiAnswers::parsePrLog10(const std::string& text, const std::string& name) {
  TextTokens t(text, name);
  header(t, "PR");
  // log10 Z is -inf for Z = 0; strtod reads "-inf" as well as numbers.
  const std::size_t line = t.line();
  const std::string w(t.word("log10 Z"));
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  if (end != w.c_str() + w.size() || std::isnan(v) || v == std::numeric_limits<double>::infinity())
    throw FormatError(name, line, "expected log10 Z (a number), found '" + w + "'");
  noTrailing(t);
  return v;
}

std::vector<std::size_t> UaiAnswers::parseMap(const std::string& text, const std::string& name) {
  TextTokens t(text, name);
  header(t, "MAP");
  const std::size_t n = t.count("the number of variables", kMax);
  t.needTokens(n, 1, "the number of variables");
  std::vector<std::size_t> out(n);
  for (auto& s : out) s = t.count("a state", kMax);
  noTrailing(t);
  return out;
}

}  // namespace loci
