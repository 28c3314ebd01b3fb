// The beliefs of a conceptual map in the form the CLI prints them: per area its category
// distribution, the MAP label (from ConceptualMap::mapLabelling) with its marginal
// probability, the ground truth when one is known (map/area_truth.h: the category of the
// room holding most of the area's places), and over the areas with a truth the accuracy
// of the MAP labels; with the update latencies of the run. JSON (the CLI's --json form):
//   { "areas": [ { "id": 3, "category": { "hallway": 0.9, ... }, "map": "hallway",
//                  "truth": "hallway" | null, "room": "H1" | null, "p_map": 0.9,
//                  "objects": { "computer": { "count": [..], "present": p }, ... } } ],
//     "accuracy": 0.875 | null, "update_ms": { "median": .., "max": .., "count": n },
//     "map_labelling": { "method": "jt" | "trws", "certified": true, "gap": 0.0,
//                        "stop_reason": "exact" | "converged" | ... } }
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "map/area_truth.h"
#include "map/conceptual_map.h"

namespace loci {

struct AreaBelief {
  AreaId id = 0;
  std::vector<double> category;  // over the knowledge's categories
  std::size_t map = 0;           // MAP category index
  std::optional<std::string> room;
  std::optional<std::size_t> truth;
  std::vector<std::vector<double>> counts;  // per object class
};

struct MapReport {
  std::vector<std::string> categories;
  std::vector<std::string> objectClasses;
  std::vector<AreaBelief> areas;
  std::optional<double> accuracy;
  std::vector<double> updateMs;
  MapLabelling labelling;  // how the MAP labels were found; `category` left empty

  // `truth` (optional: may be empty) gives the ground truth.
  static MapReport of(const ConceptualMap& m, const AreaTruthSource& truth, std::vector<double> updateMs);
  double medianUpdateMs() const;
  double maxUpdateMs() const;
  nlohmann::ordered_json toJson() const;
  // A table: area, room, truth, MAP with its probability, then the accuracy and latency.
  void print(std::ostream& os) const;
};

}  // namespace loci
