#include "learn/training_set.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "engine/base/error.h"

namespace loci::learn {

bool BoundRecord::complete() const {
  return std::none_of(states.begin(), states.end(), [](std::size_t s) { return s == kHidden; });
}

dsl::GroundModel withoutEvidence(dsl::GroundModel g) {
  std::size_t k = 0;
  while (k < g.provenance.size() && g.provenance[k].role != dsl::FactorRole::Evidence) ++k;
  if (k == g.graph.numFactors()) return g;
  for (std::size_t i = k; i < g.provenance.size(); ++i)
    LOCI_REQUIRE(g.provenance[i].role == dsl::FactorRole::Evidence, "ground model: evidence factors must come last");
  FactorGraph graph;
  for (const Variable& v : g.graph.variables()) graph.addVariable(v);
  for (std::size_t i = 0; i < k; ++i) graph.addFactor(g.graph.factor(i));
  g.graph = std::move(graph);
  g.provenance.resize(k);
  return g;
}

namespace {

// The states of record r in the ground model's variables (DataError for an unknown
// name or state).
BoundRecord bind(const DataRecord& r, std::size_t index, const dsl::GroundModel& g) {
  BoundRecord b;
  b.index = index;
  b.states.assign(g.graph.numVariables(), BoundRecord::kHidden);
  for (const auto& [name, state] : r.assignment) {
    const auto v = g.graph.find(name);
    const std::string path = LearningData::variablePath(index, name);
    if (!v) throw DataError(path, "no ground variable '" + name + "' (names as `loci ground` gives them, e.g. category(r1))");
    const auto s = g.graph.variable(*v).stateIndex(state);
    if (!s) {
      std::string states;
      for (const auto& n : g.graph.variable(*v).states()) states += (states.empty() ? "" : ", ") + n;
      throw DataError(path, "'" + name + "' has no state '" + state + "' (states: " + states + ")");
    }
    b.states[*v] = *s;
  }
  return b;
}

dsl::Instances recordInstances(const nlohmann::json& j, std::size_t index) {
  try {
    return dsl::Instances::fromJson(j);
  } catch (const DataError& e) {
    throw DataError(LearningData::recordPath(index) + "/instances" + (e.path() == "/" ? "" : e.path()), e.detail());
  }
}

}  // namespace

void TrainingSet::mergeValues(TrainingGroup& g) {
  const dsl::ParameterUses& uses = g.model.parameters;
  // Only values some table entry reads (a formula that grounds to no factor reads none).
  std::vector<bool> read(uses.paths().size(), false);
  for (const dsl::ParamUse& u : uses.uses())
    for (std::size_t v : u.values)
      if (v != dsl::ParamUse::kLiteral) read[v] = true;
  g.toValue.assign(uses.paths().size(), TrainingGroup::kUnread);
  for (std::size_t k = 0; k < uses.paths().size(); ++k) {
    if (!read[k]) continue;
    const auto [it, added] = index_.emplace(uses.paths()[k], paths_.size());
    g.toValue[k] = it->second;
    if (!added) continue;
    paths_.push_back(uses.paths()[k]);
    initial_.push_back(uses.initial()[k]);
    pos_.push_back(uses.pos(k));
  }
}

TrainingSet TrainingSet::build(const dsl::Model& model, const dsl::Instances* defaults, const dsl::ParameterSet* parameters,
                               const LearningData& data, const dsl::GrounderParams& grounding) {
  TrainingSet set;
  set.model_ = &model;
  const dsl::Grounder grounder(grounding);
  std::unordered_map<std::string, std::size_t> groupOf;  // instances document (dumped) -> group
  const auto& records = data.records();
  for (std::size_t i = 0; i < records.size(); ++i) {
    const DataRecord& r = records[i];
    if (!r.instances && !defaults)
      throw DataError(LearningData::recordPath(i), "the record has no instances: give an instances file or its own \"instances\"");
    const std::string key = r.instances ? r.instances->dump() : std::string();
    auto [it, added] = groupOf.emplace(key, set.groups_.size());
    if (added) {
      TrainingGroup g;
      g.model = withoutEvidence(r.instances ? grounder.ground(model, recordInstances(*r.instances, i), parameters)
                                            : grounder.ground(model, *defaults, parameters));
      set.mergeValues(g);
      set.groups_.push_back(std::move(g));
    }
    TrainingGroup& g = set.groups_[it->second];
    g.records.push_back(bind(r, i, g.model));
  }
  set.numRecords_ = records.size();
  return set;
}

}  // namespace loci::learn
