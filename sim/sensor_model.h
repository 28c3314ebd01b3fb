// The simulated robot's property classifiers: one confusion matrix per property, read
// from JSON (docs/map-instances-json.md, "Sensor file"):
//   { "confusion": { "shape": { "values": [...], "rows": { "<true value>": [P(observed)...] } } } }
// Errors are DataError with the JSON path.
#pragma once

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <vector>

#include "sim/confusion_matrix.h"
#include "kb/default/default_knowledge.h"

namespace loci {

class SensorModel {
 public:
  SensorModel() = default;
  explicit SensorModel(std::vector<ConfusionMatrix> matrices);

  // With `knowledge`, each property must exist there with the same values in the same order.
  static SensorModel fromJson(const nlohmann::json& j, const DefaultKnowledge* knowledge = nullptr);
  static SensorModel fromFile(const std::string& path, const DefaultKnowledge* knowledge = nullptr);

  const std::vector<ConfusionMatrix>& matrices() const { return matrices_; }
  const ConfusionMatrix* find(const std::string& property) const;

  void print(std::ostream& os) const;
  bool equals(const SensorModel& other, double tol = 1e-9) const;

 private:
  std::vector<ConfusionMatrix> matrices_;
};

}  // namespace loci
