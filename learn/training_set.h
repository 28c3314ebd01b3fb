// Data bound to groundings: one group per distinct instances document (the default
// instances, or a record's own), each holding the ground model (its model, auxiliary
// and normaliser factors; evidence factors, which are observations and not part of
// the model, are left out), its records as states per variable, and the map from its
// parameter values to the data set's. Names and states are checked here: an unknown
// variable or state is a DataError naming /records/i/assignment/NAME.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "dsl/ground/ground_model.h"
#include "dsl/ground/grounder.h"
#include "dsl/ground/instances.h"
#include "dsl/semantic/parameter_set.h"
#include "dsl/semantic/model.h"
#include "learn/learning_data.h"

namespace loci::learn {

struct BoundRecord {
  static constexpr std::size_t kHidden = std::numeric_limits<std::size_t>::max();

  std::size_t index = 0;            // position in the data: /records/index
  std::vector<std::size_t> states;  // per VarId; kHidden where the record leaves it out
  bool complete() const;
};

struct TrainingGroup {
  static constexpr std::size_t kUnread = std::numeric_limits<std::size_t>::max();

  dsl::GroundModel model;
  std::vector<std::size_t> toValue;  // model.parameters value -> TrainingSet value (kUnread: no entry reads it)
  std::vector<BoundRecord> records;
};

class TrainingSet {
 public:
  // Grounds `model` once per distinct instances document of the records (`defaults`
  // for records without their own; a DataError names a record that has neither).
  // Parameters come from `parameters` (may be null: fallbacks and, with
  // grounding.placeholderParameters, placeholders).
  static TrainingSet build(const dsl::Model& model, const dsl::Instances* defaults, const dsl::ParameterSet* parameters,
                           const LearningData& data, const dsl::GrounderParams& grounding = {});

  // The parameter values the groundings read, by path, with their grounded numbers and
  // where the model reads each first.
  const std::vector<std::string>& paths() const { return paths_; }
  const std::vector<double>& initial() const { return initial_; }
  const std::vector<dsl::SourcePos>& positions() const { return pos_; }
  std::vector<TrainingGroup>& groups() { return groups_; }
  const std::vector<TrainingGroup>& groups() const { return groups_; }
  std::size_t numRecords() const { return numRecords_; }
  // The model grounded (it must outlive the set), for diagnostics.
  const dsl::Model& model() const { return *model_; }

 private:
  // Adds group `g`'s values to the set's, filling g.toValue.
  void mergeValues(TrainingGroup& g);

  const dsl::Model* model_ = nullptr;
  std::vector<std::string> paths_;
  std::vector<double> initial_;
  std::vector<dsl::SourcePos> pos_;
  std::unordered_map<std::string, std::size_t> index_;  // path -> value
  std::vector<TrainingGroup> groups_;
  std::size_t numRecords_ = 0;
};

// The ground model without its evidence factors (the grounder appends them last).
dsl::GroundModel withoutEvidence(dsl::GroundModel g);

}  // namespace loci::learn
