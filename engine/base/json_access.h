// Checked access to a JSON document, the one way loci's JSON readers look into one: a
// Node is a value with its JSON path, and every failed check is a DataError naming it.
//
//   const json_access::Node doc(j);                  // the root, "/" in messages
//   doc.allowKeys({"places", "edges"});              // other keys are typos: errors
//   for (const Node& p : doc["places"].elements())   // a required array
//     ids.push_back(p["id"].id());                   // "/places/3/id: expected an integer id, got string"
//   if (const auto e = doc.find("edges")) ...        // an optional member
//
// Files are read with json_file.h; a reader that names its file rethrows with
// DataError::inFile.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace loci::json_access {

using Json = nlohmann::json;

class Node {
 public:
  // The root of a document; the document must outlive every Node taken from it.
  explicit Node(const Json& root) : j_(&root) {}

  const Json& json() const { return *j_; }
  // The JSON path of this value ("/objects/2/pose"; "/" for the root).
  std::string path() const { return path_.empty() ? "/" : path_; }
  [[noreturn]] void fail(const std::string& what) const;

  // Members and elements; each first checks that this value is an object (an array).
  Node operator[](const std::string& key) const;           // a required member
  std::optional<Node> find(const std::string& key) const;  // an optional member
  // Rejects keys outside `allowed`, so that a misspelt key cannot silently drop data.
  void allowKeys(const std::set<std::string>& allowed) const;
  std::vector<std::pair<std::string, Node>> members() const;
  std::vector<Node> elements() const;
  std::vector<Node> elements(std::size_t n) const;  // exactly n of them
  void requireObject() const;
  void requireArray() const;

  // Values.
  double number() const;            // finite
  double probability() const;       // in [0, 1]
  std::size_t count() const;        // a non-negative whole number
  std::uint32_t id() const;         // a non-negative 32-bit integer
  std::string string() const;       // non-empty
  bool boolean() const;

 private:
  Node(const Json& j, std::string path) : j_(&j), path_(std::move(path)) {}
  [[noreturn]] void expected(const std::string& what) const;  // "expected <what>, got <type>"

  const Json* j_;
  std::string path_;  // "" for the root
};

}  // namespace loci::json_access
