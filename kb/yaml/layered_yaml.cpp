#include "kb/yaml/layered_yaml.h"

#include <algorithm>

#include "engine/base/error.h"
#include "engine/base/input_file.h"
#include "kb/yaml/knowledge_error.h"

namespace loci {

namespace {

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = s.find('/', start);
    if (end == std::string_view::npos) {
      out.push_back(s.substr(start));
      break;
    }
    out.push_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "/" + key;
}

}  // namespace

const LayeredYaml::Node* LayeredYaml::Node::child(std::string_view k) const {
  for (const Node& c : children)
    if (c.key == k) return &c;
  return nullptr;
}

LayeredYaml::Node* LayeredYaml::Node::child(std::string_view k) {
  for (Node& c : children)
    if (c.key == k) return &c;
  return nullptr;
}

std::size_t LayeredYaml::Node::lineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0;
}

LayeredYaml::LayeredYaml(Rules rules, YamlLimits limits) : rules_(std::move(rules)), limits_(limits) {}

bool LayeredYaml::matches(std::string_view pattern, std::string_view path) {
  const auto p = split(pattern);
  const auto q = split(path);
  if (p.size() != q.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] != "*" && p[i] != q[i]) return false;
  return true;
}

bool LayeredYaml::isAtomic(const std::string& path) const {
  for (const auto& p : rules_.atomic)
    if (matches(p, path)) return true;
  return false;
}

bool LayeredYaml::isNameList(const std::string& path) const {
  for (const auto& p : rules_.nameLists)
    if (matches(p, path)) return true;
  return false;
}

void LayeredYaml::addFile(const std::string& path) { addFile(path, {}); }

void LayeredYaml::addFile(const std::string& path, const Translation& translate) {
  const YAML::Node doc = parse(readRegularFile(path, limits_.maxFileBytes, "knowledge file"), path);
  addDocument(translate ? translate(doc, path) : doc, path);
}

void LayeredYaml::addText(const std::string& text, const std::string& name) { addDocument(parse(text, name), name); }

YAML::Node LayeredYaml::parse(const std::string& text, const std::string& name) const {
  if (const auto problem = findYamlStructureProblem(text, limits_))
    throw KnowledgeError(name, problem->line, problem->path, problem->message);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw FormatError(name, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0,
                      "YAML syntax: " + e.msg);
  }
}

void LayeredYaml::addDocument(const YAML::Node& doc, const std::string& name) {
  const std::size_t layer = files_.size();
  files_.push_back(name);
  if (!doc || doc.IsNull()) return;  // an empty file adds nothing
  if (!doc.IsMap()) throw KnowledgeError(name, Node::lineOf(doc), "", "the top level must be a mapping");
  ValueOrigin base;
  base.file = name;
  base.layer = layer;
  root_.origin = base;
  root_.origin.line = Node::lineOf(doc);
  std::vector<std::string> inThisFile;
  for (const auto& kv : doc) {
    if (!kv.first.IsScalar() || kv.first.Scalar().empty())
      throw KnowledgeError(name, Node::lineOf(kv.first), "", "top-level keys must be names");
    const std::string key = kv.first.Scalar();
    if (std::find(inThisFile.begin(), inThisFile.end(), key) != inThisFile.end())
      throw KnowledgeError(name, Node::lineOf(kv.first), key, "key '" + key + "' is given twice");
    inThisFile.push_back(key);
    Node* c = root_.child(key);
    if (!c) {
      root_.children.push_back(Node{});
      c = &root_.children.back();
      c->key = key;
    }
    merge(*c, kv.second, key, base);
  }
}

void LayeredYaml::merge(Node& into, const YAML::Node& y, const std::string& path, const ValueOrigin& base) {
  ValueOrigin here = base;
  here.yamlPath = path;
  here.line = Node::lineOf(y);
  if (isNameList(path) && y.IsSequence()) {
    if (into.kind != Kind::NameList) {
      into.children.clear();
      into.value = YAML::Node();
    }
    into.kind = Kind::NameList;
    into.origin = here;
    std::size_t i = 0;
    std::vector<std::string> inThisFile;
    for (const auto& item : y) {
      const std::string itemPath = joinPath(path, std::to_string(i++));
      const std::string name = item.IsScalar() ? item.Scalar() : std::string();
      if (!name.empty()) {
        for (const auto& seen : inThisFile)
          if (seen == name) throw KnowledgeError(base.file, Node::lineOf(item), itemPath, "'" + name + "' is listed twice");
        inThisFile.push_back(name);
      }
      bool known = false;
      for (const Node& c : into.children)
        if (c.value.IsScalar() && !name.empty() && c.value.Scalar() == name) known = true;
      if (known) continue;
      Node leaf;
      leaf.kind = Kind::Leaf;
      leaf.key = std::to_string(into.children.size());
      leaf.value = YAML::Clone(item);
      leaf.origin = here;
      leaf.origin.yamlPath = itemPath;
      leaf.origin.line = Node::lineOf(item);
      into.children.push_back(std::move(leaf));
    }
    return;
  }
  if (y.IsMap() && !isAtomic(path)) {
    if (into.kind != Kind::Map) {
      into.children.clear();
      into.value = YAML::Node();
    }
    into.kind = Kind::Map;
    into.origin = here;
    std::vector<std::string> inThisFile;
    for (const auto& kv : y) {
      if (!kv.first.IsScalar())
        throw KnowledgeError(base.file, Node::lineOf(kv.first), path, "mapping keys must be names");
      const std::string key = kv.first.Scalar();
      if (key.empty() || key.find('/') != std::string::npos)
        throw KnowledgeError(base.file, Node::lineOf(kv.first), path, "bad key '" + key + "'");
      for (const auto& seen : inThisFile)
        if (seen == key)
          throw KnowledgeError(base.file, Node::lineOf(kv.first), joinPath(path, key), "key '" + key + "' is given twice");
      inThisFile.push_back(key);
      Node* c = into.child(key);
      if (!c) {
        into.children.push_back(Node{});
        c = &into.children.back();
        c->key = key;
      }
      merge(*c, kv.second, joinPath(path, key), base);
    }
    return;
  }
  into.kind = Kind::Leaf;
  into.children.clear();
  into.value = YAML::Clone(y);
  into.origin = here;
}

const LayeredYaml::Node* LayeredYaml::find(std::string_view path) const {
  const Node* n = &root_;
  if (path.empty()) return n;
  for (std::string_view seg : split(path)) {
    n = n->child(seg);
    if (!n) return nullptr;
  }
  return n;
}

}  // namespace loci
