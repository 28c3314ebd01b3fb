#include "scene/scene_reasoning.h"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace loci {

namespace {

nlohmann::ordered_json optionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json SceneReasoning::toJson() const {
  nlohmann::ordered_json j;
  j["method"] = method;
  j["relations"] = nlohmann::ordered_json::array();
  for (const SceneRelation& r : relations) {
    nlohmann::ordered_json e;
    e["relation"] = relationName(r.relation);
    e["args"] = {objectIds[r.trajector], objectIds[r.landmark]};
    e["perceived"] = optionalNumber(r.perceived);
    if (model == "spatial_classes") e["prior"] = optionalNumber(r.prior);
    e["marginal"] = r.marginal;
    e["map"] = feasible ? nlohmann::ordered_json(r.map) : nlohmann::ordered_json(nullptr);
    j["relations"].push_back(e);
  }
  j["description"] = description;
  j["map_log_probability"] = optionalNumber(mapLogProbability);
  j["feasible"] = feasible;
  j["converged"] = converged;
  j["marginal_error_bound"] = optionalNumber(marginalErrorBound);
  j["solver"] = solver;
  j["reason"] = reason;
  j["model"] = model;
  j["class_priors"] = classPriorsUsed;
  j["iterations"] = iterations;
  j["map_log_score"] = optionalNumber(mapLogScore);
  j["log_z"] = optionalNumber(logZ);
  j["grounding"] = {{"variables", variables},
                    {"factors", factors},
                    {"auxiliary_variables", auxiliaryVariables},
                    {"components", components},
                    {"omitted_relations", omittedRelations}};
  return j;
}

void SceneReasoning::print(std::ostream& os) const {
  if (!feasible) {
    os << "no world satisfying the spatial axioms was found\n";
  } else {
    os << "description:\n";
    if (description.empty()) os << "  (no relations)\n";
    for (const auto& s : description) os << "  " << s << "\n";
  }
  os << "\nmethod: " << method << " (" << solver << "; " << reason << ")";
  if (method == "approximate") os << (converged ? ", converged" : ", NOT converged");
  os << "\n";
  if (method == "approximate") {
    if (marginalErrorBound) os << "marginals: each within " << *marginalErrorBound << " of exact\n";
    else os << "marginals: approximate, no error bound\n";
  }
  if (mapLogProbability) {
    // Six decimals: a certain MAP shows 0, not the rounding residue of log-sum-exp.
    const double lp = std::abs(*mapLogProbability) < 5e-7 ? 0.0 : *mapLogProbability;
    os << "MAP log probability: " << std::fixed << std::setprecision(6) << lp << std::defaultfloat
       << std::setprecision(4) << " (P = " << std::exp(lp) << ")\n" << std::setprecision(6);
  }
  os << "model: " << model
     << (model == "spatial_classes"
             ? (classPriorsUsed ? " (class-pair priors of the knowledge base, eq. (15))"
                                : " (no class pair of the scene has a prior in the knowledge base)")
             : "")
     << "\n";
  os << "grounding: " << variables << " variables (" << auxiliaryVariables << " auxiliary), " << factors
     << " factors";
  if (components > 1)
    os << " in " << components << " independent components; " << omittedRelations
       << " relations carry no variable (not listed: false in every world, marginal 0)";
  os << "\n\n";
  const bool priors = model == "spatial_classes";
  os << std::left << std::setw(32) << "relation" << std::setw(11) << "perceived";
  if (priors) os << std::setw(11) << "prior";
  os << std::setw(11) << "marginal" << "map\n";
  for (const SceneRelation& r : relations) {
    std::ostringstream name, p;
    name << relationName(r.relation) << "(" << objectIds[r.trajector] << ", " << objectIds[r.landmark] << ")";
    if (r.perceived) p << std::fixed << std::setprecision(4) << *r.perceived;
    else p << "-";
    std::ostringstream m, q;
    m << std::fixed << std::setprecision(4) << r.marginal;
    if (r.prior) q << std::fixed << std::setprecision(4) << *r.prior;
    else q << "-";
    os << std::setw(32) << name.str() << std::setw(11) << p.str();
    if (priors) os << std::setw(11) << q.str();
    os << std::setw(11) << m.str()
       << (feasible ? (r.map ? "true" : "false") : "-") << "\n";
  }
}

}  // namespace loci
