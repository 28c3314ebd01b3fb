// Junction-tree timings on the UAI 2014 instances (../shared/benchmarks/uai2014).
//
// For each instance: the cost of every elimination heuristic (induced width, largest
// clique table, total entries, time to order), then JT sum-product (all marginals,
// factor marginals, log Z) with the Best order, run in a child process so each row gets
// its own peak memory (ru_maxrss). Accuracy against the competition's .MAR/.PR is
// printed too. The baseline measured in the same run is plain variable elimination with
// the generic Factor product and sum-out (log Z only, same order), where its tables fit
// (--baseline-limit). libDAI's JT times come from the benchmark README, i.e. from
// another run on this machine class.
//
//   bench_jt [--dir DIR] [--repeat N] [--baseline-limit ENTRIES] [INSTANCE...]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "engine/exact/elimination_order.h"
#include "engine/base/stopwatch.h"
#include "engine/base/error.h"
#include "engine/graph/evidence.h"
#include "engine/graph/interaction_graph.h"
#include "engine/io/uai_answers.h"
#include "engine/io/uai_format.h"
#include "engine/exact/junction_tree.h"

namespace {

using namespace loci;


// CPU time (user + system) of this process: on a shared machine wall time also counts
// the time other processes hold the cores.
double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Variable elimination with the generic Factor operations: the baseline.
double variableEliminationLogZ(const FactorGraph& g, const std::vector<VarId>& order) {
  std::vector<Factor> pool(g.factors().begin(), g.factors().end());
  std::vector<char> alive(pool.size(), 1);
  double logZ = 0.0;
  for (VarId v : order) {
    Factor prod;
    for (std::size_t i = 0; i < pool.size(); ++i)
      if (alive[i] && pool[i].contains(v)) {
        prod *= pool[i];
        alive[i] = 0;
      }
    Factor m = prod.contains(v) ? prod.sumOut(v) : prod;
    const double mx = m.maxValue();
    if (!(mx > 0.0)) return -std::numeric_limits<double>::infinity();
    for (double& x : m.values()) x /= mx;
    logZ += std::log(mx);
    pool.push_back(std::move(m));
    alive.push_back(1);
  }
  for (std::size_t i = 0; i < pool.size(); ++i)
    if (alive[i]) logZ += std::log(pool[i].total());
  return logZ;
}

struct ChildReport {
  double seconds = 0, cpu = 0, logZ = 0;
  double marError = -1, prError = -1;
  char method[32] = {0};
  bool ok = false;
  char error[200] = {0};
};

// Runs f in a child process; returns its report and peak RSS in MB.
template <class F>
ChildReport inChild(F f, double& peakMb) {
  int fds[2];
  if (pipe(fds) != 0) throw Error("pipe failed");
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    ChildReport r;
    try {
      r = f();
      r.ok = true;
    } catch (const std::exception& e) {
      std::snprintf(r.error, sizeof r.error, "%s", e.what());
    }
    const ssize_t w = write(fds[1], &r, sizeof r);
    _exit(w == static_cast<ssize_t>(sizeof r) ? 0 : 1);
  }
  close(fds[1]);
  ChildReport r;
  const ssize_t got = read(fds[0], &r, sizeof r);
  close(fds[0]);
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  peakMb = static_cast<double>(ru.ru_maxrss) / 1024.0;
  if (got != static_cast<ssize_t>(sizeof r)) {
    r = ChildReport{};
    std::snprintf(r.error, sizeof r.error, "child process failed (status %d)", status);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = std::string(LOCI_SHARED_DIR) + "/benchmarks/uai2014";
  int repeat = 1;
  double baselineLimit = 1e8;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dir" && i + 1 < argc) dir = argv[++i];
    else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--baseline-limit" && i + 1 < argc) baselineLimit = std::atof(argv[++i]);
    else if (a == "--help" || a == "-h") {
      std::cout << "usage: bench_jt [--dir DIR] [--repeat N] [--baseline-limit ENTRIES] [INSTANCE...]\n";
      return 0;
    } else names.push_back(a);
  }
  if (!std::filesystem::is_directory(dir)) {
    std::cout << "bench_jt: " << dir << " not found; nothing to do\n";
    return 0;
  }
  if (names.empty())
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".uai") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  const std::map<std::string, double> libdai{
      {"Grids_11", 4.9}, {"Segmentation_11", 0.43}, {"DBN_11", 13.0}, {"CSP_11", 89.0}};

  std::cout << "Elimination orders (cost of each heuristic; time to compute the order)\n";
  std::cout << std::left << std::setw(20) << "instance" << std::setw(12) << "heuristic" << std::right
            << std::setw(7) << "width" << std::setw(14) << "largest" << std::setw(14) << "total" << std::setw(11)
            << "time [s]" << "\n";
  struct Row {
    std::string name, method, error;
    std::size_t width = 0;
    double largest = 0, jt = 0, jtCpu = 0, peak = 0, ve = -1, veCpu = -1, marErr = -1, prErr = -1;
  };
  std::vector<Row> rows;
  for (const std::string& name : names) {
    const std::string path = dir + "/" + name + ".uai";
    UaiModel model = UaiFormat::read(path);
    Evidence ev;
    if (std::filesystem::exists(path + ".evid")) ev = UaiFormat::readEvidence(path + ".evid", model.graph);
    const FactorGraph gc = ev.empty() ? model.graph : condition(model.graph, ev);
    const InteractionGraph ig(gc);
    for (Ordering o : {Ordering::Amd, Ordering::Camd, Ordering::MinFill, Ordering::MinWeight, Ordering::MinDegree}) {
      EliminationOrderParams p;
      p.method = o;
      const Stopwatch t0;
      const EliminationOrder eo = EliminationOrder::compute(ig, gc.cards(), p);
      const double t = t0.seconds();
      std::cout << std::left << std::setw(20) << name << std::setw(12) << toString(o) << std::right << std::setw(7)
                << eo.cost().width << std::setw(14) << std::setprecision(4) << eo.cost().maxCliqueEntries
                << std::setw(14) << eo.cost().totalEntries << std::setw(11) << std::setprecision(3) << t << "\n";
    }
    Row row;
    row.name = name;
    const EliminationOrder best = JunctionTree().plan(model.graph, ev);
    row.method = toString(best.method());
    row.width = best.cost().width;
    row.largest = best.cost().maxCliqueEntries;
    double peak = 0;
    const ChildReport rep = inChild(
        [&]() {
          ChildReport r;
          double bestT = 1e300, bestCpu = 1e300;
          InferenceResult res;
          for (int k = 0; k < repeat; ++k) {
            const Stopwatch t0;
            const double c0 = cpuNow();
            res = JunctionTree().run(model.graph, ev);
            bestCpu = std::min(bestCpu, cpuNow() - c0);
            bestT = std::min(bestT, t0.seconds());
          }
          r.seconds = bestT;
          r.cpu = bestCpu;
          r.logZ = *res.logZ;
          if (std::filesystem::exists(path + ".MAR"))
            r.marError = maxMarginalDiff(res.marginals, UaiAnswers::readMar(path + ".MAR"));
          if (std::filesystem::exists(path + ".PR"))
            r.prError = std::abs(*res.logZ / std::log(10.0) - UaiAnswers::readPrLog10(path + ".PR"));
          return r;
        },
        peak);
    row.peak = peak;
    if (!rep.ok) {
      row.error = rep.error;
    } else {
      row.jt = rep.seconds;
      row.jtCpu = rep.cpu;
      row.marErr = rep.marError;
      row.prErr = rep.prError;
    }
    if (row.error.empty() && best.cost().maxCliqueEntries <= baselineLimit) {
      double dummy = 0;
      const ChildReport b = inChild(
          [&]() {
            ChildReport r;
            const Stopwatch t0;
            const double c0 = cpuNow();
            r.logZ = variableEliminationLogZ(gc, best.order());
            r.cpu = cpuNow() - c0;
            r.seconds = t0.seconds();
            return r;
          },
          dummy);
      if (b.ok) {
        row.ve = b.seconds;
        row.veCpu = b.cpu;
      }
    }
    rows.push_back(row);
  }

  std::cout << "\nJunction tree, Best order, single thread (sum-product: all marginals, factor marginals, log Z;"
               " best of "
            << repeat << " runs)\n";
  std::cout << std::left << std::setw(19) << "instance" << std::setw(11) << "order" << std::right << std::setw(6)
            << "width" << std::setw(10) << "largest" << std::setw(9) << "wall[s]" << std::setw(9) << "cpu[s]"
            << std::setw(9) << "peakMB" << std::setw(9) << "VEcpu[s]" << std::setw(7) << "VE/JT" << std::setw(10)
            << "libDAI[s]" << std::setw(11) << "libDAI/cpu" << std::setw(12) << "libDAI/wall" << std::setw(9)
            << "MARerr" << std::setw(9) << "PRerr" << "\n";
  for (const Row& r : rows) {
    std::cout << std::left << std::setw(19) << r.name << std::setw(11) << r.method << std::right << std::setw(6)
              << r.width << std::setw(10) << std::setprecision(3) << r.largest;
    if (!r.error.empty()) {
      std::cout << "  refused: " << r.error << "\n";
      continue;
    }
    std::cout << std::setw(9) << std::setprecision(3) << r.jt << std::setw(9) << r.jtCpu << std::setw(9)
              << std::setprecision(4) << r.peak;
    if (r.veCpu >= 0) std::cout << std::setw(9) << std::setprecision(3) << r.veCpu << std::setw(7) << r.veCpu / r.jtCpu;
    else std::cout << std::setw(9) << "-" << std::setw(7) << "-";
    auto it = libdai.find(r.name);
    if (it != libdai.end())
      std::cout << std::setw(10) << it->second << std::setw(11) << std::setprecision(3) << it->second / r.jtCpu
                << std::setw(12) << it->second / r.jt;
    else std::cout << std::setw(10) << "-" << std::setw(11) << "-" << std::setw(12) << "-";
    std::cout << std::setw(9) << std::setprecision(2) << r.marErr << std::setw(9) << r.prErr << "\n";
  }
  std::cout << "\nwall = elapsed time, cpu = user+system CPU time of the run (the machine is shared, so wall time"
               " includes waiting for a core).\nVE = variable elimination with the generic Factor product/sum-out on"
               " the same order (log Z only, a smaller task than JT's), measured in this run.\nlibDAI = JTREE/HUGIN/"
               "MINFILL times from benchmarks/README.md (another run, same machine class), divided by ours.\n"
               "MARerr = largest |p - p_ref| against .MAR; PRerr = |log10 Z - .PR| (the .PR files print 6 digits).\n";
  return 0;
}
