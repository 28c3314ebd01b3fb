// Errors in knowledge files: name the file, the line and the YAML path of the value,
// e.g. "site.yaml:12: connectivity/hallway/kitchen: potential must be >= 0".
#pragma once

#include <string>

#include "engine/base/error.h"

namespace loci {

class KnowledgeError : public FormatError {
 public:
  KnowledgeError(std::string file, std::size_t line, std::string yamlPath, const std::string& what)
      : FormatError(std::move(file), line, (yamlPath.empty() ? std::string("(top)") : yamlPath) + ": " + what),
        yamlPath_(std::move(yamlPath)) {}
  const std::string& yamlPath() const { return yamlPath_; }

 private:
  std::string yamlPath_;
};

}  // namespace loci
