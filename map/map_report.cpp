#include "map/map_report.h"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace loci {

MapReport MapReport::of(const ConceptualMap& m, const AreaTruthSource& truth, std::vector<double> updateMs) {
  MapReport r;
  const DefaultKnowledge& k = m.knowledge();
  r.categories = k.categories();
  for (const auto& o : k.objectClasses()) r.objectClasses.push_back(o.name());
  r.updateMs = std::move(updateMs);
  MapLabelling labels = m.mapLabelling();
  r.labelling = labels;
  r.labelling.category.clear();
  std::size_t withTruth = 0, correct = 0;
  for (AreaId a : m.areas()) {
    AreaBelief b;
    b.id = a;
    b.category = m.categoryBelief(a);
    b.map = labels.category.at(a);
    for (const auto& o : r.objectClasses) b.counts.push_back(m.countBelief(a, o));
    if (truth) {
      if (const auto t = truth(m.state().segmentation().area(a).places)) {
        b.room = t->room;
        b.truth = k.categoryIndex(t->category);
      }
    }
    if (b.truth) {
      ++withTruth;
      if (*b.truth == b.map) ++correct;
    }
    r.areas.push_back(std::move(b));
  }
  if (withTruth > 0) r.accuracy = static_cast<double>(correct) / static_cast<double>(withTruth);
  return r;
}

double MapReport::medianUpdateMs() const {
  if (updateMs.empty()) return 0.0;
  std::vector<double> s = updateMs;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

double MapReport::maxUpdateMs() const {
  return updateMs.empty() ? 0.0 : *std::max_element(updateMs.begin(), updateMs.end());
}

nlohmann::ordered_json MapReport::toJson() const {
  nlohmann::ordered_json j;
  j["areas"] = nlohmann::ordered_json::array();
  for (const AreaBelief& b : areas) {
    nlohmann::ordered_json a;
    a["id"] = b.id;
    nlohmann::ordered_json cat = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < categories.size(); ++c) cat[categories[c]] = b.category[c];
    a["category"] = cat;
    a["map"] = categories.at(b.map);
    a["truth"] = b.truth ? nlohmann::ordered_json(categories.at(*b.truth)) : nlohmann::ordered_json(nullptr);
    a["room"] = b.room ? nlohmann::ordered_json(*b.room) : nlohmann::ordered_json(nullptr);
    a["p_map"] = b.category.at(b.map);
    nlohmann::ordered_json objs = nlohmann::ordered_json::object();
    for (std::size_t o = 0; o < objectClasses.size(); ++o)
      objs[objectClasses[o]] = {{"count", b.counts[o]}, {"present", 1.0 - b.counts[o].at(0)}};
    a["objects"] = objs;
    j["areas"].push_back(a);
  }
  j["accuracy"] = accuracy ? nlohmann::ordered_json(*accuracy) : nlohmann::ordered_json(nullptr);
  j["update_ms"] = {{"median", medianUpdateMs()}, {"max", maxUpdateMs()}, {"count", updateMs.size()}};
  j["map_labelling"] = {{"method", labelling.method},
                        {"certified", labelling.exact},
                        {"gap", labelling.gap},
                        {"stop_reason", toString(labelling.stop)}};
  return j;
}

void MapReport::print(std::ostream& os) const {
  os << std::left << std::setw(8) << "area" << std::setw(8) << "room" << std::setw(18) << "truth" << std::setw(18)
     << "MAP" << "P(MAP)\n";
  for (const AreaBelief& b : areas) {
    std::ostringstream p;
    p << std::fixed << std::setprecision(3) << b.category.at(b.map);
    const std::string mark = b.truth ? (*b.truth == b.map ? "" : "  x") : "";
    os << std::setw(8) << b.id << std::setw(8) << (b.room ? *b.room : "-") << std::setw(18)
       << (b.truth ? categories.at(*b.truth) : "-") << std::setw(18) << categories.at(b.map) << p.str() << mark
       << "\n";
  }
  os << std::right;
  // For planners: P(at least one object of each class) per area.
  if (!objectClasses.empty()) {
    os << "P(at least one object):\n" << std::left << std::setw(8) << "area" << std::right;
    for (const auto& c : objectClasses) os << std::setw(12) << c;
    os << "\n";
    for (const AreaBelief& b : areas) {
      os << std::left << std::setw(8) << b.id << std::right << std::fixed << std::setprecision(3);
      for (const auto& counts : b.counts) os << std::setw(12) << 1.0 - counts.at(0);
      os << "\n";
    }
  }
  if (accuracy) {
    std::size_t n = 0;
    for (const AreaBelief& b : areas) n += b.truth ? 1 : 0;
    os << "accuracy: " << std::fixed << std::setprecision(3) << *accuracy << " ("
       << static_cast<std::size_t>(*accuracy * static_cast<double>(n) + 0.5) << " of " << n << " areas)\n";
  }
  if (!updateMs.empty())
    os << "update latency: median " << std::fixed << std::setprecision(3) << medianUpdateMs() << " ms, max "
       << maxUpdateMs() << " ms over " << updateMs.size() << " updates\n";
  os << "MAP labelling: ";
  if (labelling.method == "jt")
    os << "junction tree (exact)\n";
  else
    os << "TRW-S, " << (labelling.exact ? "certified optimal" : "not certified") << " (gap " << std::scientific
       << std::setprecision(2) << labelling.gap << std::defaultfloat << ", " << toString(labelling.stop) << ")\n";
}

}  // namespace loci
