// Runs a shell command for CLI tests: its exit code and what it printed.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>

namespace loci::testing {

struct CommandResult {
  int exitCode = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// `command` runs under /bin/sh; stderr is captured through a temporary file.
inline CommandResult runCommand(const std::string& command) {
  CommandResult r;
  char errPath[] = "/tmp/loci-test-stderr-XXXXXX";
  const int fd = mkstemp(errPath);
  if (fd >= 0) close(fd);
  FILE* p = popen((command + " 2>" + errPath).c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* e = fopen(errPath, "r")) {
    while ((n = fread(buf.data(), 1, buf.size(), e)) > 0) r.err.append(buf.data(), n);
    fclose(e);
  }
  std::remove(errPath);
  return r;
}

inline std::string cli() { return LOCI_CLI; }

// A run of the loci CLI with `args`: its exit status and, together, what it printed on
// stdout and stderr (the CLI tests look for messages in either).
struct CliRun {
  int status = -1;
  std::string out;
};

inline CliRun runCli(const std::string& args) {
  const CommandResult r = runCommand(cli() + " " + args);
  return {r.exitCode, r.out + r.err};
}

}  // namespace loci::testing
