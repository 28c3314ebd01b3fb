// Training data, DATA.json (docs/learning.md):
//   {"records": [{"assignment": {"GROUND VARIABLE": "STATE", ...},
//                 "instances": {...optional: an instances document of its own}}, ...]}
// Ground variables are named as `loci ground` names them (category(r1), On(A,B));
// variables a record leaves out are hidden. Reading checks the form (DataError naming
// the JSON path, e.g. /records/3/assignment/x); names and states are checked against
// the grounding when the records are bound (learn/training_set.h).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace loci::learn {

struct DataRecord {
  std::map<std::string, std::string> assignment;  // ground variable -> state
  std::optional<nlohmann::json> instances;        // the record's own instances, if any
};

class LearningData {
 public:
  LearningData() = default;
  explicit LearningData(std::vector<DataRecord> records) : records_(std::move(records)) {}

  static LearningData fromJson(const nlohmann::json& j);
  // DataErrors name the file (DataError::inFile).
  static LearningData fromFile(const std::string& path);
  nlohmann::json toJson() const;

  const std::vector<DataRecord>& records() const { return records_; }
  std::size_t size() const { return records_.size(); }
  void add(DataRecord r) { records_.push_back(std::move(r)); }

  // The JSON path of record i ("/records/3") and of one of its variables.
  static std::string recordPath(std::size_t i) { return "/records/" + std::to_string(i); }
  static std::string variablePath(std::size_t i, const std::string& var) {
    return recordPath(i) + "/assignment/" + var;
  }

 private:
  std::vector<DataRecord> records_;
};

}  // namespace loci::learn
