#include "search/random_problem.h"

#include <cmath>
#include <string>
#include <utility>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"

namespace loci::search {

namespace {

double uniform(SeededRandom& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

struct RoomBuilder {
  ProblemData& d;
  SeededRandom& rng;
  std::size_t room;
  double size;

  std::size_t configuration(const std::string& id) {
    d.configurations.push_back({id, room, 0.0});
    return d.configurations.size() - 1;
  }
  // An action with c_f = size * U[lo, hi], c_s = c_f * U[0.4, 0.6].
  std::size_t action(const std::string& id, double lo, double hi, std::vector<Detection> detect) {
    const double cf = size * uniform(rng, lo, hi);
    d.actions.push_back({id, room, cf * uniform(rng, 0.4, 0.6), cf, std::move(detect), {}});
    return d.actions.size() - 1;
  }
};

void addRoom(ProblemData& d, SeededRandom& rng, std::size_t r) {
  static const char* const kinds[] = {"table", "bookcase", "shelves", "desk", "cabinet"};
  const std::string room = d.rooms[r];
  RoomBuilder b{d, rng, r, uniform(rng, 0.7, 1.5)};
  std::vector<std::size_t> pool{0, 1, 2, 3, 4};
  std::vector<std::string> landmarks, relations;
  for (std::size_t n = 1 + rng.index(3); landmarks.size() < n;) {
    const std::size_t k = rng.index(pool.size());
    const std::string kind = kinds[pool[k]];
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(k));
    landmarks.push_back(kind);
    relations.push_back(kind == "table" || kind == "desk" ? "ON" : "IN");
  }
  const std::size_t inRoom = b.configuration(d.target + " IN " + room);
  std::vector<std::size_t> onLandmark;
  for (std::size_t l = 0; l < landmarks.size(); ++l)
    onLandmark.push_back(b.configuration(d.target + " " + relations[l] + " " + landmarks[l] + " IN " + room));
  const std::string boxChain = "box " + relations[0] + " " + landmarks[0] + " IN " + room;
  const std::size_t inBox = b.configuration(d.target + " IN " + boxChain);

  std::vector<Detection> sweep{{inRoom, uniform(rng, 0.6, 0.8)}};
  for (std::size_t c : onLandmark) sweep.push_back({c, uniform(rng, 0.2, 0.4)});
  sweep.push_back({inBox, uniform(rng, 0.1, 0.2)});
  b.action("sweep " + room, 500, 900, std::move(sweep));
  std::size_t firstIndirect = 0;
  for (std::size_t l = 0; l < landmarks.size(); ++l) {
    const std::string chain = relations[l] + " " + landmarks[l] + " IN " + room;
    b.action(d.target + " " + chain + ", direct", 200, 400, {{onLandmark[l], uniform(rng, 0.5, 0.7)}});
    const std::size_t a =
        b.action(landmarks[l] + ", then " + d.target + " " + chain, 250, 450, {{onLandmark[l], uniform(rng, 0.8, 0.95)}});
    if (l == 0) firstIndirect = a;
  }
  b.action(d.target + " IN " + boxChain + ", direct", 200, 400, {{inBox, uniform(rng, 0.4, 0.6)}});
  const std::size_t indirect = b.action(landmarks[0] + ", box, then " + d.target + " IN " + boxChain, 300, 500,
                                        {{inBox, uniform(rng, 0.8, 0.95)}});
  Action& a = d.actions[indirect];
  const double f = uniform(rng, 0.4, 0.6);
  a.afterFailed.push_back({firstIndirect, a.costSuccess * f, a.costFailure * f});
}

}  // namespace

RandomProblem::RandomProblem(const Params& params) : params_(params) {
  LOCI_REQUIRE(params.rooms >= 1, "random search problem: at least one room");
  LOCI_REQUIRE(0 <= params.absentMin && params.absentMin <= params.absentMax && params.absentMax < 1,
               "random search problem: need 0 <= absentMin <= absentMax < 1");
  SeededRandom rng(params.seed);
  env_.target = "book";
  env_.start = "corridor";
  env_.stopThreshold = params.stopThreshold;
  for (std::size_t r = 0; r < params.rooms; ++r) env_.rooms.push_back("room" + std::to_string(r + 1));
  const std::size_t corridor = params.rooms;
  for (std::size_t r = 0; r < params.rooms; ++r) env_.travel.push_back({corridor, r, uniform(rng, 300, 800)});
  for (std::size_t r = 0; r + 1 < params.rooms; ++r) env_.travel.push_back({r, r + 1, uniform(rng, 200, 500)});
  for (std::size_t r = 0; r < params.rooms; ++r) addRoom(env_, rng, r);
  // Ebar: going to a room and sweeping it, averaged over the rooms (shortest paths need
  // a Problem, so one with everything absent is built first).
  env_.absent = 1;
  const Problem shape(env_);
  double sum = 0;
  for (std::size_t r = 0; r < params.rooms; ++r)
    sum += shape.travelCost(shape.startPlace(), r) + env_.actions[shape.actionsIn(r).front()].costFailure;
  env_.futureCost = sum;
}

Problem RandomProblem::draw(std::size_t k) const {
  SeededRandom rng(params_.seed ^ (0x9E3779B97F4A7C15ull * (k + 1)));
  ProblemData d = env_;
  d.absent = uniform(rng, params_.absentMin, params_.absentMax);
  double sum = 0;
  for (Configuration& c : d.configurations) sum += (c.p = -std::log(1 - rng.uniform()));
  if (!(sum > 0))  // every weight drew 0 (probability ~2^-53 each): fall back to flat
    for (Configuration& c : d.configurations) sum += (c.p = 1);
  for (Configuration& c : d.configurations) c.p *= (1 - d.absent) / sum;
  return Problem(std::move(d));
}

}  // namespace loci::search
