// Helpers for the conceptual-map tests: the knowledge bases, and building instance
// updates by hand.
#pragma once

#include <string>
#include <vector>

#include "kb/instance_update.h"
#include "kb/knowledge_base.h"

namespace loci::maptest {

inline std::string root() { return LOCI_SOURCE_DIR; }

inline KnowledgeBase defaultKb() { return KnowledgeBase::load({KnowledgeBase::defaultFile(root())}); }
// The default plus the shipped site layer (two computers expected in a double office).
inline KnowledgeBase siteKb() {
  return KnowledgeBase::load({KnowledgeBase::defaultFile(root()), root() + "/examples/map/site-example.yaml"});
}

inline InstanceUpdate place(PlaceId id, double x, double y, bool door = false) {
  return AddPlace{Place{id, x, y, door}, std::nullopt};
}
inline InstanceUpdate placeFrom(PlaceId id, PlaceId from, bool door = false) {
  return AddPlace{Place{id, static_cast<double>(id), 0.0, door}, from};
}
inline InstanceUpdate edge(PlaceId a, PlaceId b) { return AddEdge{a, b}; }
inline InstanceUpdate label(PlaceId p, const std::string& property, const std::string& value, double confidence) {
  PropertyObservation o;
  o.place = p;
  o.property = property;
  o.form = PropertyObservation::Form::Label;
  o.label = value;
  o.confidence = confidence;
  return ObserveProperty{o};
}
inline InstanceUpdate count(PlaceId p, const std::string& cls, std::size_t n) {
  ObjectDetection d;
  d.place = p;
  d.objectClass = cls;
  d.form = ObjectDetection::Form::Count;
  d.count = n;
  return DetectObject{d};
}

}  // namespace loci::maptest
