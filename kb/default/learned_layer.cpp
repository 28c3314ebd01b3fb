#include "kb/default/learned_layer.h"

#include "kb/yaml/knowledge_error.h"
#include "kb/yaml/layered_yaml.h"

namespace loci {

namespace {

std::size_t lineOf(const YAML::Node& n) { return LayeredYaml::Node::lineOf(n); }

void requireMap(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (!n.IsMap()) throw KnowledgeError(file, lineOf(n), path, "expected a mapping (a learned layer's values by param path)");
}

// P/given_category/CAT/K: each category's row, its entries in the order K = 0, 1, ...
void addPropertyRows(YAML::Node& out, const std::string& property, const YAML::Node& learned, const std::string& file) {
  requireMap(learned, file, property);
  for (const auto& kv : learned) {
    const std::string key = kv.first.Scalar(), path = property + "/" + key;
    if (key != "given_category")
      throw KnowledgeError(file, lineOf(kv.first), path, "a learned value here has no place in the knowledge");
    requireMap(kv.second, file, path);
    for (const auto& row : kv.second) {
      const std::string rowPath = path + "/" + row.first.Scalar();
      requireMap(row.second, file, rowPath);
      YAML::Node entries(YAML::NodeType::Sequence);
      for (std::size_t k = 0; k < row.second.size(); ++k) {
        const YAML::Node& v = static_cast<const YAML::Node&>(row.second)[std::to_string(k)];
        if (!v)
          throw KnowledgeError(file, lineOf(row.first), rowPath,
                               "the row lacks entry " + std::to_string(k) + " (a learned row must be whole)");
        entries.push_back(v);
      }
      out["properties"][property]["given"][row.first.Scalar()] = entries;
    }
  }
}

// objects/lambda/CAT/CLASS: a Poisson rate, which the knowledge writes as an expected count.
void addCounts(YAML::Node& out, const YAML::Node& learned, const std::string& file) {
  requireMap(learned, file, "objects");
  for (const auto& kv : learned) {
    const std::string key = kv.first.Scalar(), path = "objects/" + key;
    if (key != "lambda") throw KnowledgeError(file, lineOf(kv.first), path, "a learned value here has no place in the knowledge");
    requireMap(kv.second, file, path);
    for (const auto& cat : kv.second) {
      requireMap(cat.second, file, path + "/" + cat.first.Scalar());
      for (const auto& cls : cat.second) {
        YAML::Node count(YAML::NodeType::Map);
        count["expected_count"] = cls.second;
        out["objects"]["classes"][cls.first.Scalar()]["given"][cat.first.Scalar()] = count;
      }
    }
  }
}

}  // namespace

bool LearnedLayer::isLearned(const YAML::Node& doc) {
  if (!doc.IsMap()) return false;
  const YAML::Node& d = doc;  // const: operator[] must not add the key
  const YAML::Node p = d["provenance"];
  if (!p || !p.IsMap()) return false;
  const YAML::Node source = p["source"];
  return source && source.IsScalar() && source.Scalar() == "learned";
}

YAML::Node LearnedLayer::asKnowledge(const YAML::Node& doc, const std::string& file) {
  if (!isLearned(doc)) return doc;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : doc) {
    const std::string key = kv.first.Scalar();
    if (key == "provenance") continue;
    if (key == "connectivity") out["connectivity"] = kv.second;
    else if (key == "shape" || key == "size" || key == "appearance") addPropertyRows(out, key, kv.second, file);
    else if (key == "objects") addCounts(out, kv.second, file);
    else
      throw KnowledgeError(file, lineOf(kv.first), key,
                           "a learned value here has no place in the knowledge (expected connectivity, shape, size, "
                           "appearance or objects/lambda)");
  }
  return out;
}

}  // namespace loci
