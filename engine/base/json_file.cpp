#include "engine/base/json_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "engine/base/error.h"

namespace loci {

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw FormatError(path, 0, "cannot open " + what);
  std::stringstream buf;
  buf << in.rdbuf();
  return parseJsonText(buf.str(), path, what);
}

nlohmann::json parseJsonText(const std::string& text, const std::string& name, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t upto = std::min<std::size_t>(e.byte, text.size());
    const auto line = 1 + static_cast<std::size_t>(
                              std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
    throw FormatError(name, line, what + " is not valid JSON: " + e.what());
  }
}

}  // namespace loci
