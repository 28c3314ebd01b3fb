#include "engine/base/input_file.h"

#include <filesystem>
#include <fstream>

namespace loci {

std::string readRegularFile(const std::string& path, std::size_t maxBytes, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw FileError(path, what, "no such file");
  if (fs::is_directory(st)) throw FileError(path, what, "it is a directory, not a regular file");
  if (!fs::is_regular_file(st)) throw FileError(path, what, "it is not a regular file (a device, pipe or socket)");
  const auto tooLarge = [&](const std::string& size) {
    return FileError(path, what, "it has " + size + " bytes, more than the limit of " + std::to_string(maxBytes));
  };
  std::uintmax_t size = fs::file_size(path, ec);
  if (ec) size = 0;
  if (size > maxBytes) throw tooLarge(std::to_string(size));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, what, "it cannot be opened");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  // Read on to the end (the file may have grown), up to one byte past the limit.
  char buf[4096];
  while (in && text.size() <= maxBytes) {
    const std::size_t room = maxBytes - text.size();
    in.read(buf, static_cast<std::streamsize>(room >= sizeof buf ? sizeof buf : room + 1));
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > maxBytes) throw tooLarge("more than " + std::to_string(maxBytes));
  if (in.bad()) throw FileError(path, what, "reading it failed");
  return text;
}

}  // namespace loci
