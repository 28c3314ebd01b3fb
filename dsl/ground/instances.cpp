#include "dsl/ground/instances.h"

#include <cmath>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"

namespace loci::dsl {

using json_access::Node;

namespace {

std::vector<std::string> names(const Node& list) {
  std::vector<std::string> out;
  for (const Node& n : list.elements()) out.push_back(n.string());
  return out;
}

}  // namespace

Instances Instances::fromJson(const nlohmann::json& j) {
  Instances in;
  const Node doc(j);
  doc.allowKeys({"instances", "relations", "evidence"});
  if (const auto inst = doc.find("instances"))
    for (const auto& [type, list] : inst->members()) {
      in.instances_[type];  // a type with no instances still exists
      for (const Node& n : list.elements()) {
        const std::string name = n.string();
        if (in.typeOf_.count(name)) n.fail("duplicate instance name '" + name + "'");
        in.typeOf_[name] = type;
        in.instances_[type].push_back(Named{name, n.path()});
      }
    }
  if (const auto rel = doc.find("relations"))
    for (const auto& [name, tuples] : rel->members()) {
      auto& list = in.relations_[name];
      // A unary relation may list bare names: "base": ["C", "D"].
      for (const Node& t : tuples.elements())
        list.push_back(Tuple{t.json().is_string() ? std::vector<std::string>{t.string()} : names(t), t.path()});
    }
  if (const auto ev = doc.find("evidence"))
    for (const auto& [name, obs] : ev->members()) {
      auto& list = in.observations_[name];
      for (const Node& o : obs.elements()) list.push_back(Observation{names(o["args"]), o["p"].probability(), o.path()});
    }
  return in;
}

Instances Instances::fromFile(const std::string& file) {
  const nlohmann::json j = readJsonFile(file, "instances file");
  try {
    return fromJson(j);
  } catch (const DataError& e) {
    throw e.inFile(file);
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
