// The instance file (docs/map-instances-json.md): places, travelled edges, door places,
// door marks, property observations and object detections, as JSON. Read into the
// update stream a MapState applies (places, then edges, door marks, observations,
// detections, in file order).
// Errors are DataError naming the JSON path, e.g. "/observations/3/label".
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/base/json_access.h"

#include "kb/default/default_knowledge.h"
#include "kb/instance/instance_knowledge.h"
#include "kb/instance/instance_update.h"

namespace loci {

// With `knowledge`, property names and values and object classes are checked too.
std::vector<InstanceUpdate> readInstanceUpdates(const nlohmann::json& j, const DefaultKnowledge* knowledge = nullptr);
// A continuation of `known` (the places a map holds already): observations, detections
// and edges may name its places, new places must have new ids, and "places" may be left out.
std::vector<InstanceUpdate> readInstanceUpdates(const nlohmann::json& j, const DefaultKnowledge* knowledge,
                                                const InstanceKnowledge* known);
// Throws FormatError when the file cannot be read or is not JSON.
std::vector<InstanceUpdate> readInstanceFile(const std::string& path, const DefaultKnowledge* knowledge = nullptr);
// The optional "edges" member of `doc` (the instance file's and the floor plan's): pairs
// [a, b] of two different places that `known` accepts; errors name /edges/i (/edges/i/0
// for an unknown place).
std::vector<std::pair<PlaceId, PlaceId>> readPlaceEdges(const json_access::Node& doc,
                                                        const std::function<bool(PlaceId)>& known);
InstanceKnowledge instanceFromUpdates(const std::vector<InstanceUpdate>& updates);
nlohmann::ordered_json instanceToJson(const InstanceKnowledge& k);

}  // namespace loci
