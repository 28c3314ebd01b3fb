// Numbers a model takes by reference, `param("path/to/value")`: from YAML documents (a
// parameter file) and from values set in code (those a program derives, e.g. from the
// knowledge base). A path is a sequence of map keys or sequence indices separated by
// '/' (or '.'). Later layers override earlier ones.
#pragma once

#include <map>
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

  // Sets the number at `path`, over everything given before it (the values set one
  // after another form one layer).
  void set(const std::string& path, double value);
  // Puts the layers of `over` on top of this set's.
  void layer(const ParameterSet& over);

  // The number at `path`, or nullopt when the path is missing or not a number.
  std::optional<double> lookup(const std::string& path) const;
  // Why a lookup failed, for messages ("no key 'x' under 'a/b'", ...).
  std::string explainMissing(const std::string& path) const;
  bool empty() const;

  struct Layer;  // a parsed YAML root or numbers by path (yaml-cpp stays out of this header)

 private:
  std::vector<std::shared_ptr<Layer>> layers_;  // shared by copies; bottom first
};

}  // namespace loci::dsl
