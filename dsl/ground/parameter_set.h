// Numbers a model takes by reference, `param("path/to/value")`, from YAML documents (a
// knowledge base or a parameter file). A path is a sequence of map keys or sequence
// indices separated by '/' (or '.'). Later files override earlier ones (layering).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loci::dsl {

class ParameterSet {
 public:
  ParameterSet() = default;
  // Loads YAML files in order; throws loci::FormatError naming the file on bad YAML.
  static ParameterSet fromFiles(const std::vector<std::string>& files);
  static ParameterSet fromText(const std::string& yaml, const std::string& name = "<yaml>");

  // The number at `path`, or nullopt when the path is missing or not a number.
  std::optional<double> lookup(const std::string& path) const;
  // Why a lookup failed, for messages ("no key 'x' at 'a/b'", ...).
  std::string explainMissing(const std::string& path) const;
  bool empty() const;

 private:
  struct Docs;  // parsed YAML roots, last one wins (yaml-cpp stays out of this header)
  std::shared_ptr<Docs> docs_;
};

}  // namespace loci::dsl
