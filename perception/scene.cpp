#include "perception/scene.h"

#include <cmath>

namespace loci {

std::optional<std::size_t> Scene::find(const std::string& id) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].id == id) return i;
  return std::nullopt;
}

const Observation* Scene::observation(SpatialRelation r, std::size_t trajector, std::size_t landmark) const {
  for (const auto& o : observations)
    if (o.relation == r && o.trajector == trajector && o.landmark == landmark) return &o;
  return nullptr;
}

void Scene::print(std::ostream& os) const {
  os << "Scene(" << objects.size() << " objects, " << observations.size() << " observations)\n";
  for (const auto& o : objects) {
    os << "  " << o.id << " [" << o.objectClass << "]" << (o.base ? " base" : "");
    if (o.geometry) {
      os << " ";
      o.geometry->print(os);
    }
    if (o.pose) {
      os << " ";
      o.pose->print(os);
    }
    os << "\n";
  }
  for (const auto& ob : observations)
    os << "  " << relationName(ob.relation) << "(" << objects[ob.trajector].id << ", " << objects[ob.landmark].id
       << ") p=" << ob.p << "\n";
}

bool Scene::equals(const Scene& other, double tol) const {
  if (objects.size() != other.objects.size() || observations.size() != other.observations.size()) return false;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto &a = objects[i], &b = other.objects[i];
    if (a.id != b.id || a.objectClass != b.objectClass || a.base != b.base) return false;
    if (a.geometry.has_value() != b.geometry.has_value() || a.pose.has_value() != b.pose.has_value()) return false;
    if (a.geometry && !a.geometry->equals(*b.geometry, tol)) return false;
    if (a.pose && !a.pose->equals(*b.pose, tol)) return false;
  }
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const auto &a = observations[i], &b = other.observations[i];
    if (a.relation != b.relation || a.trajector != b.trajector || a.landmark != b.landmark ||
        std::abs(a.p - b.p) > tol)
      return false;
  }
  return true;
}

}  // namespace loci
