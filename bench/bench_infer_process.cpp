// Whole-process `loci infer FILE --method bp --json > /dev/null` on the shared Ising
// grids, start-up, reading and writing included, against libDAI's whole process.
//
//   LIBDAI_TESTDAI=/path/to/testdai build/bench/bench_infer_process [--runs N] [--all-schedules] [--no-grid300]
//
// With LIBDAI_TESTDAI, libDAI's tests/testdai runs BP (tol 1e-9, maxiter 10000, the
// loci defaults) in the same command: the SEQFIX schedule (its fastest on these grids),
// or PARALL, SEQFIX, SEQRND and SEQMAX with --all-schedules, and the ratio is against
// its fastest. Without it, against the times stored in ../shared/benchmarks/README.md
// (grid100 SEQFIX 1.12 s, grid300 SEQFIX 15.6 s; another run on this machine class, so
// only indicative). loci's figure is the median wall time of N runs (default 3), each
// baseline run once. The target: grid300 at least 30x faster than libDAI, under 0.6 s.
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

// Runs argv with stdout and stderr to /dev/null; returns wall seconds, or -1 on failure.
double runProcess(const std::vector<std::string>& args) {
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
  if (pid < 0 || waitpid(pid, &status, 0) < 0) return -1;
  const double s = t.seconds();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? s : -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  bool all = false, grid300 = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--all-schedules")) all = true;
    else if (!std::strcmp(argv[i], "--no-grid300")) grid300 = false;
    else {
      std::printf("usage: %s [--runs N] [--all-schedules] [--no-grid300]\n", argv[0]);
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

  std::printf("%-12s %10s %14s %10s %8s  %s\n", "grid", "loci (s)", "libDAI (s)", "schedule", "ratio", "baseline");
  for (const Grid& gr : grids) {
    const std::string path = dir + gr.name + ".fg";
    if (!std::filesystem::exists(path)) {
      std::printf("%s is absent: skipped\n", path.c_str());
      continue;
    }
    std::vector<double> times;
    for (int r = 0; r < runs; ++r) {
      const double s = runProcess({"/bin/sh", "-c", std::string(LOCI_CLI) + " infer " + path + " --method bp --json > /dev/null"});
      if (s < 0) {
        std::printf("%s: loci infer failed\n", gr.name.c_str());
        return 1;
      }
      times.push_back(s);
    }
    const double loci = median(times);
    double best = gr.stored;
    std::string bestSchedule = "SEQFIX", source = "stored (README)";
    if (testdai) {
      best = -1;
      for (const auto& sch : schedules) {
        const double s = runProcess({testdai, "--filename", path, "--methods",
                                     "BP[inference=SUMPROD,updates=" + sch +
                                         ",logdomain=0,tol=1e-9,maxiter=10000,damping=0.0]"});
        if (s < 0) {
          std::printf("%s: %s failed (schedule %s)\n", gr.name.c_str(), testdai, sch.c_str());
          return 1;
        }
        if (best < 0 || s < best) {
          best = s;
          bestSchedule = sch;
        }
      }
      source = "testdai, this command";
    }
    std::printf("%-12s %10.3f %14.3f %10s %7.1fx  %s\n", gr.name.c_str(), loci, best, bestSchedule.c_str(), best / loci,
                source.c_str());
  }
  std::printf("target: grid300_w05 at least 30x faster than libDAI's fastest schedule, under 0.6 s\n");
  return 0;
}
