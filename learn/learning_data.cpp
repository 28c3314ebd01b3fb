#include "learn/learning_data.h"

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"

namespace loci::learn {

using json_access::Node;

LearningData LearningData::fromJson(const nlohmann::json& j) {
  const Node doc(j);
  doc.allowKeys({"comment", "records"});
  LearningData data;
  for (const Node& r : doc["records"].elements()) {
    r.allowKeys({"assignment", "instances"});
    DataRecord rec;
    for (const auto& [name, state] : r["assignment"].members()) {
      // States are names; a count domain's states are the numbers' names ("0", "1", ...).
      const auto& v = state.json();
      if (v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0))
        rec.assignment[name] = std::to_string(v.get<unsigned long long>());
      else if (v.is_boolean())
        rec.assignment[name] = v.get<bool>() ? "true" : "false";
      else
        rec.assignment[name] = state.string();
    }
    if (const auto in = r.find("instances")) {
      in->requireObject();
      rec.instances = in->json();
    }
    data.records_.push_back(std::move(rec));
  }
  return data;
}

LearningData LearningData::fromFile(const std::string& path) {
  const nlohmann::json j = readJsonFile(path, "data file");
  try {
    return fromJson(j);
  } catch (const DataError& e) {
    throw e.inFile(path);
  }
}

nlohmann::json LearningData::toJson() const {
  nlohmann::json records = nlohmann::json::array();
  for (const DataRecord& r : records_) {
    nlohmann::json rec{{"assignment", nlohmann::json(r.assignment)}};
    if (r.instances) rec["instances"] = *r.instances;
    records.push_back(std::move(rec));
  }
  return nlohmann::json{{"records", std::move(records)}};
}

}  // namespace loci::learn
