#include "scene/scene_grounding.h"

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "engine/base/error.h"

namespace loci {

namespace {

std::string atomName(SpatialRelation r, const std::string& x, const std::string& y) {
  return relationName(r) + "(" + x + "," + y + ")";  // the grounder's naming of On(A,B)
}

}  // namespace

SceneGrounding::SceneGrounding(const Scene& scene, const std::vector<PerceivedRelation>& perceived,
                               const dsl::Model& model, const dsl::GrounderParams& params,
                               const dsl::ParameterSet* parameters)
    : objects_(scene.objects.size()) {
  dsl::Instances in;
  for (const SceneObject& o : scene.objects) {
    in.addInstance("Object", o.id);
    if (o.base) in.addRelation("base", {o.id});
    else ++nonBase_;
  }
  if (model.types.count("ObjectClass")) {
    std::set<std::string> classes;
    for (const SceneObject& o : scene.objects)
      if (!o.objectClass.empty() && classes.insert(o.objectClass).second)
        in.addInstance("ObjectClass", classInstance(o.objectClass));
    for (const SceneObject& o : scene.objects)
      if (!o.objectClass.empty()) in.addRelation("class_of", {o.id, classInstance(o.objectClass)});
  }
  std::map<std::tuple<SpatialRelation, std::size_t, std::size_t>, const PerceivedRelation*> byPair;
  for (const PerceivedRelation& p : perceived) {
    byPair[{p.relation, p.trajector, p.landmark}] = &p;
    if (!p.p) continue;
    const std::string evidence = p.relation == SpatialRelation::On ? "perceived_On" : "perceived_In";
    in.addObservation(evidence, {scene.objects[p.trajector].id, scene.objects[p.landmark].id}, *p.p);
  }
  ground_ = dsl::Grounder(params).ground(model, in, parameters);

  for (std::size_t x = 0; x < scene.objects.size(); ++x) {
    for (std::size_t y = 0; y < scene.objects.size(); ++y) {
      for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT}) {
        const auto v = ground_.graph.find(atomName(r, scene.objects[x].id, scene.objects[y].id));
        if (!v) continue;  // x == y or a base trajector: the atom does not exist
        GroundedRelation g{r, x, y, *v, std::nullopt, PerceptionSource::None, std::nullopt, std::nullopt};
        if (auto it = byPair.find({r, x, y}); it != byPair.end()) {
          g.perceived = it->second->p;
          g.source = it->second->source;
        }
        g.weight = g.perceived;
        if (r != SpatialRelation::OnT) foldModelUnaries(g, scene);
        relations_.push_back(g);
      }
    }
  }
  // Every non-base ordered pair has its three atoms; anything else means the model
  // does not declare what this class expects.
  const std::size_t expected = 3 * nonBase_ * (objects_ == 0 ? 0 : objects_ - 1);
  if (relations_.size() != expected)
    throw InvalidArgument("scene grounding: the model grounded " + std::to_string(relations_.size()) +
                          " On/In/On_t variables, expected " + std::to_string(expected));
}

void SceneGrounding::foldModelUnaries(GroundedRelation& g, const Scene& scene) {
  double a0 = 1.0, a1 = 1.0;  // the product of the model's unaries on g.var
  for (std::size_t fi : ground_.graph.factorsOf(g.var)) {
    const Factor& f = ground_.graph.factor(fi);
    if (f.arity() != 1 || ground_.provenance[fi].role != dsl::FactorRole::Model) continue;
    const bool log = f.space() == Space::Log;
    a0 *= log ? std::exp(f[0]) : f[0];
    a1 *= log ? std::exp(f[1]) : f[1];
  }
  if (a0 == a1 && a0 > 0.0) {  // constant: no information about the pair
    foldedLogConstant_ += std::log(a0);
    return;
  }
  g.prior = a1 / (a0 + a1);
  hasPriors_ = true;
  const double w0 = g.perceived ? (1.0 - *g.perceived) * a0 : a0;
  const double w1 = g.perceived ? *g.perceived * a1 : a1;
  if (!(w0 + w1 > 0.0))
    throw InconsistentEvidence("scene grounding: the perceived value and the class prior of " +
                               atomName(g.relation, scene.objects[g.trajector].id, scene.objects[g.landmark].id) +
                               " exclude both of its values");
  g.weight = w1 / (w0 + w1);
  foldedLogConstant_ += std::log(w0 + w1);
}

RelationValues SceneGrounding::truth(const std::vector<std::size_t>& assignment) const {
  LOCI_REQUIRE(assignment.size() == ground_.graph.numVariables(), "SceneGrounding::truth: assignment size");
  RelationValues t(objects_);
  for (const GroundedRelation& g : relations_)
    if (assignment[g.var] != 0) t.set(g.relation, g.trajector, g.landmark);
  return t;
}

std::vector<std::size_t> SceneGrounding::assignment(const RelationValues& truth) const {
  LOCI_REQUIRE(truth.size() == objects_, "SceneGrounding::assignment: object count");
  std::vector<std::size_t> a(ground_.graph.numVariables(), 0);
  for (const GroundedRelation& g : relations_) a[g.var] = truth.get(g.relation, g.trajector, g.landmark) ? 1 : 0;
  // Auxiliary definitions in factor order; the defined variable is the newest (highest
  // id) of the scope, its operands were created (and so completed) before it.
  const FactorGraph& graph = ground_.graph;
  for (std::size_t fi = 0; fi < graph.numFactors(); ++fi) {
    if (ground_.provenance[fi].role != dsl::FactorRole::Auxiliary) continue;
    const Factor& f = graph.factor(fi);
    if (f.arity() == 0) continue;
    const VarId v = f.vars().back();
    if (!ground_.auxiliary[v]) continue;
    for (std::size_t s = 0; s < graph.variable(v).card(); ++s) {
      a[v] = s;
      if (f.valueAt(a) > 0.0) break;
    }
  }
  return a;
}

}  // namespace loci
