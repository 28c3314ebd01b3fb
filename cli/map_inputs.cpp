#include "cli/map_inputs.h"

#include "cli/readable_file.h"
#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "kb/instance/instance_json.h"
#include "perception/perception_json.h"

#include <CLI/CLI.hpp>

namespace loci::cli {

std::unique_ptr<ConceptualMap> loadMap(const KnowledgeBase& kb, const std::string& instances, UpdateReport* report) {
  std::vector<InstanceUpdate> updates;
  try {
    updates = readInstanceFile(instances, &kb.knowledge());
  } catch (const DataError& e) {
    throw e.file().empty() ? e.inFile(instances) : e;  // a repeated key names the file already
  }
  auto map = std::make_unique<ConceptualMap>(kb.knowledge());
  try {
    const UpdateReport u = map->applyAll(updates);
    if (report) *report = u;
  } catch (const InvalidArgument& e) {
    throw Error(instances + ": " + e.what());
  }
  return map;
}

CLI::Validator roomAndFileValidator() {
  return CLI::Validator(
      [](std::string& s) {
        const std::size_t eq = s.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) return "'" + s + "': expected ROOM=PERCEPTION.json";
        return ReadableFile::problem(s.substr(eq + 1));
      },
      "ROOM=FILE");
}

std::vector<PerceivedRoom> readPerceivedRooms(const std::vector<std::string>& specs, const std::string& option) {
  std::vector<PerceivedRoom> out;
  for (const std::string& s : specs) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw CLI::ValidationError(option, "'" + s + "': expected ROOM=PERCEPTION.json (ROOM: area<A> or a place id)");
    const std::string file = s.substr(eq + 1);
    PerceivedRoom r;
    r.room = s.substr(0, eq);
    r.source = file;
    try {
      r.scene = loadPerceptionFile(file);
    } catch (const DataError& e) {
      throw e.file().empty() ? e.inFile(file) : e;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace loci::cli
