#include "search/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"

namespace loci::search {

namespace {

using Json = nlohmann::json;
using json_access::Node;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A JSON path with an object key appended, escaped as a JSON pointer ("a/b" -> "a~1b").
std::string keyPath(const std::string& path, const std::string& key) {
  return (Json::json_pointer(path) / key).to_string();
}

// JSON paths for the checks after reading: an array element, an object member.
std::string at(const std::string& path, std::size_t i) { return path + "/" + std::to_string(i); }
std::string at(const std::string& path, const std::string& key) { return keyPath(path, key); }

// name -> index; a repeated or empty name is a DataError at prefix/i[/suffix].
std::map<std::string, std::size_t> uniqueIndex(const std::vector<std::string>& names, const std::string& prefix,
                                               const std::string& suffix, const std::string& what) {
  std::map<std::string, std::size_t> out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string p = at(prefix, i) + suffix;
    if (names[i].empty()) throw DataError(p, "empty " + what + " id");
    if (!out.emplace(names[i], i).second)
      throw DataError(p, "duplicate " + what + " '" + names[i] + "' (first at " + at(prefix, out[names[i]]) + ")");
  }
  return out;
}

template <class T>
std::vector<std::string> idsOf(const std::vector<T>& items) {
  std::vector<std::string> ids;
  for (const auto& x : items) ids.push_back(x.id);
  return ids;
}

void requireCost(double v, const std::string& path) {
  if (!std::isfinite(v)) throw DataError(path, "expected a finite cost");
  if (v < 0) throw DataError(path, "negative cost " + std::to_string(v));
}

void requireProbability(double v, const std::string& path) {
  if (!std::isfinite(v) || v < 0 || v > 1) throw DataError(path, "probability " + std::to_string(v) + " is outside [0, 1]");
}

std::size_t lookup(const std::map<std::string, std::size_t>& index, const std::string& name, const std::string& path,
                   const std::string& what) {
  const auto it = index.find(name);
  if (it == index.end()) throw DataError(path, "unknown " + what + " '" + name + "'");
  return it->second;
}

}  // namespace

Problem::Problem(ProblemData data) : data_(std::move(data)) {
  validate();
  index();
  // Reachability needs the shortest paths: a room with actions must be reachable.
  for (std::size_t a = 0; a < data_.actions.size(); ++a) {
    const std::size_t r = data_.actions[a].room;
    if (!std::isfinite(travelCost(startPlace_, r)))
      throw DataError(at(at("/actions", a), "room"), "room '" + data_.rooms[r] + "' has no travel path from the start '" +
                                                         data_.start + "' (see /travel)");
  }
}

void Problem::validate() const {
  const ProblemData& d = data_;
  if (d.target.empty()) throw DataError("/target", "expected a non-empty string");
  if (d.start.empty()) throw DataError("/start", "expected a non-empty string");
  if (d.rooms.empty()) throw DataError("/rooms", "a problem needs at least one room");
  const auto roomIds = uniqueIndex(d.rooms, "/rooms", "", "room");
  const std::size_t places = d.rooms.size() + (roomIds.count(d.start) ? 0 : 1);
  const auto placeName = [&](std::size_t p) { return p < d.rooms.size() ? d.rooms[p] : d.start; };

  std::map<std::pair<std::size_t, std::size_t>, std::size_t> pairs;
  for (std::size_t k = 0; k < d.travel.size(); ++k) {
    const TravelLeg& t = d.travel[k];
    const std::string p = at("/travel", k);
    if (t.a >= places || t.b >= places) throw DataError(p, "unknown place index");
    if (t.a == t.b) throw DataError(p, "a travel pair needs two different places");
    requireCost(t.cost, at(p, 2));
    const auto key = std::minmax(t.a, t.b);
    const auto [it, fresh] = pairs.emplace(key, k);
    if (!fresh) {
      const bool same = d.travel[it->second].cost == t.cost;
      throw DataError(p, "the pair '" + placeName(t.a) + "'-'" + placeName(t.b) + "' is listed twice (first at " +
                             at("/travel", it->second) + (same ? ")" : ", with a different cost)"));
    }
  }
  requireProbability(d.absent, "/absent");
  requireProbability(d.stopThreshold, "/stop_threshold");
  requireCost(d.futureCost, "/future_cost");

  uniqueIndex(idsOf(d.configurations), "/configurations", "/id", "configuration");
  double sum = d.absent;
  for (std::size_t c = 0; c < d.configurations.size(); ++c) {
    const Configuration& x = d.configurations[c];
    const std::string p = at("/configurations", c);
    if (x.room >= d.rooms.size()) throw DataError(at(p, "room"), "unknown room index");
    requireProbability(x.p, at(p, "p"));
    sum += x.p;
  }
  if (!(std::abs(sum - 1) <= kProbabilitySumTolerance))
    throw DataError("/configurations", "the configuration probabilities and absent sum to " + std::to_string(sum) +
                                           ", not 1 (within 1e-9)");

  uniqueIndex(idsOf(d.actions), "/actions", "/id", "action");
  for (std::size_t a = 0; a < d.actions.size(); ++a) {
    const Action& x = d.actions[a];
    const std::string p = at("/actions", a);
    if (x.room >= d.rooms.size()) throw DataError(at(p, "room"), "unknown room index");
    requireCost(x.costSuccess, at(p, "cost_success"));
    requireCost(x.costFailure, at(p, "cost_failure"));
    for (std::size_t i = 0; i < x.detect.size(); ++i) {
      const Detection& e = x.detect[i];
      if (e.configuration >= d.configurations.size()) throw DataError(at(p, "detect"), "unknown configuration index");
      const Configuration& c = d.configurations[e.configuration];
      const std::string q = keyPath(at(p, "detect"), c.id);
      if (i > 0 && x.detect[i - 1].configuration >= e.configuration)
        throw DataError(q, "detections must list each configuration once, in configuration order");
      requireProbability(e.p, q);
      if (c.room != x.room)
        throw DataError(q, "the configuration is in room '" + d.rooms[c.room] + "', the action in '" + d.rooms[x.room] + "'");
    }
    std::set<std::size_t> seen;
    for (std::size_t k = 0; k < x.afterFailed.size(); ++k) {
      const CostAfterFailure& f = x.afterFailed[k];
      const std::string q = at(at(p, "after_failed"), k);
      if (f.action >= d.actions.size()) throw DataError(at(q, "action"), "unknown action index");
      if (f.action == a) throw DataError(at(q, "action"), "an action cannot follow itself");
      if (d.actions[f.action].room != x.room)
        throw DataError(at(q, "action"), "action '" + d.actions[f.action].id + "' is in another room");
      if (!seen.insert(f.action).second)
        throw DataError(at(q, "action"), "action '" + d.actions[f.action].id + "' is listed twice");
      requireCost(f.costSuccess, at(q, "cost_success"));
      requireCost(f.costFailure, at(q, "cost_failure"));
    }
  }
}

void Problem::index() {
  const std::size_t R = data_.rooms.size();
  const auto s = findRoom(data_.start);
  numPlaces_ = R + (s ? 0 : 1);
  startPlace_ = s ? *s : R;
  // Floyd-Warshall over the listed pairs: travel goes along the cheapest path.
  const std::size_t P = numPlaces_;
  travel_.assign(P * P, kInf);
  for (std::size_t p = 0; p < P; ++p) travel_[p * P + p] = 0;
  for (const TravelLeg& t : data_.travel) {
    travel_[t.a * P + t.b] = std::min(travel_[t.a * P + t.b], t.cost);
    travel_[t.b * P + t.a] = travel_[t.a * P + t.b];
  }
  for (std::size_t k = 0; k < P; ++k)
    for (std::size_t i = 0; i < P; ++i)
      for (std::size_t j = 0; j < P; ++j)
        travel_[i * P + j] = std::min(travel_[i * P + j], travel_[i * P + k] + travel_[k * P + j]);
  roomConfigurations_.assign(R, {});
  roomActions_.assign(R, {});
  for (std::size_t c = 0; c < data_.configurations.size(); ++c)
    roomConfigurations_[data_.configurations[c].room].push_back(c);
  for (std::size_t a = 0; a < data_.actions.size(); ++a) roomActions_[data_.actions[a].room].push_back(a);
  for (const Action& a : data_.actions) {
    const auto at = [](std::size_t n) { return static_cast<std::uint32_t>(n); };
    packed_.push_back({a.room, a.costSuccess, a.costFailure, at(packedDetect_.size()),
                       at(packedDetect_.size() + a.detect.size()), at(packedAfter_.size()),
                       at(packedAfter_.size() + a.afterFailed.size())});
    packedDetect_.insert(packedDetect_.end(), a.detect.begin(), a.detect.end());
    packedAfter_.insert(packedAfter_.end(), a.afterFailed.begin(), a.afterFailed.end());
  }
}

Problem Problem::fromJson(const Json& j) {
  const Node doc(j);
  doc.allowKeys({"target", "start", "rooms", "travel", "absent", "stop_threshold", "future_cost", "configurations",
                 "actions"});
  ProblemData d;
  d.target = doc["target"].string();
  d.start = doc["start"].string();
  for (const Node& r : doc["rooms"].elements()) d.rooms.push_back(r.string());
  std::map<std::string, std::size_t> places = uniqueIndex(d.rooms, "/rooms", "", "room");
  const std::map<std::string, std::size_t> roomIds = places;
  places.emplace(d.start, d.rooms.size());

  for (const Node& t : doc["travel"].elements()) {
    if (!t.json().is_array() || t.json().size() != 3) throw DataError(t.path(), "a travel pair is [place, place, cost]");
    const std::vector<Node> e = t.elements(3);
    const std::size_t a = lookup(places, e[0].string(), e[0].path(), "place (not the start or a room)");
    const std::size_t b = lookup(places, e[1].string(), e[1].path(), "place (not the start or a room)");
    d.travel.push_back({a, b, e[2].number()});
  }
  d.absent = doc["absent"].number();
  d.stopThreshold = doc["stop_threshold"].number();
  d.futureCost = doc["future_cost"].number();

  for (const Node& c : doc["configurations"].elements()) {
    c.allowKeys({"id", "room", "p"});
    Configuration x;
    x.id = c["id"].string();
    x.room = lookup(roomIds, c["room"].string(), c["room"].path(), "room");
    x.p = c["p"].number();
    d.configurations.push_back(std::move(x));
  }
  const auto configIds = uniqueIndex(idsOf(d.configurations), "/configurations", "/id", "configuration");

  const std::vector<Node> actions = doc["actions"].elements();
  for (const Node& a : actions) {
    a.allowKeys({"id", "room", "cost_success", "cost_failure", "detect", "after_failed"});
    Action x;
    x.id = a["id"].string();
    x.room = lookup(roomIds, a["room"].string(), a["room"].path(), "room");
    x.costSuccess = a["cost_success"].number();
    x.costFailure = a["cost_failure"].number();
    for (const auto& [key, value] : a["detect"].members())
      x.detect.push_back({lookup(configIds, key, value.path(), "configuration"), value.number()});
    std::sort(x.detect.begin(), x.detect.end(),
              [](const Detection& l, const Detection& r) { return l.configuration < r.configuration; });
    d.actions.push_back(std::move(x));
  }
  // after_failed names actions, so it is read once every action id is known.
  const auto actionIds = uniqueIndex(idsOf(d.actions), "/actions", "/id", "action");
  for (std::size_t a = 0; a < actions.size(); ++a) {
    const auto after = actions[a].find("after_failed");
    if (!after) continue;
    for (const Node& f : after->elements()) {
      f.allowKeys({"action", "cost_success", "cost_failure"});
      CostAfterFailure x;
      x.action = lookup(actionIds, f["action"].string(), f["action"].path(), "action");
      x.costSuccess = f["cost_success"].number();
      x.costFailure = f["cost_failure"].number();
      d.actions[a].afterFailed.push_back(x);
    }
  }
  return Problem(std::move(d));
}

Problem Problem::fromJsonText(const std::string& text, const std::string& name) {
  return fromJson(parseJsonText(text, name, "search problem"));
}

Problem Problem::fromFile(const std::string& path) {
  const Json doc = readJsonFile(path, "search problem");
  try {
    return fromJson(doc);
  } catch (const DataError& e) {
    throw DataError(path + ":" + e.path(), std::string(e.what()).substr(e.path().size() + 2));
  }
}

nlohmann::ordered_json Problem::toJson() const {
  using OJ = nlohmann::ordered_json;
  OJ j;
  j["target"] = data_.target;
  j["start"] = data_.start;
  j["rooms"] = data_.rooms;
  j["travel"] = OJ::array();
  for (const TravelLeg& t : data_.travel) j["travel"].push_back(OJ::array({placeName(t.a), placeName(t.b), t.cost}));
  j["absent"] = data_.absent;
  j["stop_threshold"] = data_.stopThreshold;
  j["future_cost"] = data_.futureCost;
  j["configurations"] = OJ::array();
  for (const Configuration& c : data_.configurations)
    j["configurations"].push_back(OJ{{"id", c.id}, {"room", data_.rooms[c.room]}, {"p", c.p}});
  j["actions"] = OJ::array();
  for (const Action& a : data_.actions) {
    OJ x{{"id", a.id}, {"room", data_.rooms[a.room]}, {"cost_success", a.costSuccess}, {"cost_failure", a.costFailure}};
    x["detect"] = OJ::object();
    for (const Detection& e : a.detect) x["detect"][data_.configurations[e.configuration].id] = e.p;
    if (!a.afterFailed.empty()) {
      x["after_failed"] = OJ::array();
      for (const CostAfterFailure& f : a.afterFailed)
        x["after_failed"].push_back(OJ{{"action", data_.actions[f.action].id},
                                       {"cost_success", f.costSuccess},
                                       {"cost_failure", f.costFailure}});
    }
    j["actions"].push_back(std::move(x));
  }
  return j;
}

const std::string& Problem::placeName(std::size_t place) const {
  LOCI_REQUIRE(place < numPlaces_, "search problem: no place " + std::to_string(place));
  return place < data_.rooms.size() ? data_.rooms[place] : data_.start;
}

std::optional<std::size_t> Problem::findConfiguration(const std::string& id) const {
  for (std::size_t c = 0; c < data_.configurations.size(); ++c)
    if (data_.configurations[c].id == id) return c;
  return std::nullopt;
}

std::optional<std::size_t> Problem::findAction(const std::string& id) const {
  for (std::size_t a = 0; a < data_.actions.size(); ++a)
    if (data_.actions[a].id == id) return a;
  return std::nullopt;
}

std::optional<std::size_t> Problem::findRoom(const std::string& id) const {
  for (std::size_t r = 0; r < data_.rooms.size(); ++r)
    if (data_.rooms[r] == id) return r;
  return std::nullopt;
}

std::size_t Problem::actionIndex(const std::string& id) const {
  const auto a = findAction(id);
  if (!a) throw InvalidArgument("search problem: no action '" + id + "'");
  return *a;
}

void Problem::print(std::ostream& os) const {
  os << "search problem: find " << data_.target << " from " << data_.start << ", " << numRooms() << " rooms, "
     << numConfigurations() << " configurations, " << numActions() << " actions; absent " << data_.absent
     << ", stop below " << data_.stopThreshold << ", future cost " << data_.futureCost << "\n";
  for (std::size_t r = 0; r < numRooms(); ++r) {
    os << "  " << data_.rooms[r] << " (travel from start " << travelCost(startPlace_, r) << ")\n";
    for (std::size_t c : roomConfigurations_[r])
      os << "    configuration " << data_.configurations[c].id << ": p = " << data_.configurations[c].p << "\n";
    for (std::size_t a : roomActions_[r])
      os << "    action " << data_.actions[a].id << ": cost " << data_.actions[a].costSuccess << " / "
         << data_.actions[a].costFailure << ", " << data_.actions[a].detect.size() << " detections\n";
  }
}

bool Problem::equals(const Problem& o, double tol) const {
  const ProblemData &a = data_, &b = o.data_;
  const auto near = [tol](double x, double y) { return std::abs(x - y) <= tol; };
  if (a.target != b.target || a.start != b.start || a.rooms != b.rooms || a.travel.size() != b.travel.size() ||
      !near(a.absent, b.absent) || !near(a.stopThreshold, b.stopThreshold) || !near(a.futureCost, b.futureCost) ||
      a.configurations.size() != b.configurations.size() || a.actions.size() != b.actions.size())
    return false;
  for (std::size_t k = 0; k < a.travel.size(); ++k)
    if (a.travel[k].a != b.travel[k].a || a.travel[k].b != b.travel[k].b || !near(a.travel[k].cost, b.travel[k].cost))
      return false;
  for (std::size_t c = 0; c < a.configurations.size(); ++c) {
    const Configuration &x = a.configurations[c], &y = b.configurations[c];
    if (x.id != y.id || x.room != y.room || !near(x.p, y.p)) return false;
  }
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    const Action &x = a.actions[i], &y = b.actions[i];
    if (x.id != y.id || x.room != y.room || !near(x.costSuccess, y.costSuccess) ||
        !near(x.costFailure, y.costFailure) || x.detect.size() != y.detect.size() ||
        x.afterFailed.size() != y.afterFailed.size())
      return false;
    for (std::size_t k = 0; k < x.detect.size(); ++k)
      if (x.detect[k].configuration != y.detect[k].configuration || !near(x.detect[k].p, y.detect[k].p)) return false;
    for (std::size_t k = 0; k < x.afterFailed.size(); ++k)
      if (x.afterFailed[k].action != y.afterFailed[k].action || !near(x.afterFailed[k].costSuccess, y.afterFailed[k].costSuccess) ||
          !near(x.afterFailed[k].costFailure, y.afterFailed[k].costFailure))
        return false;
  }
  return true;
}

}  // namespace loci::search
