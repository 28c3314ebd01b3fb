// The check of every input file named on the command line: it must be a readable
// regular file, else the command stops before any work with a usage error (exit 2,
// docs/cli.md). Files named inside other files (includes, a map's scenes) are data:
// their failures stay model or data errors (exit 1).
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace loci::cli {

class ReadableFile : public CLI::Validator {
 public:
  ReadableFile() : CLI::Validator("FILE") {
    func_ = [](std::string& path) { return problem(path); };
  }

  // "" when `path` names a readable regular file, else why not.
  static std::string problem(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) return "no such file: '" + path + "'";
    if (fs::is_directory(st)) return "'" + path + "' is a directory, not a file";
    if (!fs::is_regular_file(st)) return "'" + path + "' is not a regular file";
    if (!std::ifstream(path)) return "'" + path + "' cannot be read";
    return "";
  }
};

// The one instance the commands pass to ->check().
inline const ReadableFile kReadableFile;

}  // namespace loci::cli
