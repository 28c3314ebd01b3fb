// Stacks YAML files value by value, remembering where each value came from.
//
// Files are merged in order: mappings merge key by key (recursively), a later scalar or
// sequence replaces an earlier one, and the replaced value's origin is forgotten. Two
// kinds of paths follow other rules, given as patterns ("*" matches one path segment):
//  - atomic paths hold one value even when written as a mapping (a distribution row
//    written {mode: office, p: 0.88}): a later file replaces it whole;
//  - name-list paths hold sequences of names: a later file appends the names that are
//    new, keeping the earlier ones and their origins.
// Paths are the mapping keys joined by '/', without a leading slash: "connectivity/default".
// This class knows no schema; kb/default/default_knowledge_reader.h gives it meaning.
// A file is read only when it is a regular file within limits.maxFileBytes, and merged
// only when its structure is within YamlLimits (no alias cycle, bounded depth and size
// with aliases expanded, engine/base/yaml_structure.h): the merge recurses over it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/yaml_structure.h"
#include "kb/yaml/value_origin.h"

namespace loci {

class LayeredYaml {
 public:
  struct Rules {
    std::vector<std::string> atomic;
    std::vector<std::string> nameLists;
  };

  enum class Kind { Map, Leaf, NameList };

  struct Node {
    Kind kind = Kind::Map;
    std::string key;            // last path segment ("" for the root)
    std::vector<Node> children;  // Map: entries in first-written order; NameList: one leaf per name
    YAML::Node value;            // Leaf: the value as written
    ValueOrigin origin;          // where this node was (last) written

    const Node* child(std::string_view k) const;
    Node* child(std::string_view k);
    // Line of a value inside a Leaf (a sequence element, a sub-key), for error messages.
    static std::size_t lineOf(const YAML::Node& n);
  };

  explicit LayeredYaml(Rules rules = {}, YamlLimits limits = {});

  // Throws FormatError naming the file (and line) when it cannot be read or parsed, or
  // when its top level is not a mapping; KnowledgeError (file, line, YAML path) past a
  // limit of its structure.
  void addFile(const std::string& path);
  // As addFile, from text; `name` stands for the file name in origins and errors.
  void addText(const std::string& text, const std::string& name);
  // A file in another layout: `translate` turns the parsed document into this one's
  // layout (keeping the original nodes, and so their lines, where it can) before the merge.
  using Translation = std::function<YAML::Node(const YAML::Node& doc, const std::string& name)>;
  void addFile(const std::string& path, const Translation& translate);

  const Node& root() const { return root_; }
  // The node at a '/'-joined path, or nullptr.
  const Node* find(std::string_view path) const;
  const std::vector<std::string>& files() const { return files_; }

  static bool matches(std::string_view pattern, std::string_view path);

 private:
  YAML::Node parse(const std::string& text, const std::string& name) const;
  void addDocument(const YAML::Node& doc, const std::string& name);
  void merge(Node& into, const YAML::Node& y, const std::string& path, const ValueOrigin& base);
  bool isAtomic(const std::string& path) const;
  bool isNameList(const std::string& path) const;

  Rules rules_;
  YamlLimits limits_;
  Node root_;
  std::vector<std::string> files_;
};

}  // namespace loci
