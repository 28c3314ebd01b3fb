#include "dsl/parser/diagnostic.h"

#include <ostream>
#include <sstream>

namespace loci::dsl {

void SourcePos::print(std::ostream& os) const { os << str(); }

std::string formatDiagnostic(const SourcePos& pos, const std::string& message, const std::string& source) {
  std::ostringstream os;
  os << pos.str() << ": error: " << message;
  if (pos.line == 0 || source.empty()) return os.str();
  // Find the offending line.
  std::size_t begin = 0;
  for (std::size_t l = 1; l < pos.line && begin != std::string::npos; ++l) {
    begin = source.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos || begin > source.size()) return os.str();
  std::size_t end = source.find('\n', begin);
  if (end == std::string::npos) end = source.size();
  std::string line = source.substr(begin, end - begin);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  os << "\n  " << line << "\n  ";
  // Tabs keep their width under the caret.
  for (std::size_t i = 0; i + 1 < pos.column && i < line.size(); ++i) os << (line[i] == '\t' ? '\t' : ' ');
  os << '^';
  return os.str();
}

}  // namespace loci::dsl
