#include "dsl/ground/ground_model.h"

#include <algorithm>
#include <iomanip>
#include <ostream>

namespace loci::dsl {

std::string toString(FactorRole r) {
  switch (r) {
    case FactorRole::Model: return "model";
    case FactorRole::Auxiliary: return "auxiliary";
    case FactorRole::Normaliser: return "normaliser";
    case FactorRole::Evidence: return "evidence";
  }
  return "?";
}

const GroundingReport::Row* GroundingReport::find(const std::string& templateName) const {
  for (const auto& r : rows)
    if (r.templateName == templateName) return &r;
  return nullptr;
}

GroundingReport::Row& GroundingReport::row(const std::string& templateName, const std::string& kind) {
  for (auto& r : rows)
    if (r.templateName == templateName) return r;
  rows.push_back(Row{templateName, kind, 0, 0, 0, 0});
  return rows.back();
}

void GroundingReport::print(std::ostream& os) const {
  int w = 10;
  for (const auto& r : rows) w = std::max(w, static_cast<int>(r.templateName.size()) + 2);
  os << std::left << std::setw(w) << "template" << std::setw(11) << "kind" << std::right << std::setw(10)
     << "variables" << std::setw(10) << "factors" << std::setw(10) << "aux vars" << std::setw(12) << "aux factors"
     << "\n";
  for (const auto& r : rows) {
    os << std::left << std::setw(w) << r.templateName << std::setw(11) << r.kind << std::right << std::setw(10)
       << r.variables << std::setw(10) << r.factors << std::setw(10) << r.auxVariables << std::setw(12)
       << r.auxFactors << "\n";
  }
  os << "total: " << totalVariables << " variables, " << totalFactors << " factors\n";
}

nlohmann::ordered_json GroundingReport::toJson() const {
  nlohmann::ordered_json j;
  j["templates"] = nlohmann::ordered_json::array();
  for (const auto& r : rows) {
    j["templates"].push_back({{"template", r.templateName},
                              {"kind", r.kind},
                              {"variables", r.variables},
                              {"factors", r.factors},
                              {"aux_variables", r.auxVariables},
                              {"aux_factors", r.auxFactors}});
  }
  j["variables"] = totalVariables;
  j["factors"] = totalFactors;
  return j;
}

std::vector<VarId> GroundModel::modelVariables() const {
  std::vector<VarId> out;
  for (VarId v = 0; v < auxiliary.size(); ++v)
    if (!auxiliary[v]) out.push_back(v);
  return out;
}

}  // namespace loci::dsl
