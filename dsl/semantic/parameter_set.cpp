#include "dsl/semantic/parameter_set.h"
#include "dsl/semantic/parameter_path.h"

#include <yaml-cpp/yaml.h>

#include "engine/base/error.h"
#include "engine/base/input_file.h"
#include "engine/base/yaml_structure.h"

namespace loci::dsl {

// One layer: a YAML document, or numbers by path ("a/b/0", the parts joined by '/').
struct ParameterSet::Layer {
  std::optional<YAML::Node> yaml;
  std::map<std::string, double> values;
};

std::vector<std::string> splitParameterPath(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : path) {
    if (c == '/' || c == '.') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

namespace {

std::vector<std::string> splitPath(const std::string& path) { return splitParameterPath(path); }

// What a layer holds at a path: a number, something else (a mapping, a list, text), or
// nothing; for nothing, `why` says which key is missing.
struct Found {
  enum class Kind { Number, Other, Missing } kind = Kind::Missing;
  double value = 0;
  std::string why;
};

std::string missing(const std::string& key, const std::string& under) {
  return "no key '" + key + "'" + (under.empty() ? "" : " under '" + under + "'");
}

// Walks `parts` in `root`. Const nodes and reset() only: yaml-cpp's operator[] and
// operator= would modify the tree.
Found findInYaml(const YAML::Node& root, const std::vector<std::string>& parts) {
  YAML::Node cur;
  cur.reset(root);
  std::string at;
  for (const auto& p : parts) {
    const YAML::Node& c = cur;
    YAML::Node next(YAML::NodeType::Undefined);
    if (c.IsMap()) {
      const YAML::Node found = c[p];
      if (found) next.reset(found);
    } else if (c.IsSequence()) {
      bool digits = !p.empty() && p.size() < 9 && p.find_first_not_of("0123456789") == std::string::npos;
      if (digits && std::stoul(p) < c.size()) next.reset(c[std::stoul(p)]);
    }
    if (!next.IsDefined() || next.IsNull()) return {Found::Kind::Missing, 0, missing(p, at)};
    at += (at.empty() ? "" : "/") + p;
    cur.reset(next);
  }
  if (!cur.IsScalar()) return {Found::Kind::Other, 0, ""};
  try {
    return {Found::Kind::Number, cur.as<double>(), ""};
  } catch (const YAML::Exception&) {
    return {Found::Kind::Other, 0, ""};
  }
}

// The same walk over values by path: a path that is a proper prefix of set paths is a
// mapping, as in YAML.
Found findInValues(const std::map<std::string, double>& values, const std::vector<std::string>& parts) {
  std::string at;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string here = at + (at.empty() ? "" : "/") + parts[i];
    const bool exact = values.count(here) > 0;
    const auto below = values.lower_bound(here + "/");
    const bool isPrefix = below != values.end() && below->first.compare(0, here.size() + 1, here + "/") == 0;
    if (i + 1 == parts.size()) {
      if (exact) return {Found::Kind::Number, values.at(here), ""};
      if (isPrefix) return {Found::Kind::Other, 0, ""};
    } else if (isPrefix) {
      at = here;
      continue;
    } else if (exact) {
      return {Found::Kind::Missing, 0, missing(parts[i + 1], here)};  // a number has no keys
    }
    return {Found::Kind::Missing, 0, missing(parts[i], at)};
  }
  return {Found::Kind::Other, 0, ""};  // the empty path: the whole layer
}

Found find(const ParameterSet::Layer& layer, const std::vector<std::string>& parts) {
  return layer.yaml ? findInYaml(*layer.yaml, parts) : findInValues(layer.values, parts);
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "/") + p;
  return out;
}

}  // namespace

ParameterSet ParameterSet::fromFiles(const std::vector<std::string>& files) {
  ParameterSet s;
  for (const auto& f : files) {
    s.layer(fromText(readRegularFile(f, YamlLimits{}.maxFileBytes, "parameter file"), f));
  }
  return s;
}

ParameterSet ParameterSet::fromText(const std::string& yaml, const std::string& name) {
  // A cycle through an alias or a huge expansion is refused here, as the knowledge
  // base refuses it, though a lookup walks only one path.
  if (const auto problem = findYamlStructureProblem(yaml, YamlLimits{}))
    throw loci::FormatError(name, problem->line, (problem->path.empty() ? "(top)" : problem->path) + ": " + problem->message);
  auto layer = std::make_shared<Layer>();
  try {
    layer->yaml = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw loci::FormatError(name, static_cast<std::size_t>(e.mark.line + 1), std::string("invalid YAML: ") + e.msg);
  }
  ParameterSet s;
  s.layers_.push_back(std::move(layer));
  return s;
}

void ParameterSet::set(const std::string& path, double value) {
  const std::string key = joined(splitPath(path));
  LOCI_REQUIRE(!key.empty(), "ParameterSet::set: empty path");
  // Copies share their layers: a shared top layer of values is copied before it changes.
  if (layers_.empty() || layers_.back()->yaml) layers_.push_back(std::make_shared<Layer>());
  else if (layers_.back().use_count() > 1) layers_.back() = std::make_shared<Layer>(*layers_.back());
  layers_.back()->values[key] = value;
}

void ParameterSet::layer(const ParameterSet& over) {
  layers_.insert(layers_.end(), over.layers_.begin(), over.layers_.end());
}

bool ParameterSet::empty() const { return layers_.empty(); }

std::optional<double> ParameterSet::lookup(const std::string& path) const {
  const auto parts = splitPath(path);
  for (std::size_t i = layers_.size(); i-- > 0;) {
    const Found f = find(*layers_[i], parts);
    if (f.kind == Found::Kind::Missing) continue;
    if (f.kind == Found::Kind::Other) return std::nullopt;
    return f.value;
  }
  return std::nullopt;
}

std::string ParameterSet::explainMissing(const std::string& path) const {
  if (empty()) return "no parameter file given";
  const Found f = find(*layers_.back(), splitPath(path));
  if (f.kind == Found::Kind::Missing) return f.why;
  return "the value at '" + path + "' is not a number";
}

}  // namespace loci::dsl
