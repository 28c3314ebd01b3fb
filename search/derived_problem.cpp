#include "search/derived_problem.h"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace loci {

void DerivedProblem::print(std::ostream& os) const {
  const search::Problem& p = problem;
  os << "find " << p.target() << " from " << p.placeName(p.startPlace()) << ": " << p.numRooms() << " rooms, "
     << p.numConfigurations() << " configurations, " << p.numActions() << " actions, P(absent) " << p.absent()
     << "\n";
  os << std::left << std::setw(16) << "room" << std::setw(30) << "category (MAP)" << std::right << std::setw(10)
     << "P(target)" << std::setw(10) << "P(room)" << "  landmarks\n";
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    const DerivedRoom& d = rooms[r];
    double mass = 0;
    for (std::size_t c : p.configurationsIn(r)) mass += p.configuration(c).p;
    const std::vector<double>& b = d.room.categoryBelief;
    std::ostringstream category;
    if (!b.empty()) {
      const auto best = static_cast<std::size_t>(std::max_element(b.begin(), b.end()) - b.begin());
      category << (best < categories.size() ? categories[best] : std::to_string(best)) << " " << std::fixed
               << std::setprecision(2) << b[best] << (d.room.placeholder() ? " (unexplored)" : "");
    }
    os << std::left << std::setw(16) << d.room.id << std::setw(30) << category.str() << std::right << std::fixed
       << std::setprecision(4) << std::setw(10) << d.targetPresence << std::setw(10) << mass << std::defaultfloat
       << std::setprecision(6) << "  ";
    for (std::size_t l = 0; l < d.landmarks.size(); ++l) os << (l ? ", " : "") << d.landmarks[l];
    os << (d.perceived ? " (perceived)" : "") << "\n";
  }
  for (const std::string& n : notes) os << "note: " << n << "\n";
}

}  // namespace loci
