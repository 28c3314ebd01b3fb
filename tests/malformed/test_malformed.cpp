// The malformed-input corpus: every case of every tests/malformed/*/cases.json runs the
// CLI in a child process under a 4 GB memory limit and a 20 s deadline, and must exit
// with its code (1) and print its expected position or path. A reader adds its cases in
// a folder of its own; this runner needs no change (tests/malformed/README.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/temp_dir.h"

namespace loci::testing {
namespace {

namespace fs = std::filesystem;

constexpr rlim_t kAddressSpace = rlim_t{4} << 30;
constexpr auto kDeadline = std::chrono::seconds(20);

// An ASan process reserves terabytes of address space for its shadow memory, so it
// cannot start under RLIMIT_AS (nor RLIMIT_DATA, which counts the same mappings). A
// sanitized build (LOCI_SANITIZED, set by the sanitizer configuration in CMake) bounds
// the child by ASan's own limits instead: one allocation past 4 GB is a report at once,
// and a resident size past 4 GB (shadow and quarantine included) is one within a
// fraction of a second. Either ends the child with a sanitizer report: the case fails.
#ifdef LOCI_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
constexpr const char* kAsanMemoryLimits = "hard_rss_limit_mb=4096:max_allocation_size_mb=4096:allocator_may_return_null=0";

struct Outcome {
  int exitCode = -1;       // -1: killed by a signal, or past the deadline
  bool timedOut = false;
  std::string err;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The child's environment: this process's, with ASan's memory limits added to any
// ASAN_OPTIONS in a sanitized build. Built before fork: the child may only exec.
std::vector<std::string> childEnvironment() {
  std::vector<std::string> env;
  std::string asan;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (entry.rfind("ASAN_OPTIONS=", 0) == 0)
      asan = entry.substr(std::string("ASAN_OPTIONS=").size());
    else
      env.push_back(entry);
  }
  if (kSanitized) asan += (asan.empty() ? "" : ":") + std::string(kAsanMemoryLimits);
  if (!asan.empty()) env.push_back("ASAN_OPTIONS=" + asan);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Runs the CLI with `args`, its stderr into `errPath`, within the limits.
Outcome runLimited(const std::vector<std::string>& args, const fs::path& errPath) {
  std::vector<std::string> argStrings{LOCI_CLI};
  argStrings.insert(argStrings.end(), args.begin(), args.end());
  std::vector<std::string> envStrings = childEnvironment();
  std::vector<char*> argv = pointers(argStrings);
  std::vector<char*> envp = pointers(envStrings);
  const pid_t pid = fork();
  if (pid == 0) {
    if (!kSanitized) {
      const rlimit as{kAddressSpace, kAddressSpace};
      setrlimit(RLIMIT_AS, &as);
    }
    const int out = open("/dev/null", O_WRONLY);
    const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - start > kDeadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      o.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  o.exitCode = !o.timedOut && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.err = readAll(errPath);
  return o;
}

// A case's input: a file of the corpus, or one generated as prefix + repeat * count +
// suffix (for inputs too large to keep in the tree).
fs::path input(const nlohmann::json& c, const fs::path& dir, const TempDir& scratch) {
  if (c.contains("file")) return dir / c.at("file").get<std::string>();
  if (!c.contains("generate")) return {};
  const auto& g = c.at("generate");
  std::string text = g.value("prefix", "");
  const std::string unit = g.at("repeat").get<std::string>();
  for (std::size_t i = 0, n = g.at("count").get<std::size_t>(); i < n; ++i) text += unit;
  text += g.value("suffix", "");
  return scratch.write(g.at("name").get<std::string>(), text);
}

// {file}: the case's input; {dir}: its reader's folder of the corpus.
std::string expand(std::string s, const fs::path& file, const fs::path& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{file}", file.string()}, {"{dir}", dir.string()}})
    for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  return s;
}

struct Case {
  std::string name;  // READER_NAME: the folder and the case's name
  fs::path dir;      // the reader's folder
  nlohmann::json spec;
};

std::vector<Case> allCases() {
  std::vector<Case> out;
  const fs::path root = fs::path(LOCI_SOURCE_DIR) / "tests/malformed";
  for (const auto& reader : fs::directory_iterator(root)) {
    const fs::path manifest = reader.path() / "cases.json";
    if (!reader.is_directory() || !fs::exists(manifest)) continue;
    for (const auto& c : nlohmann::json::parse(readAll(manifest)))
      out.push_back({reader.path().filename().string() + "_" + c.at("name").get<std::string>(), reader.path(), c});
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.name < b.name; });
  return out;
}

class Malformed : public ::testing::TestWithParam<Case> {};

TEST_P(Malformed, EndsInTimeWithItsExitCodeAndPosition) {
  const Case& c = GetParam();
  const TempDir scratch("loci-malformed-" + c.name);
  const fs::path file = input(c.spec, c.dir, scratch);
  std::vector<std::string> args;
  for (const auto& a : c.spec.at("args")) args.push_back(expand(a.get<std::string>(), file, c.dir));
  const Outcome o = runLimited(args, scratch.path() / "stderr");
  EXPECT_FALSE(o.timedOut) << "still running after 20 s";
  EXPECT_EQ(o.exitCode, c.spec.value("exit", 1)) << o.err;
  // "expect": one text, or a list of texts, each of which the message holds.
  const nlohmann::json& e = c.spec.at("expect");
  for (const auto& part : e.is_array() ? e : nlohmann::json::array({e})) {
    const std::string expect = expand(part.get<std::string>(), file, c.dir);
    EXPECT_NE(o.err.find(expect), std::string::npos) << "expected '" << expect << "' in: " << o.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

TEST(MalformedCorpus, HasTheCasesOfTheModelLanguageAndTheKnowledgeBase) {
  std::size_t model = 0, kb = 0;
  for (const auto& c : allCases()) {
    model += c.dir.filename() == "model";
    kb += c.dir.filename() == "kb";
  }
  EXPECT_GE(model + kb, 40u);
  EXPECT_GE(kb, 10u);
}

// The bar: at least 100 cases, and every JSON reader among them (the json/
// folder names each case after its reader).
TEST(MalformedCorpus, HasAHundredCasesAcrossTheReaders) {
  const std::vector<Case> cases = allCases();
  EXPECT_GE(cases.size(), 100u);
  for (const std::string reader : {"json_perception_", "json_instances_", "json_map_instances_", "json_search_"})
    EXPECT_GE(std::count_if(cases.begin(), cases.end(), [&](const Case& c) { return c.name.rfind(reader, 0) == 0; }), 4)
        << reader;
}

}  // namespace
}  // namespace loci::testing
