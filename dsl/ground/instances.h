// The instances a model is grounded against: typed instance names, relation tuples and
// soft-evidence observations. From JSON (schema in docs/instances-json.md) or built in
// C++. Every item remembers its JSON path so grounding errors can name it.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace loci::dsl {

class Instances {
 public:
  struct Tuple {
    std::vector<std::string> args;
    std::string path;  // JSON path, e.g. /relations/adjacent/2 ("" when built in C++)
  };
  struct Observation {
    std::vector<std::string> args;
    double p = 0.5;
    std::string path;
  };
  struct Named {
    std::string name;
    std::string path;
  };

  // Throws loci::DataError naming the JSON path on malformed input (wrong types,
  // duplicate instance names, p outside [0, 1]).
  static Instances fromJson(const nlohmann::json& j);
  static Instances fromFile(const std::string& file);

  // C++ API; the same checks as fromJson, throwing loci::InvalidArgument.
  void addInstance(const std::string& type, const std::string& name);
  void addRelation(const std::string& relation, std::vector<std::string> args);
  void addObservation(const std::string& evidence, std::vector<std::string> args, double p);

  const std::map<std::string, std::vector<Named>>& instances() const { return instances_; }
  const std::map<std::string, std::vector<Tuple>>& relations() const { return relations_; }
  const std::map<std::string, std::vector<Observation>>& observations() const { return observations_; }
  // Path of the instance list of a type ("/instances/Object").
  static std::string typePath(const std::string& type) { return "/instances/" + type; }

 private:
  std::map<std::string, std::vector<Named>> instances_;
  std::map<std::string, std::vector<Tuple>> relations_;
  std::map<std::string, std::vector<Observation>> observations_;
  std::map<std::string, std::string> typeOf_;  // instance name -> type
};

}  // namespace loci::dsl
