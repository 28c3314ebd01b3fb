// Reference marginals written by libDAI runs (the `.libdai-*.marginals` files of the
// shared benchmarks):
//   # time T iters N maxdiff D logZ L
//   label p0 p1 ...        one line per variable
// Used by tests and benchmarks to compare against libDAI. Errors throw FormatError.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace loci {

struct ReferenceMarginals {
  double seconds = 0.0;
  std::size_t iterations = 0;
  double maxDiff = 0.0;
  double logZ = 0.0;
  std::vector<std::string> labels;             // in file order
  std::vector<std::vector<double>> marginals;  // marginals[i] belongs to labels[i]
  std::unordered_map<std::string, std::size_t> index;  // label -> position

  // Marginal of the variable with this label, if listed.
  const std::vector<double>* find(const std::string& label) const;
  void print(std::ostream& os) const;
};

ReferenceMarginals readReferenceMarginals(std::istream& in, const std::string& source);
ReferenceMarginals readReferenceMarginalsFile(const std::string& path);

}  // namespace loci
