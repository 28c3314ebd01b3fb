// Read time of one random Bayesian network in every model format, as ratios to UAI in
// the same run: n = 500 .. 8000 variables (2-4 states, up to 3 parents each), each
// format written to memory and parsed (best of R runs, CPU time). Also the ratio of
// each size's BIF time to the previous (half) size's: 2.0 is linear.
// Usage: bench_model_formats [--max N] [--runs R].
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <sstream>
#include <string>

#include "bench/best_cpu_seconds.h"
#include "engine/io/bif_format.h"
#include "engine/io/fg_format.h"
#include "engine/io/uai_format.h"
#include "engine/io/xmlbif_format.h"
#include "tests/support/random_models.h"

namespace {

using loci::bench::bestCpuSeconds;

template <class Write> std::string text(Write write) {
  std::ostringstream os;
  write(os);
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t maxN = 8000;
  int runs = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max")) maxN = std::strtoul(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
  }
  std::printf("%6s %10s %10s  %9s %9s %9s  %9s\n", "n", "uai MB", "uai ms", "fg/uai", "bif/uai", "xmlbif/uai",
              "bif n/2");
  double prevBif = 0;
  for (std::size_t n = 500; n <= maxN; n *= 2) {
    loci::testing::RandomModels r(n, {.minCard = 2, .maxCard = 4});
    const loci::FactorGraph g = r.bayesNet(n, 3);
    const std::string uai = text([&](std::ostream& os) { loci::UaiFormat::write(os, g); });
    const std::string fg = text([&](std::ostream& os) { loci::writeFg(os, g); });
    const std::string bif = text([&](std::ostream& os) { loci::BifFormat::write(os, g); });
    const std::string xml = text([&](std::ostream& os) { loci::XmlBifFormat::write(os, g); });
    const double tUai = bestCpuSeconds(runs, [&] { loci::UaiFormat::parse(uai); });
    const double tFg = bestCpuSeconds(runs, [&] {
      std::istringstream in(fg);
      loci::readFg(in, "bench.fg");
    });
    const double tBif = bestCpuSeconds(runs, [&] { loci::BifFormat::parse(bif); });
    const double tXml = bestCpuSeconds(runs, [&] { loci::XmlBifFormat::parse(xml); });
    std::printf("%6zu %10.2f %10.2f  %9.2f %9.2f %9.2f  %9.2f\n", n, static_cast<double>(uai.size()) / 1e6,
                tUai * 1e3, tFg / tUai, tBif / tUai, tXml / tUai, prevBif > 0 ? tBif / prevBif : 0.0);
    prevBif = tBif;
  }
}
