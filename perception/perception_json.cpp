#include "perception/perception_json.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"
#include "geometry/convex_polytope.h"

namespace loci {
namespace {

using json_access::Node;

class Reader {
 public:
  explicit Reader(const PerceptionJsonParams& p) : params_(p) {}

  Scene scene(const Node& doc) const {
    Scene s;
    doc.allowKeys({"objects", "observations"});
    std::set<std::string> ids;
    for (const Node& n : doc["objects"].elements()) {
      SceneObject o = object(n);
      if (!ids.insert(o.id).second) n["id"].fail("duplicate object id '" + o.id + "'");
      s.objects.push_back(std::move(o));
    }
    if (const auto obs = doc.find("observations"))
      for (const Node& n : obs->elements()) {
        Observation o = observation(n, s);
        if (s.observation(o.relation, o.trajector, o.landmark) != nullptr)
          n.fail("duplicate observation of " + relationName(o.relation) + "(" + s.objects[o.trajector].id + ", " +
                 s.objects[o.landmark].id + ")");
        s.observations.push_back(o);
      }
    return s;
  }

 private:
  const PerceptionJsonParams& params_;

  static Eigen::Vector3d vector3(const Node& n) {
    const std::vector<Node> v = n.elements(3);
    return {v[0].number(), v[1].number(), v[2].number()};
  }

  Eigen::Quaterniond quaternion(const Node& n) const {
    n.requireArray();
    if (n.json().size() != 4)
      n.fail("expected a quaternion [w, x, y, z], got " + std::to_string(n.json().size()) + " values");
    const std::vector<Node> v = n.elements();
    Eigen::Quaterniond q(v[0].number(), v[1].number(), v[2].number(), v[3].number());
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > params_.quaternionNormTolerance) {
      std::ostringstream os;
      os << "orientation is not a unit quaternion (|q| = " << norm << ")";
      n.fail(os.str());
    }
    q.normalize();
    return q;
  }

  Pose pose(const Node& n) const {
    n.allowKeys({"position", "orientation"});
    Pose p;
    p.position = vector3(n["position"]);
    if (const auto o = n.find("orientation")) p.orientation = quaternion(*o);
    return p;
  }

  Eigen::Vector3d boxSize(const Node& n) const {
    const Eigen::Vector3d size = vector3(n);
    const std::vector<Node> edges = n.elements();
    for (int i = 0; i < 3; ++i)
      if (!(size(i) > 0.0)) edges[static_cast<std::size_t>(i)].fail("box edge length must be positive (zero-volume box)");
    return size;
  }

  std::vector<Eigen::Vector3d> vertices(const Node& n) const {
    std::vector<Eigen::Vector3d> out;
    for (const Node& v : n.elements()) out.push_back(vector3(v));
    requireSolid(out, n);
    return out;
  }

  // The same hull code that later places the object must accept the vertex set.
  void requireSolid(const std::vector<Eigen::Vector3d>& vertices, const Node& n) const {
    bool ok = ConvexPolytope::spansVolume(vertices, params_.coplanarTolerance);
    if (ok) {
      try {
        ConvexPolytope::hullOf(vertices);
      } catch (const InvalidArgument&) {
        ok = false;
      }
    }
    if (!ok) n.fail("degenerate convex geometry: needs at least 4 vertices that are not coplanar");
  }

  // A compound part: a convex vertex set, or a box placed in the object frame.
  std::vector<Eigen::Vector3d> part(const Node& n) const {
    const Node type = n["type"];
    const std::string t = type.string();
    if (t == "convex") {
      n.allowKeys({"type", "vertices"});
      return vertices(n["vertices"]);
    }
    if (t == "box") {
      n.allowKeys({"type", "size", "position", "orientation"});
      const Node sizeNode = n["size"];
      const Eigen::Vector3d size = boxSize(sizeNode);
      Pose local;
      if (const auto p = n.find("position")) local.position = vector3(*p);
      if (const auto o = n.find("orientation")) local.orientation = quaternion(*o);
      std::vector<Eigen::Vector3d> out;
      for (const auto& c : boxCorners(size)) out.push_back(local.apply(c));
      requireSolid(out, sizeNode);
      return out;
    }
    type.fail("unknown part type '" + t + "' (expected convex or box)");
  }

  GeometrySpec geometry(const Node& n) const {
    const Node type = n["type"];
    const std::string t = type.string();
    if (t == "box") {
      n.allowKeys({"type", "size"});
      const Node sizeNode = n["size"];
      const Eigen::Vector3d size = boxSize(sizeNode);
      requireSolid(boxCorners(size), sizeNode);
      return GeometrySpec::box(size);
    }
    if (t == "convex") {
      n.allowKeys({"type", "vertices"});
      return GeometrySpec::convex(vertices(n["vertices"]));
    }
    if (t == "compound") {
      n.allowKeys({"type", "parts"});
      const Node parts = n["parts"];
      std::vector<std::vector<Eigen::Vector3d>> out;
      for (const Node& p : parts.elements()) out.push_back(part(p));
      if (out.empty()) parts.fail("a compound needs at least one part");
      return GeometrySpec::compound(std::move(out));
    }
    type.fail("unknown geometry type '" + t + "' (expected box, convex or compound)");
  }

  SceneObject object(const Node& n) const {
    n.allowKeys({"id", "class", "base", "geometry", "pose"});
    SceneObject o;
    o.id = n["id"].string();
    if (const auto c = n.find("class")) o.objectClass = c->string();
    if (const auto b = n.find("base")) o.base = b->boolean();
    if (const auto g = n.find("geometry")) o.geometry = geometry(*g);
    if (const auto p = n.find("pose")) o.pose = pose(*p);
    if (o.geometry && !o.pose)
      throw DataError(n.path() + "/pose", "required member missing (an object with geometry needs a pose)");
    return o;
  }

  static Observation observation(const Node& n, const Scene& s) {
    n.allowKeys({"relation", "args", "p"});
    Observation o;
    const Node relation = n["relation"];
    const std::string rel = relation.string();
    if (rel == "On") o.relation = SpatialRelation::On;
    else if (rel == "In") o.relation = SpatialRelation::In;
    else relation.fail("unknown relation '" + rel + "' (expected On or In)");
    const Node argsNode = n["args"];
    argsNode.requireArray();
    if (argsNode.json().size() != 2) argsNode.fail("expected 2 object ids, got " + std::to_string(argsNode.json().size()));
    const std::vector<Node> args = argsNode.elements();
    std::size_t idx[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string id = args[k].string();
      const auto found = s.find(id);
      if (!found) args[k].fail("unknown object '" + id + "'");
      idx[k] = *found;
    }
    if (idx[0] == idx[1]) args[1].fail("a relation needs two different objects");
    if (s.objects[idx[0]].base)
      args[0].fail("base object '" + s.objects[idx[0]].id + "' cannot be the first argument of a relation");
    o.trajector = idx[0];
    o.landmark = idx[1];
    o.p = n["p"].probability();
    return o;
  }
};

}  // namespace

Scene parsePerception(const nlohmann::json& doc, const PerceptionJsonParams& params) {
  return Reader(params).scene(json_access::Node(doc));
}

Scene parsePerceptionText(const std::string& text, const PerceptionJsonParams& params) {
  return parsePerception(parseJsonText(text, "<perception>", "perception document"), params);
}

Scene loadPerceptionFile(const std::string& path, const PerceptionJsonParams& params) {
  return parsePerception(readJsonFile(path, "perception file"), params);
}

}  // namespace loci
