// Reads and validates the conceptual map's default knowledge from layered YAML files
// (schema: docs/knowledge-base.md). Every error is a KnowledgeError naming the file, the
// line and the YAML path of the offending value: rows of the wrong length or not summing
// to 1 (tolerance kRowTolerance; rows within it are renormalised), unknown categories,
// values or classes, probabilities outside their range, negative counts or potentials,
// unknown keys.
#pragma once

#include "kb/default/default_knowledge.h"
#include "kb/yaml/layered_yaml.h"

namespace loci {

class DefaultKnowledgeReader {
 public:
  static constexpr double kRowTolerance = 1e-3;
  static constexpr const char* kSchema = "loci-knowledge/1";

  // The layering rules of the schema (atomic rows, name lists).
  static LayeredYaml::Rules rules();
  static DefaultKnowledge read(const LayeredYaml& layers);
};

}  // namespace loci
