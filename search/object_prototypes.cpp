#include "search/object_prototypes.h"

#include "engine/base/data_files.h"
#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "perception/perception_json.h"

namespace loci {

ObjectPrototypes ObjectPrototypes::fromScene(const Scene& scene) {
  ObjectPrototypes out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& s = scene.objects[i];
    const std::string path = "/objects/" + std::to_string(i);
    if (s.objectClass.empty()) throw DataError(path, "a prototype needs a class");
    if (!s.hasShape()) throw DataError(path, "the prototype of '" + s.objectClass + "' needs a geometry");
    ChainObject o;
    o.id = s.objectClass;
    o.geometry = *s.geometry;
    o.orientation = s.pose->orientation;
    o.placement = s.base ? RoomPlacement::floor() : RoomPlacement::anywhere();
    if (!out.byClass_.emplace(s.objectClass, std::move(o)).second)
      throw DataError(path + "/class", "a second prototype of class '" + s.objectClass + "'");
  }
  return out;
}

ObjectPrototypes ObjectPrototypes::fromFile(const std::string& path) {
  try {
    return fromScene(parsePerception(readJsonFile(path, "object prototypes")));
  } catch (const DataError& e) {
    throw e.inFile(path);
  }
}

std::string ObjectPrototypes::defaultFile() { return DataFiles::find("kb/default/object-prototypes.json"); }

std::vector<std::string> ObjectPrototypes::classes() const {
  std::vector<std::string> out;
  for (const auto& [c, o] : byClass_) out.push_back(c);
  return out;
}

ChainObject ObjectPrototypes::object(const std::string& objectClass, const std::string& id) const {
  const auto it = byClass_.find(objectClass);
  LOCI_REQUIRE(it != byClass_.end(), "no object prototype of class '" + objectClass + "'");
  ChainObject o = it->second;
  o.id = id;
  return o;
}

}  // namespace loci
