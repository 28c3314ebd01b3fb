// A perceptual model learned from physics simulation (loci physics learn, docs/physics.md):
// sparse logistic regression over the 93 relation features of a pair, stored as YAML.
//
//   value(o, o') = sigma(bias + sum_k weight_k (f_{index_k} - mean_k) / scale_k)
//
// f the pair's features (perception/relation_features.h), mean and scale the training
// set's standardisation of each feature in the model. Only the features the learner
// kept are stored; every other weight is 0. The relation is one of the reference's five
// functional relations, by name ("FOR", "SUP", "LOC", "PRO", "CON"); perception/ does not
// know their ground truths, only the model. ON and IN take their values from learned
// models by learnedOnOrder / learnedInOrder (below).
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "perception/relation_features.h"

namespace loci {

struct LearnedFeatureTerm {
  std::size_t index = 1;  // 1..93, as in RelationFeatures::names()
  std::string name;
  double mean = 0.0, scale = 1.0;  // standardisation (scale > 0)
  double weight = 0.0, stddev = 0.0;  // on the standardised feature; stddev: posterior (Laplace)
};

// Where a model came from, for the record.
struct LearnedModelProvenance {
  std::string data;  // the relation data file it was trained on
  std::size_t scenes = 0, pairs = 0, positives = 0;
  std::vector<std::string> excludedTypes;  // object types left out of training
  std::string stop;  // why the learner stopped
  std::size_t iterations = 0, restarts = 0;
};

class LearnedRelationModel {
 public:
  std::string relation;     // "FOR", "SUP", "LOC", "PRO" or "CON"
  double threshold = 0.5;   // the ground truth was thresholded here to give the targets
  double bias = 0.0;        // weight of the constant term (feature 0)
  double biasStddev = 0.0;
  std::vector<LearnedFeatureTerm> terms;
  LearnedModelProvenance provenance;

  // The logistic output for one pair's features, in (0, 1).
  double value(const RelationFeatures::Vector& features) const;
  double logit(const RelationFeatures::Vector& features) const;

  // Writes the YAML (docs/physics.md); throws Error when the file cannot be written.
  void save(const std::string& path) const;
  // Throws FormatError naming the file, the line and the key path of a bad value
  // (model.yaml:7: /features/2/scale: expected a positive number).
  static LearnedRelationModel load(const std::string& path);
  // Every file in order; throws InvalidArgument when two hold models of one relation.
  static std::vector<LearnedRelationModel> loadAll(const std::vector<std::string>& paths);

  void print(std::ostream& os) const;
  bool equals(const LearnedRelationModel& other, double tol = 1e-9) const;
};

// The relations whose learned models stand in for ON and IN, most preferred first:
// ON from FOR (the share of upward contact force: direct support, as the hand-coded ON),
// else SUP; IN from CON (confinement), else PRO.
const std::vector<std::string>& learnedOnOrder();
const std::vector<std::string>& learnedInOrder();
// The first model in `models` whose relation comes first in `order`, or nullptr.
const LearnedRelationModel* pickLearnedModel(const std::vector<LearnedRelationModel>& models,
                                             const std::vector<std::string>& order);

}  // namespace loci
