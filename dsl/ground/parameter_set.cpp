#include "dsl/ground/parameter_set.h"

#include <yaml-cpp/yaml.h>

#include "engine/base/error.h"
#include "engine/base/input_file.h"
#include "engine/base/yaml_structure.h"

namespace loci::dsl {

struct ParameterSet::Docs {
  std::vector<YAML::Node> roots;
};

namespace {

std::vector<std::string> splitPath(const std::string& path) {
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

// Walks `path` in `root`; on failure returns an undefined node and sets `why`. Const
// nodes and reset() only: yaml-cpp's operator[] and operator= would modify the tree.
YAML::Node walk(const YAML::Node& root, const std::vector<std::string>& parts, std::string& why) {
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
    if (!next.IsDefined() || next.IsNull()) {
      why = "no key '" + p + "'" + (at.empty() ? "" : " under '" + at + "'");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    at += (at.empty() ? "" : "/") + p;
    cur.reset(next);
  }
  return cur;
}

}  // namespace

ParameterSet ParameterSet::fromFiles(const std::vector<std::string>& files) {
  ParameterSet s;
  s.docs_ = std::make_shared<Docs>();
  for (const auto& f : files) {
    auto one = fromText(readRegularFile(f, YamlLimits{}.maxFileBytes, "parameter file"), f);
    s.docs_->roots.push_back(one.docs_->roots.front());
  }
  return s;
}

ParameterSet ParameterSet::fromText(const std::string& yaml, const std::string& name) {
  // A cycle through an alias or a huge expansion is refused here, as the knowledge
  // base refuses it, though a lookup walks only one path.
  if (const auto problem = findYamlStructureProblem(yaml, YamlLimits{}))
    throw loci::FormatError(name, problem->line, (problem->path.empty() ? "(top)" : problem->path) + ": " + problem->message);
  ParameterSet s;
  s.docs_ = std::make_shared<Docs>();
  try {
    s.docs_->roots.push_back(YAML::Load(yaml));
  } catch (const YAML::Exception& e) {
    throw loci::FormatError(name, static_cast<std::size_t>(e.mark.line + 1), std::string("invalid YAML: ") + e.msg);
  }
  return s;
}

bool ParameterSet::empty() const { return !docs_ || docs_->roots.empty(); }

std::optional<double> ParameterSet::lookup(const std::string& path) const {
  if (empty()) return std::nullopt;
  const auto parts = splitPath(path);
  for (std::size_t i = docs_->roots.size(); i-- > 0;) {
    std::string why;
    YAML::Node n = walk(docs_->roots[i], parts, why);
    if (!n.IsDefined()) continue;
    if (!n.IsScalar()) return std::nullopt;
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::string ParameterSet::explainMissing(const std::string& path) const {
  if (empty()) return "no parameter file given";
  std::string why;
  YAML::Node n = walk(docs_->roots.back(), splitPath(path), why);
  if (!n.IsDefined()) return why;
  return "the value at '" + path + "' is not a number";
}

}  // namespace loci::dsl
