#include "cli/search_commands.h"

#include "cli/readable_file.h"
#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "perception/perception_json.h"

namespace loci::cli {

void DeriveOptions::addOptions(CLI::App& cmd) {
  cmd.add_option("--kb", kb, "knowledge files, generic first (default: the shipped default knowledge)")
      ->check(kReadableFile);
  cmd.add_option("--target", target, "the object class searched for")->required();
  // Checked while parsing, so a malformed value or a missing file is a usage error.
  const CLI::Validator roomAndFile(
      [](std::string& s) {
        const std::size_t eq = s.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) return "'" + s + "': expected ROOM=PERCEPTION.json";
        return ReadableFile::problem(s.substr(eq + 1));
      },
      "ROOM=FILE");
  cmd.add_option("--scene", scenes, "ROOM=PERCEPTION.json: a scene perceived in a room (area<A> or a place id)")
      ->check(roomAndFile);
  cmd.add_option("--objects", objects, "object prototypes (default: kb/default/object-prototypes.json)")
      ->check(kReadableFile);
  cmd.add_option("--start", params.start, "the room the robot starts in (area<A> or a place id)");
  cmd.add_flag("--no-placeholders", noPlaceholders, "no placeholders behind the map's frontiers");
  cmd.add_option("--views", params.views.count, "candidate views per room")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd.add_option("--cell", params.cellSize, "search grid cell size (metres)")->check(CLI::Range(0.02, 1.0))->capture_default_str();
  cmd.add_option("--stop-threshold", params.stopThreshold, "stop when every room is below this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--exploration-cost", params.explorationCost, "cost of exploring a placeholder (metres)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

KnowledgeBase DeriveOptions::knowledge() const {
  if (kb.empty()) return KnowledgeBase::load({KnowledgeBase::defaultFile()});
  return KnowledgeBase::load(kb);
}

ObjectPrototypes DeriveOptions::prototypes() const {
  return ObjectPrototypes::fromFile(objects.empty() ? ObjectPrototypes::defaultFile() : objects);
}

std::vector<PerceivedRoom> DeriveOptions::perceivedRooms() const {
  std::vector<PerceivedRoom> out;
  for (const std::string& s : scenes) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw InvalidArgument("--scene '" + s + "': expected ROOM=PERCEPTION.json");
    const std::string file = s.substr(eq + 1);
    PerceivedRoom r;
    r.room = s.substr(0, eq);
    r.source = file;
    try {
      r.scene = loadPerceptionFile(file);
    } catch (const DataError& e) {
      throw e.inFile(file);
    }
    out.push_back(std::move(r));
  }
  return out;
}

ProblemDerivationParams DeriveOptions::derivationParams() const {
  ProblemDerivationParams p = params;
  p.rooms.placeholders = !noPlaceholders;
  return p;
}

}  // namespace loci::cli
