// Identifiers and plain records of the conceptual map's short-term (instance) knowledge.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace loci {

using PlaceId = std::uint32_t;
using AreaId = std::uint32_t;

// A place: a node of free space dropped as the robot explores (the reference drops one
// every meter). Door places are crisp: they separate areas and belong to none.
struct Place {
  PlaceId id = 0;
  double x = 0;
  double y = 0;
  bool door = false;

  void print(std::ostream& os) const;
  bool equals(const Place& other, double tol = 1e-9) const;
};

// What a property classifier said at a place: either a distribution over the property's
// values (by name), or one label with a confidence. See observationLikelihood() in
// kb/instance/observation_likelihood.h for the factor it becomes.
struct PropertyObservation {
  enum class Form { Distribution, Label };
  PlaceId place = 0;
  std::string property;
  Form form = Form::Label;
  std::vector<std::pair<std::string, double>> distribution;  // Form::Distribution
  std::string label;                                          // Form::Label
  double confidence = 1.0;                                    // Form::Label

  void print(std::ostream& os) const;
  bool equals(const PropertyObservation& other, double tol = 1e-9) const;
};

// An object detector's report at a place: a count of detected objects, or yes/no.
struct ObjectDetection {
  enum class Form { Count, Presence };
  PlaceId place = 0;
  std::string objectClass;
  Form form = Form::Count;
  std::size_t count = 0;  // Form::Count
  bool present = false;   // Form::Presence

  void print(std::ostream& os) const;
  bool equals(const ObjectDetection& other) const;
};

}  // namespace loci
