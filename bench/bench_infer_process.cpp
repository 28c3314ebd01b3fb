// Whole-process `loci infer FILE --method bp --json > /dev/null` on the shared Ising
// grids, start-up, reading and writing included, against libDAI's whole process.
//
//   LIBDAI_TESTDAI=/path/to/testdai build/bench/bench_infer_process [--runs N] [--all-schedules] [--no-grid300]
//       [--baseline /path/to/another/loci]
//
// With LIBDAI_TESTDAI, libDAI's tests/testdai runs BP (tol 1e-9, maxiter 10000, the
// loci defaults) in the same command: the SEQFIX schedule (its fastest on these grids),
// or PARALL, SEQFIX, SEQRND and SEQMAX with --all-schedules, and the ratio is against
// its fastest. Without it, against the times stored in ../shared/benchmarks/README.md
// (grid100 SEQFIX 1.12 s, grid300 SEQFIX 15.6 s; another run on this machine class, so
// only indicative). loci's figures are the medians of N runs (default 3), each
// baseline run once; with --baseline another loci binary (e.g. main's) runs alternately
// with this one, and its ratio to this one is printed too. Each process is timed by wall
// clock and by CPU (user + system, from wait4): on a machine shared with other work the
// wall time grows with the load, the CPU time far less, so both are printed with the
// load average. The target: grid300 at least 30x faster than libDAI, under 0.6 s.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <string>
#include <vector>

#include "engine/base/stopwatch.h"

namespace {

struct Times {
  double wall = -1, cpu = -1;  // seconds; -1: the process failed
};

// Runs argv with stdout and stderr to /dev/null.
Times runProcess(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const loci::Stopwatch t;
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage use{};
  if (pid < 0 || wait4(pid, &status, 0, &use) < 0) return {};
  const double wall = t.seconds();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  auto sec = [](const timeval& v) { return static_cast<double>(v.tv_sec) + 1e-6 * static_cast<double>(v.tv_usec); };
  return {wall, sec(use.ru_utime) + sec(use.ru_stime)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median wall and CPU times of `runs` runs of `loci infer path --method bp --json`, one
// run of each binary in turn; empty when a run failed.
std::vector<Times> timeLoci(const std::vector<std::string>& binaries, const std::string& path, int runs) {
  std::vector<std::vector<double>> wall(binaries.size()), cpu(binaries.size());
  for (int r = 0; r < runs; ++r)
    for (std::size_t b = 0; b < binaries.size(); ++b) {
      const Times t = runProcess({binaries[b], "infer", path, "--method", "bp", "--json"});
      if (t.wall < 0) return {};
      wall[b].push_back(t.wall);
      cpu[b].push_back(t.cpu);
    }
  std::vector<Times> out;
  for (std::size_t b = 0; b < binaries.size(); ++b) out.push_back({median(wall[b]), median(cpu[b])});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  bool all = false, grid300 = true;
  std::string baseline;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--all-schedules")) all = true;
    else if (!std::strcmp(argv[i], "--no-grid300")) grid300 = false;
    else if (!std::strcmp(argv[i], "--baseline") && i + 1 < argc) baseline = argv[++i];
    else {
      std::printf("usage: %s [--runs N] [--all-schedules] [--no-grid300] [--baseline LOCI]\n", argv[0]);
      return std::strcmp(argv[i], "--help") ? 1 : 0;
    }
  }
  const char* testdai = std::getenv("LIBDAI_TESTDAI");
  const std::string dir = std::string(LOCI_SHARED_DIR) + "/benchmarks/grids/";
  struct Grid {
    std::string name;
    double stored;  // libDAI SEQFIX, README
  };
  std::vector<Grid> grids{{"grid100_w05", 1.12}};
  if (grid300) grids.push_back({"grid300_w05", 15.6});
  std::vector<std::string> schedules{"SEQFIX"};
  if (all) schedules = {"PARALL", "SEQFIX", "SEQRND", "SEQMAX"};
  std::vector<std::string> binaries{LOCI_CLI};
  if (!baseline.empty()) binaries.push_back(baseline);

  std::printf("%-12s %9s %9s %11s %11s %8s %8s %8s  %s\n", "grid", "loci wall", "loci cpu", "libDAI wall",
              "libDAI cpu", "schedule", "x wall", "x cpu", "libDAI from");
  for (const Grid& gr : grids) {
    const std::string path = dir + gr.name + ".fg";
    if (!std::filesystem::exists(path)) {
      std::printf("%s is absent: skipped\n", path.c_str());
      continue;
    }
    const std::vector<Times> loci = timeLoci(binaries, path, runs);
    if (loci.empty()) {
      std::printf("%s: loci infer failed\n", gr.name.c_str());
      return 1;
    }
    Times best{gr.stored, gr.stored};  // the stored figure is a wall time on a quiet machine
    std::string bestSchedule = "SEQFIX", source = "stored (README)";
    if (testdai) {
      best = {};
      for (const auto& sch : schedules) {
        const Times t = runProcess({testdai, "--filename", path, "--methods",
                                    "BP[inference=SUMPROD,updates=" + sch +
                                        ",logdomain=0,tol=1e-9,maxiter=10000,damping=0.0]"});
        if (t.wall < 0) {
          std::printf("%s: %s failed (schedule %s)\n", gr.name.c_str(), testdai, sch.c_str());
          return 1;
        }
        if (best.wall < 0 || t.wall < best.wall) {
          best = t;
          bestSchedule = sch;
        }
      }
      source = "testdai, this command";
    }
    std::printf("%-12s %9.3f %9.3f %11.3f %11.3f %8s %7.1fx %7.1fx  %s\n", gr.name.c_str(), loci[0].wall, loci[0].cpu,
                best.wall, best.cpu, bestSchedule.c_str(), best.wall / loci[0].wall, best.cpu / loci[0].cpu,
                source.c_str());
    if (loci.size() > 1)
      std::printf("%-12s baseline loci: wall %.3f s, cpu %.3f s; this one is %.2fx (wall), %.2fx (cpu) faster\n", "",
                  loci[1].wall, loci[1].cpu, loci[1].wall / loci[0].wall, loci[1].cpu / loci[0].cpu);
  }
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) std::printf("load average %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  std::printf("target: grid300_w05 at least 30x faster than libDAI's fastest schedule, under 0.6 s\n");
  return 0;
}
