// Parse time of formulas with long operator chains, n = 1k .. 64k operators: `&` (one
// flat level), `->` (nests n deep; the nesting limit raised to n + 10), and the
// semantic pass after the `->` parse. Prints the time per operator and the ratio of
// each size's time to the previous (half) size's: 2.0 is linear, 4.0 quadratic.
// Positions once came from a scan from the start of the text per node (4,000 `->` took
// 12 s, 32,000 `&` 8.5 s). Usage: bench_parse [--max N] [--runs R] (best of R runs, CPU time).
// A chain of n `->` nests n deep, and every pass recurses over it, so the measurements
// run on a thread with a 4 GiB stack (reserved, touched only as deep as needed).
#include <pthread.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

#include "bench/best_cpu_seconds.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"

namespace {

// CPU time: the main thread only waits while the measuring thread runs.
using loci::bench::bestCpuSeconds;

using loci::dsl::DslLimits;

std::string chain(const char* op, std::size_t n) {
  std::string text = "type T;\nrelation r(T);\nformula f hard: forall x: T. r(x)";
  text.reserve(text.size() + n * (std::strlen(op) + 7));
  for (std::size_t i = 0; i < n; ++i) text += std::string(" ") + op + " r(x)";
  return text + ";\n";
}

struct Options {
  std::size_t maxOps = 64000;
  int runs = 3;
};

void* measure(void* arg) {
  const Options& o = *static_cast<const Options*>(arg);
  const std::size_t maxOps = o.maxOps;
  const int runs = o.runs;
  std::printf("%8s  %12s %8s  %12s %8s  %12s %8s\n", "ops", "& ns/op", "ratio", "-> ns/op", "ratio",
              "->+check ns/op", "ratio");
  double prev[3] = {0, 0, 0};
  for (std::size_t n = 1000; n <= maxOps; n *= 2) {
    DslLimits limits;
    limits.maxNesting = n + 10;
    const std::string conj = chain("&", n), impl = chain("->", n);
    double t[3];
    t[0] = bestCpuSeconds(runs, [&] { loci::dsl::parseModel(conj, "and.loci", limits); });
    t[1] = bestCpuSeconds(runs, [&] { loci::dsl::parseModel(impl, "implies.loci", limits); });
    t[2] = bestCpuSeconds(runs, [&] { loci::dsl::checkModel(loci::dsl::parseModel(impl, "implies.loci", limits), nullptr, limits); });
    std::printf("%8zu", n);
    for (int k = 0; k < 3; ++k) {
      std::printf("  %12.1f ", 1e9 * t[k] / static_cast<double>(n));
      if (prev[k] > 0) std::printf("%8.2f", t[k] / prev[k]); else std::printf("%8s", "-");
      prev[k] = t[k];
    }
    std::printf("\n");
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max")) o.maxOps = std::strtoul(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--runs")) o.runs = std::atoi(argv[i + 1]);
  }
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, std::size_t{4} << 30);
  pthread_t thread;
  if (pthread_create(&thread, &attr, measure, &o) != 0) {
    std::fprintf(stderr, "bench_parse: cannot start the measuring thread\n");
    return 1;
  }
  pthread_join(thread, nullptr);
  return 0;
}
