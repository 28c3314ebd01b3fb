#include "engine/io/reference_marginals.h"

#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "engine/base/error.h"

namespace loci {

const std::vector<double>* ReferenceMarginals::find(const std::string& label) const {
  auto it = index.find(label);
  return it == index.end() ? nullptr : &marginals[it->second];
}

void ReferenceMarginals::print(std::ostream& os) const {
  os << "ReferenceMarginals: " << labels.size() << " variables, time " << seconds << " s, iters " << iterations
     << ", maxdiff " << maxDiff << ", logZ " << logZ << "\n";
}

ReferenceMarginals readReferenceMarginals(std::istream& in, const std::string& source) {
  ReferenceMarginals r;
  std::string line;
  std::size_t lineNo = 0;
  if (!std::getline(in, line)) throw FormatError(source, 1, "empty file, expected '# time ... logZ ...'");
  ++lineNo;
  {
    std::istringstream hs(line);
    std::string hash, k1, k2, k3, k4;
    if (!(hs >> hash >> k1 >> r.seconds >> k2 >> r.iterations >> k3 >> r.maxDiff >> k4 >> r.logZ) || hash != "#" ||
        k1 != "time" || k2 != "iters" || k3 != "maxdiff" || k4 != "logZ")
      throw FormatError(source, lineNo, "expected '# time T iters N maxdiff D logZ L'");
  }
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string label;
    if (!(ls >> label)) continue;  // blank line
    std::vector<double> p;
    std::string tok;
    while (ls >> tok) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(tok, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size() || !std::isfinite(v) || v < 0.0)
        throw FormatError(source, lineNo, "bad probability '" + tok + "'");
      p.push_back(v);
    }
    if (p.empty()) throw FormatError(source, lineNo, "variable '" + label + "' has no probabilities");
    if (r.find(label)) throw FormatError(source, lineNo, "variable '" + label + "' listed twice");
    r.index.emplace(label, r.labels.size());
    r.labels.push_back(label);
    r.marginals.push_back(std::move(p));
  }
  return r;
}

ReferenceMarginals readReferenceMarginalsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open file");
  return readReferenceMarginals(in, path);
}

}  // namespace loci
