// The shapes object search assumes for classes it has not perceived: one prototype per
// object class (a book, a table, a bookcase), read from a perception JSON document
// (docs/perception-json.md; the shipped one is kb/default/object-prototypes.json).
// Each object of the document is the prototype of its `class`: its geometry and its
// pose's orientation (the position is ignored); a base object stands on the floor of a
// room when nothing else places it (RoomPlacement::Floor), any other object may be
// anywhere in the room (RoomPlacement::Anywhere).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "perception/scene.h"
#include "search/search_configuration.h"

namespace loci {

class ObjectPrototypes {
 public:
  ObjectPrototypes() = default;
  // Throws DataError (path /objects/i/...) for an object without class or geometry, or
  // a class given twice.
  static ObjectPrototypes fromScene(const Scene& scene);
  // DataError paths are prefixed with the file name ("objects.json:/objects/2/class").
  static ObjectPrototypes fromFile(const std::string& path);
  // The shipped prototypes (DataFiles: kb/default/object-prototypes.json).
  static std::string defaultFile();

  bool has(const std::string& objectClass) const { return byClass_.count(objectClass) > 0; }
  std::vector<std::string> classes() const;  // sorted
  // An unlocated object `id` of the class. Throws InvalidArgument for an unknown class.
  ChainObject object(const std::string& objectClass, const std::string& id) const;

 private:
  std::map<std::string, ChainObject> byClass_;
};

}  // namespace loci
