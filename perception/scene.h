// Scene, a perceived scene as read from the perception JSON (docs/perception-json.md):
// objects (SceneObject) and optional direct observations of On/In (Observation).
//
// An object has identity, class, base flag and optional geometry and pose; an
// observation a perceived value p.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "geometry/geometry_spec.h"
#include "geometry/pose.h"
#include "perception/spatial_relation.h"

namespace loci {

struct SceneObject {
  std::string id;
  std::string objectClass;  // JSON "class"; may be empty
  bool base = false;        // never the first argument of a relation, needs no support
  std::optional<GeometrySpec> geometry;
  std::optional<Pose> pose;  // always present when geometry is

  bool hasShape() const { return geometry.has_value() && pose.has_value(); }
};

struct Observation {
  SpatialRelation relation = SpatialRelation::On;  // On or In
  std::size_t trajector = 0;                       // object indices into Scene::objects
  std::size_t landmark = 0;
  double p = 0.0;  // in [0, 1]
};

class Scene {
 public:
  std::vector<SceneObject> objects;
  std::vector<Observation> observations;

  std::optional<std::size_t> find(const std::string& id) const;
  // The observation of relation(trajector, landmark), if one was given.
  const Observation* observation(SpatialRelation r, std::size_t trajector, std::size_t landmark) const;

  void print(std::ostream& os) const;
  bool equals(const Scene& other, double tol = 1e-9) const;
};

}  // namespace loci
