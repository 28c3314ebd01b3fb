#include "viz/graphviz_renderer.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

extern char** environ;

namespace loci::viz {

std::string GraphvizRenderer::find(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path || program.empty() || program.find('/') != std::string::npos) return "";
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

RenderStatus GraphvizRenderer::renderPng(const std::string& dotPath, const std::string& pngPath,
                                         const GraphvizParams& p) {
  const std::string exe = find(p.program);
  if (exe.empty()) return RenderStatus::NotInstalled;
  std::vector<std::string> args = {exe, "-Tpng"};
  if (p.usePositions) args.push_back("-n");
  args.insert(args.end(), {"-o", pngPath, dotPath});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return RenderStatus::Failed;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return RenderStatus::Failed;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? RenderStatus::Rendered : RenderStatus::Failed;
}

}  // namespace loci::viz
