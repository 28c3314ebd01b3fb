// A learned parameter layer (`loci learn --out`, learn/learned_parameters) read as a
// knowledge layer, so that the knowledge base, and with it the conceptual map, stacks
// it like a hand-written site file.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace loci {

class LearnedLayer {
 public:
  // True when the document is a learned layer: a top-level `provenance` whose `source`
  // is `learned`.
  static bool isLearned(const YAML::Node& doc);
  // The document in the knowledge's layout (docs/knowledge-base.md), or `doc` itself when
  // it is not a learned layer. The param paths of the shipped models map as
  //   connectivity/A/B               -> connectivity/A/B
  //   P/given_category/CAT/K         -> properties/P/given/CAT (the row, K = 0, 1, ...)
  //   objects/lambda/CAT/CLASS       -> objects/classes/CLASS/given/CAT: {expected_count}
  // (P is shape, size or appearance); the provenance block is left out. The learned
  // nodes themselves are kept, so origins name the learned file's lines. Any other path,
  // or a row with a missing entry, is a KnowledgeError naming the file, line and path.
  static YAML::Node asKnowledge(const YAML::Node& doc, const std::string& file);
};

}  // namespace loci
