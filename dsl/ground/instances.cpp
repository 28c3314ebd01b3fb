#include "dsl/ground/instances.h"

#include <cmath>
#include <fstream>

#include "engine/base/error.h"
#include "engine/base/json_file.h"

namespace loci::dsl {

namespace {

std::vector<std::string> stringArray(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array()) throw DataError(path, "expected an array of instance names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string()) throw DataError(path + "/" + std::to_string(i), "expected an instance name (string)");
    out.push_back(j[i].get<std::string>());
  }
  return out;
}

}  // namespace

Instances Instances::fromJson(const nlohmann::json& j) {
  Instances in;
  if (!j.is_object()) throw DataError("", "expected a JSON object with \"instances\", \"relations\", \"evidence\"");
  for (const auto& [key, value] : j.items()) {
    if (key != "instances" && key != "relations" && key != "evidence")
      throw DataError("/" + key, "unknown key (expected instances, relations or evidence)");
  }
  if (j.contains("instances")) {
    const auto& inst = j["instances"];
    if (!inst.is_object()) throw DataError("/instances", "expected an object: type name -> list of instance names");
    for (const auto& [type, names] : inst.items()) {
      const std::string path = "/instances/" + type;
      auto list = stringArray(names, path);
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string p = path + "/" + std::to_string(i);
        if (list[i].empty()) throw DataError(p, "empty instance name");
        auto it = in.typeOf_.find(list[i]);
        if (it != in.typeOf_.end()) throw DataError(p, "duplicate instance name '" + list[i] + "'");
        in.typeOf_[list[i]] = type;
        in.instances_[type].push_back(Named{list[i], p});
      }
      in.instances_[type];  // a type with no instances still exists
    }
  }
  if (j.contains("relations")) {
    const auto& rel = j["relations"];
    if (!rel.is_object()) throw DataError("/relations", "expected an object: relation name -> list of tuples");
    for (const auto& [name, tuples] : rel.items()) {
      const std::string path = "/relations/" + name;
      if (!tuples.is_array()) throw DataError(path, "expected an array of tuples");
      auto& list = in.relations_[name];
      for (std::size_t i = 0; i < tuples.size(); ++i) {
        const std::string p = path + "/" + std::to_string(i);
        // A unary relation may list bare names: "base": ["C", "D"].
        if (tuples[i].is_string()) {
          list.push_back(Tuple{{tuples[i].get<std::string>()}, p});
        } else {
          list.push_back(Tuple{stringArray(tuples[i], p), p});
        }
      }
    }
  }
  if (j.contains("evidence")) {
    const auto& ev = j["evidence"];
    if (!ev.is_object()) throw DataError("/evidence", "expected an object: evidence template -> list of observations");
    for (const auto& [name, obs] : ev.items()) {
      const std::string path = "/evidence/" + name;
      if (!obs.is_array()) throw DataError(path, "expected an array of {\"args\": [...], \"p\": number}");
      auto& list = in.observations_[name];
      for (std::size_t i = 0; i < obs.size(); ++i) {
        const std::string p = path + "/" + std::to_string(i);
        const auto& o = obs[i];
        if (!o.is_object() || !o.contains("args") || !o.contains("p"))
          throw DataError(p, "expected {\"args\": [...], \"p\": number}");
        if (!o["p"].is_number()) throw DataError(p + "/p", "expected a number");
        const double v = o["p"].get<double>();
        if (!(std::isfinite(v) && v >= 0.0 && v <= 1.0)) throw DataError(p + "/p", "value " + std::to_string(v) + " outside [0, 1]");
        list.push_back(Observation{stringArray(o["args"], p + "/args"), v, p});
      }
    }
  }
  return in;
}

Instances Instances::fromFile(const std::string& file) {
  const nlohmann::json j = readJsonFile(file, "instances file");
  try {
    return fromJson(j);
  } catch (const DataError& e) {
    throw DataError(e.path(), std::string(e.what()).substr(e.path().size() + 2) + " (in " + file + ")");
  }
}

void Instances::addInstance(const std::string& type, const std::string& name) {
  LOCI_REQUIRE(!name.empty(), "instances: empty instance name");
  LOCI_REQUIRE(!typeOf_.count(name), "instances: duplicate instance name '" + name + "'");
  typeOf_[name] = type;
  instances_[type].push_back(Named{name, ""});
}

void Instances::addRelation(const std::string& relation, std::vector<std::string> args) {
  relations_[relation].push_back(Tuple{std::move(args), ""});
}

void Instances::addObservation(const std::string& evidence, std::vector<std::string> args, double p) {
  LOCI_REQUIRE(std::isfinite(p) && p >= 0.0 && p <= 1.0, "instances: observation p outside [0, 1]");
  observations_[evidence].push_back(Observation{std::move(args), p, ""});
}

}  // namespace loci::dsl
