#include "sim/sensor_model.h"

#include <cmath>
#include <ostream>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"

namespace loci {

using json_access::Json;
using json_access::Node;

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
  const Node doc(j);
  doc.allowKeys({"confusion", "comment"});
  std::vector<ConfusionMatrix> ms;
  for (const auto& [prop, m] : doc["confusion"].members()) {
    m.allowKeys({"values", "rows"});
    const Node vs = m["values"];
    std::vector<std::string> values;
    for (const Node& v : vs.elements()) values.push_back(v.string());
    if (k) {
      const PropertyModel* pm = k->findProperty(prop);
      if (!pm) m.fail("unknown property '" + prop + "'");
      if (pm->values() != values) vs.fail("values differ from the knowledge's");
    }
    const Node rows = m["rows"];
    std::vector<std::vector<double>> table(values.size());
    for (std::size_t t = 0; t < values.size(); ++t) {
      const Node row = rows[values[t]];
      const std::vector<Node> entries = row.elements();
      if (entries.size() != values.size()) row.fail("row needs one entry per value");
      double s = 0;
      for (const Node& e : entries) s += table[t].emplace_back(e.probability());
      if (std::abs(s - 1) > 1e-6) row.fail("row sums to " + std::to_string(s) + ", not 1");
    }
    if (rows.members().size() != values.size()) rows.fail("rows must be given for exactly the values");
    ms.emplace_back(prop, values, std::move(table));
  }
  return SensorModel(std::move(ms));
}

SensorModel SensorModel::fromFile(const std::string& path, const DefaultKnowledge* k) {
  const Json j = readJsonFile(path, "sensor file");
  return fromJson(j, k);
}

}  // namespace loci
