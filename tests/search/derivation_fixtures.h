// A small knowledge base, maps and object prototypes for the tests of problem
// derivation (search/problem_derivation.h): a hallway, an office off it and a frontier,
// coarse grids and few views so that a derivation takes well under a second.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "kb/default/knowledge_base.h"
#include "kb/instance/instance_json.h"
#include "map/conceptual_map.h"
#include "search/object_prototypes.h"
#include "search/problem_derivation.h"
#include "tests/search/search_fixtures.h"

namespace loci::testing {

// Categories hallway, office, bathroom; book, table and box with Poisson presences;
// book ON table 0.4, IN box 0.3, box ON table 0.5. `officeNextToHallway` is phi(hallway,
// office) (phi(hallway, bathroom) is 1.2 minus it).
inline std::string searchKnowledgeYaml(double officeNextToHallway = 1.0) {
  return R"(
categories: [hallway, office, bathroom]
connectivity:
  default: 0.1
  hallway: {hallway: 0.5, office: )" +
         std::to_string(officeNextToHallway) + ", bathroom: " + std::to_string(1.2 - officeNextToHallway) + R"(}
properties:
  appearance:
    values: [hallway, office, bathroom]
    given:
      hallway: {mode: hallway, p: 0.8}
      office: {mode: office, p: 0.8}
      bathroom: {mode: bathroom, p: 0.8}
objects:
  default_presence: 0.1
  classes:
    book: {given: {hallway: 0.0, office: 0.8, bathroom: 0.05}}
    table: {given: {hallway: 0.3, office: 0.9, bathroom: 0.05}}
    box: {given: {hallway: 0.2, office: 0.5, bathroom: 0.1}}
detectors:
  default: {true_positive: 0.8, true_negative: 0.8}
relations:
  book: {on: {table: 0.4}, in: {box: 0.3}}
  box: {on: {table: 0.5}}
)";
}

inline KnowledgeBase searchKnowledge(double officeNextToHallway = 1.0) {
  return KnowledgeBase::fromTexts({{"search.yaml", searchKnowledgeYaml(officeNextToHallway)}});
}

// Hallway places 1, 2 (y = 0); door 3 to the room of places 4, 5; door 6 off place 1
// (a frontier). The room looks like `roomLooks` (appearance label, confidence 0.9).
inline nlohmann::json searchMapJson(const std::string& roomLooks = "office") {
  return nlohmann::json::parse(R"({
    "places": [{"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 2, "y": 0}, {"id": 3, "x": 2, "y": 1.5, "door": true},
               {"id": 4, "x": 1.5, "y": 3}, {"id": 5, "x": 3, "y": 3}, {"id": 6, "x": 0, "y": -1.5, "door": true}],
    "edges": [[1, 2], [2, 3], [3, 4], [4, 5], [1, 6]],
    "observations": [{"place": 1, "property": "appearance", "label": "hallway", "confidence": 0.9},
                     {"place": 4, "property": "appearance", "label": ")" +
                               roomLooks + R"(", "confidence": 0.9}]})");
}

inline std::unique_ptr<ConceptualMap> searchMap(const KnowledgeBase& kb, const nlohmann::json& doc = searchMapJson()) {
  auto map = std::make_unique<ConceptualMap>(kb.knowledge());
  map->applyAll(readInstanceUpdates(doc, &kb.knowledge()));
  return map;
}

inline ObjectPrototypes searchPrototypes() {
  Scene s;
  const auto add = [&](const std::string& cls, const GeometrySpec& g, bool base) {
    SceneObject o;
    o.id = cls;
    o.objectClass = cls;
    o.base = base;
    o.geometry = g;
    o.pose = Pose();
    s.objects.push_back(o);
  };
  add("book", GeometrySpec::box({0.2, 0.15, 0.04}), false);
  add("table", GeometrySpec::box({0.8, 0.6, 0.7}), true);
  add("box", openBox(0.3, 0.15), false);
  return ObjectPrototypes::fromScene(s);
}

// Coarse and quick.
inline ProblemDerivationParams quickDerivation() {
  ProblemDerivationParams p;
  p.cellSize = 0.2;
  p.views.count = 40;
  p.rooms.placeholderWidth = 3.0;
  p.rooms.placeholderDepth = 3.0;
  p.explorationCost = 2.0;
  return p;
}

}  // namespace loci::testing
