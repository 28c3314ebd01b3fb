// Long-term default knowledge of the conceptual map, validated and indexed: room
// categories, symmetric connectivity potentials phi(c1, c2), p(property value | category)
// for each property, a Poisson object-count model per object class, detector models, and
// the class-pair priors of ON and IN for object search.
// Built by DefaultKnowledgeReader from layered YAML (docs/knowledge-base.md); held with
// its provenance by KnowledgeBase.
#pragma once

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kb/default/detector_model.h"
#include "kb/default/object_class_model.h"
#include "kb/default/property_model.h"
#include "kb/default/relation_priors.h"

namespace loci {

class DefaultKnowledge {
 public:
  // The context of the conceptual map's detections ("is there a <class> in this room?").
  static constexpr const char* kInRoom = "in_room";

  DefaultKnowledge() = default;
  // `connectivity` is n x n (row-major, n = categories.size()) and must be symmetric.
  DefaultKnowledge(std::vector<std::string> categories, std::vector<double> connectivity, double connectivityDefault,
                   std::vector<PropertyModel> properties, std::vector<ObjectClassModel> objectClasses,
                   DetectorModel defaultDetector,
                   std::map<std::string, std::map<std::string, DetectorModel>> detectorsByContext,
                   RelationPriors relations = {});

  const std::vector<std::string>& categories() const { return categories_; }
  std::size_t numCategories() const { return categories_.size(); }
  std::optional<std::size_t> categoryIndex(const std::string& name) const;
  std::size_t categoryIndexOrThrow(const std::string& name) const;

  // phi(a, b) = phi(b, a); pairs the files do not list take connectivityDefault().
  double connectivity(std::size_t a, std::size_t b) const;
  double connectivityDefault() const { return connectivityDefault_; }

  const std::vector<PropertyModel>& properties() const { return properties_; }
  const PropertyModel* findProperty(const std::string& name) const;
  const PropertyModel& property(const std::string& name) const;  // throws InvalidArgument

  const std::vector<ObjectClassModel>& objectClasses() const { return objectClasses_; }
  const ObjectClassModel* findObjectClass(const std::string& name) const;
  const ObjectClassModel& objectClass(const std::string& name) const;  // throws InvalidArgument

  // The detector of `objectClass` in `context`, or the default detector.
  const DetectorModel& detector(const std::string& objectClass, const std::string& context = kInRoom) const;
  const DetectorModel& defaultDetector() const { return defaultDetector_; }

  // P(trajector ON / IN landmark class), for object search.
  const RelationPriors& relations() const { return relations_; }

  void print(std::ostream& os) const;
  bool equals(const DefaultKnowledge& other, double tol = 1e-9) const;

 private:
  std::vector<std::string> categories_;
  std::vector<double> connectivity_;
  double connectivityDefault_ = 1.0;
  std::vector<PropertyModel> properties_;
  std::vector<ObjectClassModel> objectClasses_;
  DetectorModel defaultDetector_;
  std::map<std::string, std::map<std::string, DetectorModel>> detectors_;
  RelationPriors relations_;
};

std::ostream& operator<<(std::ostream& os, const DefaultKnowledge& k);

}  // namespace loci
