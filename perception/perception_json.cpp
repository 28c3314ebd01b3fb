#include "perception/perception_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "geometry/convex_polytope.h"

namespace loci {
namespace {

using nlohmann::json;

std::string at(const std::string& path, const std::string& key) { return path + "/" + key; }
std::string at(const std::string& path, std::size_t i) { return path + "/" + std::to_string(i); }

const char* typeName(const json& j) { return j.type_name(); }

class Reader {
 public:
  explicit Reader(const PerceptionJsonParams& p) : params_(p) {}

  Scene scene(const json& doc) {
    Scene s;
    requireObject(doc, "/");
    allowOnly(doc, "", {"objects", "observations"});
    const json& objs = member(doc, "", "objects");
    requireArray(objs, "/objects");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < objs.size(); ++i) {
      SceneObject o = object(objs[i], at("/objects", i));
      if (!ids.insert(o.id).second) throw DataError(at(at("/objects", i), "id"), "duplicate object id '" + o.id + "'");
      s.objects.push_back(std::move(o));
    }
    if (doc.contains("observations")) {
      const json& obs = doc["observations"];
      requireArray(obs, "/observations");
      for (std::size_t k = 0; k < obs.size(); ++k) {
        const std::string path = at("/observations", k);
        Observation o = observation(obs[k], path, s);
        if (s.observation(o.relation, o.trajector, o.landmark) != nullptr)
          throw DataError(path, "duplicate observation of " + relationName(o.relation) + "(" +
                                    s.objects[o.trajector].id + ", " + s.objects[o.landmark].id + ")");
        s.observations.push_back(o);
      }
    }
    return s;
  }

 private:
  const PerceptionJsonParams& params_;

  static void requireObject(const json& j, const std::string& path) {
    if (!j.is_object()) throw DataError(path, std::string("expected an object, got ") + typeName(j));
  }
  static void requireArray(const json& j, const std::string& path) {
    if (!j.is_array()) throw DataError(path, std::string("expected an array, got ") + typeName(j));
  }
  static void allowOnly(const json& j, const std::string& path, std::initializer_list<const char*> keys) {
    for (const auto& item : j.items()) {
      bool known = false;
      for (const char* k : keys) known = known || item.key() == k;
      if (!known) throw DataError(at(path, item.key()), "unknown member '" + item.key() + "'");
    }
  }
  static const json& member(const json& j, const std::string& path, const char* key) {
    if (!j.contains(key)) throw DataError(at(path, key), "required member missing");
    return j[key];
  }
  static double number(const json& j, const std::string& path) {
    if (!j.is_number()) throw DataError(path, std::string("expected a number, got ") + typeName(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) throw DataError(path, "number is not finite");
    return v;
  }
  static std::string string(const json& j, const std::string& path) {
    if (!j.is_string()) throw DataError(path, std::string("expected a string, got ") + typeName(j));
    return j.get<std::string>();
  }
  static Eigen::Vector3d vector3(const json& j, const std::string& path) {
    requireArray(j, path);
    if (j.size() != 3) throw DataError(path, "expected 3 numbers, got " + std::to_string(j.size()));
    return {number(j[0], at(path, 0)), number(j[1], at(path, 1)), number(j[2], at(path, 2))};
  }

  Eigen::Quaterniond quaternion(const json& j, const std::string& path) const {
    requireArray(j, path);
    if (j.size() != 4) throw DataError(path, "expected a quaternion [w, x, y, z], got " + std::to_string(j.size()) + " values");
    Eigen::Quaterniond q(number(j[0], at(path, 0)), number(j[1], at(path, 1)), number(j[2], at(path, 2)),
                         number(j[3], at(path, 3)));
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > params_.quaternionNormTolerance) {
      std::ostringstream os;
      os << "orientation is not a unit quaternion (|q| = " << norm << ")";
      throw DataError(path, os.str());
    }
    q.normalize();
    return q;
  }

  Pose pose(const json& j, const std::string& path) const {
    requireObject(j, path);
    allowOnly(j, path, {"position", "orientation"});
    Pose p;
    p.position = vector3(member(j, path, "position"), at(path, "position"));
    if (j.contains("orientation")) p.orientation = quaternion(j["orientation"], at(path, "orientation"));
    return p;
  }

  Eigen::Vector3d boxSize(const json& j, const std::string& path) const {
    const Eigen::Vector3d size = vector3(j, path);
    for (int i = 0; i < 3; ++i)
      if (!(size(i) > 0.0)) throw DataError(at(path, static_cast<std::size_t>(i)), "box edge length must be positive (zero-volume box)");
    return size;
  }

  std::vector<Eigen::Vector3d> vertices(const json& j, const std::string& path) const {
    requireArray(j, path);
    std::vector<Eigen::Vector3d> out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(vector3(j[i], at(path, i)));
    requireSolid(out, path);
    return out;
  }

  // The same hull code that later places the object must accept the vertex set.
  void requireSolid(const std::vector<Eigen::Vector3d>& vertices, const std::string& path) const {
    bool ok = ConvexPolytope::spansVolume(vertices, params_.coplanarTolerance);
    if (ok) {
      try {
        ConvexPolytope::hullOf(vertices);
      } catch (const InvalidArgument&) {
        ok = false;
      }
    }
    if (!ok) throw DataError(path, "degenerate convex geometry: needs at least 4 vertices that are not coplanar");
  }

  // A compound part: a convex vertex set, or a box placed in the object frame.
  std::vector<Eigen::Vector3d> part(const json& j, const std::string& path) const {
    requireObject(j, path);
    const std::string type = string(member(j, path, "type"), at(path, "type"));
    if (type == "convex") {
      allowOnly(j, path, {"type", "vertices"});
      return vertices(member(j, path, "vertices"), at(path, "vertices"));
    }
    if (type == "box") {
      allowOnly(j, path, {"type", "size", "position", "orientation"});
      const Eigen::Vector3d size = boxSize(member(j, path, "size"), at(path, "size"));
      Pose local;
      if (j.contains("position")) local.position = vector3(j["position"], at(path, "position"));
      if (j.contains("orientation")) local.orientation = quaternion(j["orientation"], at(path, "orientation"));
      std::vector<Eigen::Vector3d> out;
      for (const auto& c : boxCorners(size)) out.push_back(local.apply(c));
      requireSolid(out, at(path, "size"));
      return out;
    }
    throw DataError(at(path, "type"), "unknown part type '" + type + "' (expected convex or box)");
  }

  GeometrySpec geometry(const json& j, const std::string& path) const {
    requireObject(j, path);
    const std::string type = string(member(j, path, "type"), at(path, "type"));
    if (type == "box") {
      allowOnly(j, path, {"type", "size"});
      const Eigen::Vector3d size = boxSize(member(j, path, "size"), at(path, "size"));
      requireSolid(boxCorners(size), at(path, "size"));
      return GeometrySpec::box(size);
    }
    if (type == "convex") {
      allowOnly(j, path, {"type", "vertices"});
      return GeometrySpec::convex(vertices(member(j, path, "vertices"), at(path, "vertices")));
    }
    if (type == "compound") {
      allowOnly(j, path, {"type", "parts"});
      const json& parts = member(j, path, "parts");
      const std::string pp = at(path, "parts");
      requireArray(parts, pp);
      if (parts.empty()) throw DataError(pp, "a compound needs at least one part");
      std::vector<std::vector<Eigen::Vector3d>> out;
      for (std::size_t i = 0; i < parts.size(); ++i) out.push_back(part(parts[i], at(pp, i)));
      return GeometrySpec::compound(std::move(out));
    }
    throw DataError(at(path, "type"), "unknown geometry type '" + type + "' (expected box, convex or compound)");
  }

  SceneObject object(const json& j, const std::string& path) const {
    requireObject(j, path);
    allowOnly(j, path, {"id", "class", "base", "geometry", "pose"});
    SceneObject o;
    o.id = string(member(j, path, "id"), at(path, "id"));
    if (o.id.empty()) throw DataError(at(path, "id"), "object id is empty");
    if (j.contains("class")) o.objectClass = string(j["class"], at(path, "class"));
    if (j.contains("base")) {
      if (!j["base"].is_boolean()) throw DataError(at(path, "base"), std::string("expected a boolean, got ") + typeName(j["base"]));
      o.base = j["base"].get<bool>();
    }
    if (j.contains("geometry")) o.geometry = geometry(j["geometry"], at(path, "geometry"));
    if (j.contains("pose")) o.pose = pose(j["pose"], at(path, "pose"));
    if (o.geometry && !o.pose) throw DataError(at(path, "pose"), "required member missing (an object with geometry needs a pose)");
    return o;
  }

  static Observation observation(const json& j, const std::string& path, const Scene& s) {
    requireObject(j, path);
    allowOnly(j, path, {"relation", "args", "p"});
    Observation o;
    const std::string rel = string(member(j, path, "relation"), at(path, "relation"));
    if (rel == "On") o.relation = SpatialRelation::On;
    else if (rel == "In") o.relation = SpatialRelation::In;
    else throw DataError(at(path, "relation"), "unknown relation '" + rel + "' (expected On or In)");
    const json& args = member(j, path, "args");
    const std::string ap = at(path, "args");
    requireArray(args, ap);
    if (args.size() != 2) throw DataError(ap, "expected 2 object ids, got " + std::to_string(args.size()));
    std::size_t idx[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string id = string(args[k], at(ap, k));
      const auto found = s.find(id);
      if (!found) throw DataError(at(ap, k), "unknown object '" + id + "'");
      idx[k] = *found;
    }
    if (idx[0] == idx[1]) throw DataError(at(ap, 1), "a relation needs two different objects");
    if (s.objects[idx[0]].base)
      throw DataError(at(ap, 0), "base object '" + s.objects[idx[0]].id + "' cannot be the first argument of a relation");
    o.trajector = idx[0];
    o.landmark = idx[1];
    const std::string pp = at(path, "p");
    o.p = number(member(j, path, "p"), pp);
    if (!(o.p >= 0.0 && o.p <= 1.0)) throw DataError(pp, "p must lie in [0, 1]");
    return o;
  }
};

}  // namespace

Scene parsePerception(const nlohmann::json& doc, const PerceptionJsonParams& params) {
  return Reader(params).scene(doc);
}

Scene parsePerceptionText(const std::string& text, const PerceptionJsonParams& params) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw DataError("/", std::string("invalid JSON: ") + e.what());
  }
  return parsePerception(doc, params);
}

Scene loadPerceptionFile(const std::string& path, const PerceptionJsonParams& params) {
  return parsePerception(readJsonFile(path, "perception file"), params);
}

}  // namespace loci
