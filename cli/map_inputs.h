// What the commands that read a map share (`loci map run`, `loci search problem`): the
// conceptual map of an instance file, updated once with all of it (the file's data
// errors name it and their JSON path; a refused update names the file), and the scenes
// perceived in its rooms (`--scene ROOM=PERCEPTION.json`).
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"
#include "search/perceived_room.h"

namespace loci::cli {

// The knowledge base must outlive the map; `report` (optional) gets the update's report.
std::unique_ptr<ConceptualMap> loadMap(const KnowledgeBase& kb, const std::string& instances,
                                       UpdateReport* report = nullptr);

// Each `--scene ROOM=PERCEPTION.json` read (a file's data errors name it); a value that
// is not ROOM=FILE is a usage error (CLI::ValidationError naming `option`).
// Checks a `--scene ROOM=PERCEPTION.json` value while parsing, so that a malformed value
// or an unreadable file is a usage error (docs/cli.md).
CLI::Validator roomAndFileValidator();

std::vector<PerceivedRoom> readPerceivedRooms(const std::vector<std::string>& specs,
                                              const std::string& option = "--scene");

}  // namespace loci::cli
