// The UAI competition's answer files:
//   MAR:  "MAR", then n, then for each variable its cardinality and probabilities;
//   PR:   "PR", then log10 Z (loci keeps natural logs; converted here);
//   MAP:  "MAP", then n, then each variable's state.
// Readers throw FormatError naming file:line.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace loci {

class UaiAnswers {
 public:
  static void writeMar(std::ostream& os, const std::vector<std::vector<double>>& marginals);
  static void writePr(std::ostream& os, double logZ);  // natural log in, log10 out
  static void writeMap(std::ostream& os, const std::vector<std::size_t>& assignment);

  static std::vector<std::vector<double>> readMar(const std::string& path);
  static std::vector<std::vector<double>> parseMar(const std::string& text, const std::string& name = "<MAR>");
  // log10 Z as written in the file.
  static double readPrLog10(const std::string& path);
  static double parsePrLog10(const std::string& text, const std::string& name = "<PR>");
  static std::vector<std::size_t> readMap(const std::string& path);
  static std::vector<std::size_t> parseMap(const std::string& text, const std::string& name = "<MAP>");
};

}  // namespace loci
