// The conceptual map's long-term knowledge loaded from stacked YAML files: the first file
// is the generic knowledge, later ones (site-specific) override it value by value. Keeps
// the layers so that it can say where every value came from.
//
//   KnowledgeBase kb = KnowledgeBase::load({"generic.yaml", "site.yaml"});
//   kb.knowledge().connectivity(...);
//   kb.provenance("connectivity/hallway/kitchen");   // file, YAML path, line
//
// Provenance keys are YAML paths of the schema (docs/knowledge-base.md). Keys of values
// that no file writes resolve to the default that supplies them (viaDefault = true):
//   connectivity/A/B                      (either order)   -> connectivity/default
//   properties/P/given/C                                   -> properties/P/default
//   objects/classes/K/given/C                              -> objects/default_presence
//   detectors/CONTEXT/K/true_positive|true_negative        -> detectors/default/...
//   relations/T/on|in/L                                    -> relations/default/on|in
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "kb/default/default_knowledge.h"
#include "kb/yaml/layered_yaml.h"
#include "kb/yaml/value_origin.h"

namespace loci {

class KnowledgeBase {
 public:
  // Throws InvalidArgument for an empty list, FormatError/KnowledgeError for bad files.
  static KnowledgeBase load(const std::vector<std::string>& files);
  // From texts, each with the name that stands for its file (for tests and tools).
  static KnowledgeBase fromTexts(const std::vector<std::pair<std::string, std::string>>& namedTexts);
  // The shipped default, kb/default/conceptual-map.yaml (engine/base/data_files.h).
  static std::string defaultFile();
  // Whether `file` is a knowledge file: a YAML mapping whose `schema` names the
  // loci-knowledge schema (any version; load() refuses one it does not read). Throws
  // FormatError when the file cannot be read or is not YAML.
  static bool isKnowledgeFile(const std::string& file);

  const DefaultKnowledge& knowledge() const { return knowledge_; }
  const std::vector<std::string>& files() const { return layers_.files(); }
  // Throws InvalidArgument when the key names no value of the loaded knowledge.
  ValueOrigin provenance(const std::string& key) const;
  const LayeredYaml& layers() const { return layers_; }

  // The files (in layer order), then the knowledge.
  void print(std::ostream& os) const;

 private:
  KnowledgeBase(LayeredYaml layers, DefaultKnowledge k) : layers_(std::move(layers)), knowledge_(std::move(k)) {}
  static KnowledgeBase make(LayeredYaml layers, DefaultKnowledge k) { return KnowledgeBase(std::move(layers), std::move(k)); }

  LayeredYaml layers_;
  DefaultKnowledge knowledge_;
};

}  // namespace loci
