#include "engine/base/data_files.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace loci {

namespace fs = std::filesystem;

namespace {

std::string listed(const std::vector<std::string>& places) {
  std::string out;
  for (const auto& p : places) out += "\n  " + p;
  return out;
}

// The file of the program (/proc/self/exe) and of the module holding this function.
std::vector<fs::path> binaries() {
  std::vector<fs::path> out;
  std::error_code ec;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&binaries), &info) != 0 && info.dli_fname && *info.dli_fname) {
    // For the program itself this is argv[0], which may be relative or a bare name.
    const fs::path module = fs::canonical(info.dli_fname, ec);
    if (!ec && fs::is_regular_file(module, ec)) out.push_back(module);
  }
  const fs::path program = fs::canonical("/proc/self/exe", ec);
  if (!ec) out.push_back(program);
  return out;
}

}  // namespace

MissingDataFile::MissingDataFile(std::string file, std::vector<std::string> searched)
    : Error("cannot find the data file '" + file + "'; looked for it at:" + listed(searched) +
            "\n(set " + DataFiles::kDataDirVariable + " to the directory that holds it)"),
      file_(std::move(file)),
      searched_(std::move(searched)) {}

std::vector<std::string> DataFiles::roots() {
  if (const char* dir = std::getenv(kDataDirVariable); dir && *dir)
    return {fs::absolute(dir).lexically_normal().string()};
  std::vector<std::string> out;
  for (const fs::path& binary : binaries()) {
    fs::path prefix = binary.parent_path();
    for (int up = 0; up <= 3 && !prefix.empty(); ++up, prefix = prefix.parent_path()) {
      const std::string root = (prefix / "share" / "loci").string();
      if (std::find(out.begin(), out.end(), root) == out.end()) out.push_back(root);
      if (prefix == prefix.root_path()) break;
    }
  }
  return out;
}

std::string DataFiles::find(const std::string& relative) {
  std::vector<std::string> searched;
  for (const std::string& root : roots()) {
    const fs::path candidate = fs::path(root) / relative;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) {
      const fs::path real = fs::canonical(candidate, ec);  // the build tree's links name their source
      return (ec ? candidate : real).string();
    }
    searched.push_back(candidate.string());
  }
  throw MissingDataFile(relative, std::move(searched));
}

}  // namespace loci
