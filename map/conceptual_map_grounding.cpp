#include "map/conceptual_map_grounding.h"

#include <cctype>
#include <memory>
#include <variant>

#include "dsl/ground/grounder.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/base/data_files.h"
#include "engine/base/error.h"
#include "map/conceptual_map_graph.h"

namespace loci {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string ConceptualMapGrounding::modelFile() { return DataFiles::find("models/object_properties.loci"); }

dsl::ParameterSet ConceptualMapGrounding::parameters(const DefaultKnowledge& k) {
  dsl::ParameterSet ps;
  const auto& cats = k.categories();
  for (std::size_t a = 0; a < cats.size(); ++a)
    for (std::size_t b = 0; b < cats.size(); ++b) ps.set("connectivity/" + cats[a] + "/" + cats[b], k.connectivity(a, b));
  for (const PropertyModel& p : k.properties())
    for (std::size_t c = 0; c < cats.size(); ++c)
      for (std::size_t v = 0; v < p.numValues(); ++v)
        ps.set(p.name() + "/given_category/" + cats[c] + "/" + std::to_string(v), p.p(v, c));
  for (std::size_t c = 0; c < cats.size(); ++c)
    for (const ObjectClassModel& o : k.objectClasses()) ps.set("objects/lambda/" + cats[c] + "/" + o.name(), o.lambda(c));
  return ps;
}

dsl::Model ConceptualMapGrounding::loadModel(const DefaultKnowledge& k, const std::string& modelFile) {
  dsl::Program program = dsl::loadModels({modelFile});
  for (dsl::Statement& st : program.statements) {
    auto* d = std::get_if<dsl::DomainDecl>(&st);
    if (!d || d->isRange) continue;
    if (d->name == "Category") {
      d->states = k.categories();
      continue;
    }
    const PropertyModel* p = k.findProperty(lower(d->name));
    if (!p) continue;
    if (p->numValues() != d->states.size())
      throw InvalidArgument(d->pos.str() + ": domain " + d->name + " has " + std::to_string(d->states.size()) +
                            " states but the knowledge's property '" + p->name() + "' has " +
                            std::to_string(p->numValues()) + " values");
    d->states = p->values();
  }
  const dsl::ParameterSet params = parameters(k);
  return dsl::checkModel(std::move(program), &params);
}

dsl::Instances ConceptualMapGrounding::instances(const DefaultKnowledge& k, const MapSegmentation& s) {
  dsl::Instances in;
  for (const MapArea& a : s.areas()) {
    in.addInstance("Area", ConceptualMapGraph::areaName(a.id));
    for (PlaceId p : a.places) {
      in.addInstance("Place", ConceptualMapGraph::placeName(p));
      in.addRelation("in_area", {ConceptualMapGraph::placeName(p), ConceptualMapGraph::areaName(a.id)});
    }
  }
  for (const ObjectClassModel& o : k.objectClasses()) in.addInstance("ObjectClass", o.name());
  for (const AreaLink& l : s.links())
    in.addRelation("adjacent", {ConceptualMapGraph::areaName(l.a), ConceptualMapGraph::areaName(l.b)});
  return in;
}

dsl::GroundModel ConceptualMapGrounding::ground(const DefaultKnowledge& k, const MapState& m,
                                                const std::string& modelFile) {
  const dsl::Model model = loadModel(k, modelFile);
  const dsl::ParameterSet params = parameters(k);
  dsl::GroundModel gm = dsl::Grounder().ground(model, instances(k, m.segmentation()), &params);
  std::size_t maxCount = 0;
  for (const auto& [name, d] : model.domains)
    if (name == "Count") maxCount = static_cast<std::size_t>(d.hi);
  // Place evidence comes from the map, not from a model line.
  const auto evidenceDecl = std::make_shared<const dsl::Declaration>(dsl::Declaration{"evidence", {}});
  for (const MapArea& area : m.segmentation().areas()) {
    auto add = [&](Factor f, const std::string& var) {
      gm.graph.addFactor(std::move(f));
      gm.provenance.push_back({evidenceDecl, var, dsl::FactorRole::Evidence});
    };
    for (std::size_t p = 0; p < k.properties().size(); ++p) {
      const auto evidence = ConceptualMapGraph::placeEvidence(k, m, area.id, p);
      for (PlaceId place : area.places) {
        const std::string var = ConceptualMapGraph::propertyName(k.properties()[p].name(), place);
        add(ConceptualMapGraph::placeEvidenceFactor(evidence, place, gm.graph.id(var), k.properties()[p].numValues()),
            var);
      }
    }
    for (std::size_t c = 0; c < k.objectClasses().size(); ++c) {
      const std::string var = ConceptualMapGraph::countName(k.objectClasses()[c].name(), area.id);
      add(ConceptualMapGraph::detectionEvidence(k, m, area.id, c, gm.graph.id(var), maxCount), var);
    }
  }
  return gm;
}

}  // namespace loci
