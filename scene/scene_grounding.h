// SceneGrounding: a perceived scene grounded against the spatial-axioms model, with the
// VarId and perceived value of every grounded relation variable On/In/On_t(x, y).
//
// The grounding has Object instances for the scene objects, base(x) for base objects,
// and the perceived values of On/In (perception/perceive_relations.h: observation, else
// geometry, else none) as the soft evidence perceived_On / perceived_In, i.e. unary
// factors [1-p, p]; a solver's assignment reads back as RelationValues.
//
// With a model that declares the type ObjectClass (models/spatial_classes.loci), each
// object's class is an instance "class:<name>" with class_of(object, class), and the
// model's unary factors on On/In (the class-pair priors of eq. (15)) are folded with the
// perceived value into one weight per relation (GroundedRelation::weight): the forest
// solvers, which see only those weights, then sum the same distribution as the graph,
// and foldedLogConstant() puts back what the normalisation of the folded unaries took
// out of log Z.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dsl/ground/ground_model.h"
#include "dsl/ground/grounder.h"
#include "dsl/semantic/model.h"
#include "dsl/semantic/parameter_set.h"
#include "perception/perceive_relations.h"
#include "scene/relation_values.h"
#include "perception/scene.h"

namespace loci {

struct GroundedRelation {
  SpatialRelation relation = SpatialRelation::On;
  std::size_t trajector = 0;  // indices into Scene::objects
  std::size_t landmark = 0;
  VarId var = 0;
  std::optional<double> perceived;  // none for On_t and for unperceived On/In
  PerceptionSource source = PerceptionSource::None;
  // The model's own unaries on the variable (class-pair priors), normalised: q of
  // [1 - q, q]; none when the model has none or only constant ones.
  std::optional<double> prior;
  // The perceived value and the prior folded into one normalised unary, p q / (p q +
  // (1 - p)(1 - q)): what the forest solvers see (equal to perceived without a prior).
  std::optional<double> weight;
};

class SceneGrounding {
 public:
  // Grounds `model` (the spatial axioms, or a model declaring the same names) for the
  // scene with the given perceived values. Throws loci::Error from the grounder.
  // `parameters` give the model's param() values (the class priors), if it reads any.
  SceneGrounding(const Scene& scene, const std::vector<PerceivedRelation>& perceived, const dsl::Model& model,
                 const dsl::GrounderParams& params = defaultParams(), const dsl::ParameterSet* parameters = nullptr);
  // The grounder's defaults, with duplicate hard tables dropped: axioms (12)-(14) are
  // symmetric in y <-> z, so every binding's table appears twice.
  static dsl::GrounderParams defaultParams() {
    dsl::GrounderParams p;
    p.dropDuplicateHardFactors = true;
    return p;
  }

  const dsl::GroundModel& ground() const { return ground_; }
  const FactorGraph& graph() const { return ground_.graph; }
  // One entry per grounded relation variable: by trajector, then landmark (scene
  // order), On, In, On_t.
  const std::vector<GroundedRelation>& relations() const { return relations_; }
  std::size_t objectCount() const { return objects_; }
  std::size_t nonBaseCount() const { return nonBase_; }
  std::size_t baseCount() const { return objects_ - nonBase_; }
  // log Z of the graph minus log Z of the folded weights (0 without model unaries).
  double foldedLogConstant() const { return foldedLogConstant_; }
  // Whether the model's unaries changed some relation's weight (the class priors acted).
  bool hasPriors() const { return hasPriors_; }
  // Instance name of an object class in the grounding.
  static std::string classInstance(const std::string& objectClass) { return "class:" + objectClass; }

  // The relation values of an assignment (indexed by VarId).
  RelationValues truth(const std::vector<std::size_t>& assignment) const;
  // An assignment from relation truth values, the auxiliary variables completed: each
  // is defined by one hard equivalence over variables created before it
  // (dsl/ground/formula_compiler.h), so one pass in creation order sets each to the
  // only value its definition allows. A world satisfying the axioms thus gets a full
  // assignment of nonzero probability (if its perceived values allow it).
  std::vector<std::size_t> assignment(const RelationValues& truth) const;

 private:
  dsl::GroundModel ground_;
  std::vector<GroundedRelation> relations_;
  std::size_t objects_ = 0;
  std::size_t nonBase_ = 0;
  double foldedLogConstant_ = 0.0;
  bool hasPriors_ = false;

  void foldModelUnaries(GroundedRelation& g, const Scene& scene);
};

}  // namespace loci
