#include "sim/sensor_model.h"

#include <cmath>
#include <fstream>
#include <ostream>

#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "engine/base/json_access.h"

namespace loci {

using namespace json_access;

SensorModel::SensorModel(std::vector<ConfusionMatrix> matrices) : matrices_(std::move(matrices)) {
  for (std::size_t i = 0; i < matrices_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      LOCI_REQUIRE(matrices_[i].property() != matrices_[j].property(),
                   "two confusion matrices for '" + matrices_[i].property() + "'");
}

const ConfusionMatrix* SensorModel::find(const std::string& property) const {
  for (const auto& m : matrices_)
    if (m.property() == property) return &m;
  return nullptr;
}

void SensorModel::print(std::ostream& os) const {
  for (const auto& m : matrices_) m.print(os);
}

bool SensorModel::equals(const SensorModel& other, double tol) const {
  if (matrices_.size() != other.matrices_.size()) return false;
  for (std::size_t i = 0; i < matrices_.size(); ++i)
    if (!matrices_[i].equals(other.matrices_[i], tol)) return false;
  return true;
}

SensorModel SensorModel::fromJson(const nlohmann::json& j, const DefaultKnowledge* k) {
  allowKeys(j, "", {"confusion", "comment"});
  const Json& conf = member(j, "", "confusion");
  requireObject(conf, "/confusion");
  std::vector<ConfusionMatrix> ms;
  for (const auto& [prop, m] : conf.items()) {
    const std::string p = at("/confusion", prop);
    allowKeys(m, p, {"values", "rows"});
    const Json& vs = member(m, p, "values");
    requireArray(vs, at(p, "values"));
    std::vector<std::string> values;
    for (std::size_t i = 0; i < vs.size(); ++i) values.push_back(string(vs[i], at(at(p, "values"), i)));
    if (k) {
      const PropertyModel* pm = k->findProperty(prop);
      if (!pm) throw DataError(p, "unknown property '" + prop + "'");
      if (pm->values() != values) throw DataError(at(p, "values"), "values differ from the knowledge's");
    }
    const Json& rows = member(m, p, "rows");
    requireObject(rows, at(p, "rows"));
    std::vector<std::vector<double>> table(values.size());
    for (std::size_t t = 0; t < values.size(); ++t) {
      const std::string rp = at(at(p, "rows"), values[t]);
      const Json& r = member(rows, at(p, "rows"), values[t]);
      requireArray(r, rp);
      if (r.size() != values.size()) throw DataError(rp, "row needs one entry per value");
      double s = 0;
      for (std::size_t o = 0; o < r.size(); ++o) s += table[t].emplace_back(probability(r[o], at(rp, o)));
      if (std::abs(s - 1) > 1e-6) throw DataError(rp, "row sums to " + std::to_string(s) + ", not 1");
    }
    if (rows.size() != values.size()) throw DataError(at(p, "rows"), "rows must be given for exactly the values");
    ms.emplace_back(prop, values, std::move(table));
  }
  return SensorModel(std::move(ms));
}

SensorModel SensorModel::fromFile(const std::string& path, const DefaultKnowledge* k) {
  const Json j = readJsonFile(path, "sensor file");
  return fromJson(j, k);
}

}  // namespace loci
