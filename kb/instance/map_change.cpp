#include "kb/instance/map_change.h"

#include <algorithm>
#include <ostream>

namespace loci {

namespace {
void list(std::ostream& os, const char* label, const std::vector<AreaId>& ids) {
  if (ids.empty()) return;
  os << label << ":";
  for (AreaId a : ids) os << " " << a;
  os << "\n";
}
void pairs(std::ostream& os, const char* label, const std::vector<std::pair<AreaId, AreaId>>& ps) {
  if (ps.empty()) return;
  os << label << ":";
  for (const auto& [a, b] : ps) os << " " << a << "-" << b;
  os << "\n";
}
}  // namespace

bool MapChange::empty() const {
  return created.empty() && removed.empty() && merged.empty() && split.empty() && placesChanged.empty() &&
         evidenceChanged.empty() && linksAdded.empty() && linksRemoved.empty();
}

std::vector<AreaId> MapChange::dirtyAreas() const {
  std::vector<AreaId> out = created;
  out.insert(out.end(), placesChanged.begin(), placesChanged.end());
  out.insert(out.end(), evidenceChanged.begin(), evidenceChanged.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void MapChange::print(std::ostream& os) const {
  list(os, "created", created);
  list(os, "removed", removed);
  for (const auto& m : merged) {
    os << "merged into " << m.into << ":";
    for (AreaId a : m.from) os << " " << a;
    os << "\n";
  }
  for (const auto& s : split) {
    os << "split " << s.from << " into:";
    for (AreaId a : s.into) os << " " << a;
    os << "\n";
  }
  list(os, "places changed", placesChanged);
  list(os, "evidence changed", evidenceChanged);
  pairs(os, "doors added", linksAdded);
  pairs(os, "doors removed", linksRemoved);
}

bool MapChange::equals(const MapChange& o) const {
  if (merged.size() != o.merged.size() || split.size() != o.split.size()) return false;
  for (std::size_t i = 0; i < merged.size(); ++i)
    if (merged[i].into != o.merged[i].into || merged[i].from != o.merged[i].from) return false;
  for (std::size_t i = 0; i < split.size(); ++i)
    if (split[i].from != o.split[i].from || split[i].into != o.split[i].into) return false;
  return created == o.created && removed == o.removed && placesChanged == o.placesChanged &&
         evidenceChanged == o.evidenceChanged && linksAdded == o.linksAdded && linksRemoved == o.linksRemoved;
}

std::ostream& operator<<(std::ostream& os, const MapChange& c) {
  c.print(os);
  return os;
}

}  // namespace loci
