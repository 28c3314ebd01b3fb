#include "kb/instance/map_types.h"

#include <cmath>
#include <ostream>

namespace loci {

void Place::print(std::ostream& os) const {
  os << "place " << id << " (" << x << ", " << y << ")" << (door ? " door" : "");
}

bool Place::equals(const Place& other, double tol) const {
  return id == other.id && door == other.door && std::abs(x - other.x) <= tol && std::abs(y - other.y) <= tol;
}

void PropertyObservation::print(std::ostream& os) const {
  os << "observe " << property << " at place " << place << ": ";
  if (form == Form::Label) {
    os << label << " (confidence " << confidence << ")";
  } else {
    os << "{";
    for (std::size_t i = 0; i < distribution.size(); ++i)
      os << (i ? ", " : "") << distribution[i].first << ": " << distribution[i].second;
    os << "}";
  }
}

bool PropertyObservation::equals(const PropertyObservation& other, double tol) const {
  if (place != other.place || property != other.property || form != other.form) return false;
  if (form == Form::Label) return label == other.label && std::abs(confidence - other.confidence) <= tol;
  if (distribution.size() != other.distribution.size()) return false;
  for (std::size_t i = 0; i < distribution.size(); ++i)
    if (distribution[i].first != other.distribution[i].first ||
        std::abs(distribution[i].second - other.distribution[i].second) > tol)
      return false;
  return true;
}

void ObjectDetection::print(std::ostream& os) const {
  os << "detect " << objectClass << " at place " << place << ": ";
  if (form == Form::Count) os << count;
  else os << (present ? "yes" : "no");
}

bool ObjectDetection::equals(const ObjectDetection& other) const {
  return place == other.place && objectClass == other.objectClass && form == other.form &&
         (form == Form::Count ? count == other.count : present == other.present);
}

}  // namespace loci
