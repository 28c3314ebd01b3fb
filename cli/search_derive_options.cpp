#include "cli/search_commands.h"

#include "cli/map_inputs.h"
#include "cli/readable_file.h"
#include "engine/base/error.h"

namespace loci::cli {

void DeriveOptions::addOptions(CLI::App& cmd) {
  cmd.add_option("--kb", kb, "knowledge files, generic first (default: the shipped default knowledge)")
      ->check(kReadableFile);
  cmd.add_option("--target", target, "the object class searched for")->required();
  cmd.add_option("--scene", scenes, "ROOM=PERCEPTION.json: a scene perceived in a room (area<A> or a place id)")
      ->check(roomAndFileValidator());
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

std::vector<PerceivedRoom> DeriveOptions::perceivedRooms() const { return readPerceivedRooms(scenes); }

ProblemDerivationParams DeriveOptions::derivationParams() const {
  ProblemDerivationParams p = params;
  p.rooms.placeholders = !noPlaceholders;
  return p;
}

}  // namespace loci::cli
