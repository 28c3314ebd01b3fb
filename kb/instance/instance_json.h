// The instance file (docs/map-instances-json.md): places, travelled edges, door places,
// property observations and object detections, as JSON. Read into the update stream a
// MapState applies (places, then edges, observations, detections, in file order).
// Errors are DataError naming the JSON path, e.g. "/observations/3/label".
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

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
InstanceKnowledge instanceFromUpdates(const std::vector<InstanceUpdate>& updates);
nlohmann::ordered_json instanceToJson(const InstanceKnowledge& k);

}  // namespace loci
