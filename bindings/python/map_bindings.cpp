// The Python module's conceptual-map part: a layered knowledge base, the map fed with
// instance JSON (docs/map-instances-json.md) and with perceived scenes (their classes as
// detections, search/scene_detections.h), the planner's queries and relation queries
// (search/relation_query.h).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "kb/instance/instance_json.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"
#include "map/map_report.h"
#include "perception/perception_json.h"
#include "search/relation_query.h"
#include "search/scene_detections.h"

namespace py = pybind11;

namespace loci::python {
namespace {

py::dict reportDict(const UpdateReport& r) {
  py::dict d;
  d["kind"] = toString(r.kind);
  d["milliseconds"] = r.milliseconds;
  d["bp_milliseconds"] = r.bpMilliseconds;
  d["iterations"] = r.iterations;
  d["converged"] = r.converged;
  d["areas"] = r.areas;
  return d;
}

// The MAP labelling with its categories by name.
struct NamedLabelling {
  MapLabelling l;
  std::map<AreaId, std::string> categories;
};

NamedLabelling namedLabelling(const ConceptualMap& map) {
  NamedLabelling out{map.mapLabelling(), {}};
  for (const auto& [a, c] : out.l.category) out.categories[a] = map.knowledge().categories().at(c);
  return out;
}

std::map<std::string, double> named(const std::vector<std::string>& names, const std::vector<double>& p) {
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < names.size(); ++i) out[names[i]] = p.at(i);
  return out;
}

std::vector<PerceivedRoom> perceivedRooms(const std::map<std::string, py::object>& scenes) {
  std::vector<PerceivedRoom> out;
  for (const auto& [room, doc] : scenes)
    out.push_back({room, parsePerceptionText(jsonText(doc)), "the scene of room '" + room + "'"});
  return out;
}

void bindKnowledgeBase(py::module_& m) {
  py::class_<KnowledgeBase>(m, "KnowledgeBase", "Stacked knowledge files; later files override earlier ones.")
      .def(py::init([](const std::vector<std::string>& files) { return KnowledgeBase::load(files); }),
           py::arg("files"))
      .def_static(
          "default_file", []() { return KnowledgeBase::defaultFile(); },
          "The shipped default knowledge (kb/default/conceptual-map.yaml).")
      .def_property_readonly("files", &KnowledgeBase::files, "The stacked files, lowest first.")
      .def_property_readonly(
          "categories", [](const KnowledgeBase& k) { return k.knowledge().categories(); }, "The room categories.")
      .def_property_readonly("object_classes",
                             [](const KnowledgeBase& k) {
                               std::vector<std::string> out;
                               for (const auto& c : k.knowledge().objectClasses()) out.push_back(c.name());
                               return out;
                             },
                             "The object class names.")
      .def(
          "provenance",
          [](const KnowledgeBase& k, const std::string& key) {
            const ValueOrigin o = k.provenance(key);
            py::dict d;
            d["file"] = o.file;
            d["layer"] = o.layer;
            d["yaml_path"] = o.yamlPath;
            d["line"] = o.line;
            d["via_default"] = o.viaDefault;
            return d;
          },
          py::arg("key"), "Where a value came from, e.g. provenance('connectivity/hallway/kitchen').")
      .def("__repr__", [](const KnowledgeBase& k) {
        return reprOf("KnowledgeBase", std::to_string(k.files().size()) + " files, " +
                                           std::to_string(k.knowledge().categories().size()) + " categories");
      });
}

// What the map's calls return: the MAP labelling with its certificate, an update's report.
void bindMapResults(py::module_& m) {
  py::class_<NamedLabelling>(m, "MapLabelling", "The MAP labelling of the areas' categories and how sure it is.")
      .def_readonly("categories", &NamedLabelling::categories, "{area: category}, as map_labelling().")
      .def_property_readonly(
          "method", [](const NamedLabelling& n) { return n.l.method; }, "'jt' (the junction tree) or 'trws' (TRW-S).")
      .def_property_readonly(
          "exact", [](const NamedLabelling& n) { return n.l.exact; },
          "Proven optimal: always by 'jt'; by 'trws' when its gap closed.")
      .def_property_readonly(
          "log_score", [](const NamedLabelling& n) { return n.l.logScore; },
          "The labelling's log score on the category graph.")
      .def_property_readonly(
          "gap", [](const NamedLabelling& n) { return n.l.gap; },
          "TRW-S: its upper bound minus log_score (0 for 'jt').")
      .def_property_readonly(
          "stop_reason", [](const NamedLabelling& n) { return toString(n.l.stop); },
          "Why TRW-S stopped: converged, bound stalled, iteration limit, ... ('exact' for 'jt').")
      .def("__repr__", [](const NamedLabelling& n) {
        const MapLabelling& l = n.l;
        return reprOf("MapLabelling", l.method + ", " + std::to_string(l.category.size()) + " areas, " +
                                          (l.exact ? "exact" : "gap " + std::to_string(l.gap)));
      });

  py::class_<UpdateReport>(m, "UpdateReport", "What one update of the map did and what it cost.")
      .def_property_readonly(
          "kind", [](const UpdateReport& r) { return toString(r.kind); }, "none, evidence, structural or rebuild.")
      .def_readonly("milliseconds", &UpdateReport::milliseconds, "Wall time of the update.")
      .def_readonly("iterations", &UpdateReport::iterations, "BP passes.")
      .def_readonly("converged", &UpdateReport::converged, "Whether BP converged.")
      .def_readonly("areas", &UpdateReport::areas, "The number of areas after the update.")
      .def("as_dict", &reportDict, "{kind, milliseconds, bp_milliseconds, iterations, converged, areas}.")
      .def("__repr__", [](const UpdateReport& r) {
        return reprOf("UpdateReport", toString(r.kind) + ", " + std::to_string(r.areas) + " areas, " +
                                          (r.converged ? "converged" : "not converged"));
      });
}

}  // namespace

void bindMap(py::module_& m) {
  bindKnowledgeBase(m);
  bindMapResults(m);  // first: the map's methods return them

  py::class_<ConceptualMap>(m, "ConceptualMap",
                            "The conceptual map: feed it instance JSON, query its beliefs. Updates are incremental.")
      .def(py::init([](const KnowledgeBase& k, std::optional<double> exactMapMaxCliqueEntries) {
             auto map = std::make_unique<ConceptualMap>(k.knowledge());
             if (exactMapMaxCliqueEntries) map->setExactMapMaxCliqueEntries(*exactMapMaxCliqueEntries);
             return map;
           }),
           py::arg("kb"), py::arg("exact_map_max_clique_entries") = std::nullopt, py::keep_alive<1, 2>(),
           "exact_map_max_clique_entries: the MAP labelling uses the junction tree while its largest\n"
           "clique table stays below this (default 1e6), else TRW-S; 1 forces TRW-S.")
      .def(
          "apply_json",
          [](ConceptualMap& map, const py::object& doc) {
            const nlohmann::json j = parseJsonText(jsonText(doc), "<instances>", "instance document");
            const auto updates = readInstanceUpdates(j, &map.knowledge(), &map.state().instance());
            py::gil_scoped_release release;
            return map.applyAll(updates);
          },
          py::arg("doc"),
          "Applies an instance document (docs/map-instances-json.md: places, edges, observations,\n"
          "detections), a dict or JSON text, as one update; returns its report.\n"
          "Later documents may refer to the places of earlier ones.")
      .def(
          "apply_file",
          [](ConceptualMap& map, const std::string& path) {
            const nlohmann::json j = readJsonFile(path, "instance file");
            const auto updates = readInstanceUpdates(j, &map.knowledge(), &map.state().instance());
            py::gil_scoped_release release;
            return map.applyAll(updates);
          },
          py::arg("path"), "apply_json of a JSON file.")
      .def(
          "mark_door",
          [](ConceptualMap& map, PlaceId place, bool door) {
            py::gil_scoped_release release;
            return map.apply(MarkDoor{place, door});
          },
          py::arg("place"), py::arg("door") = true,
          "Marks a known place as a door (door=False: a door place that turns out not to be one, which\n"
          "joins the areas on both sides); returns the update's report. Same as apply_json with\n"
          "{\"doors\": [{\"place\": P, \"door\": false}]}.")
      .def(
          "apply_scene",
          [](ConceptualMap& map, const std::string& room, const py::object& scene) {
            const std::vector<PerceivedRoom> rooms = perceivedRooms({{room, scene}});
            const SceneDetections d = SceneDetections::of(map, rooms.front());
            {
              py::gil_scoped_release release;
              map.applyAll(SceneDetections::updates({d}));
            }
            return toPython(d.toJson());
          },
          py::arg("room"), py::arg("scene"),
          "Applies a scene perceived in a room ('area<A>' or a place id; a perception document, a dict\n"
          "or JSON text): one count detection per object class of the scene, as `loci map run --scene`.\n"
          "Returns {room, source, area, place, detections, notes}.")
      .def(
          "relation_probability",
          [](const ConceptualMap& map, const std::string& query, const std::map<std::string, py::object>& scenes) {
            const RelationQuery q = RelationQuery::parse(query);
            const std::vector<PerceivedRoom> rooms = perceivedRooms(scenes);
            return toPython(q.probability(map, rooms).toJson());
          },
          py::arg("query"), py::arg("scenes") = std::map<std::string, py::object>{},
          "P(query), e.g. 'book ON table IN area3' (docs/object-search.md, 'Relation queries'); scenes:\n"
          "{room: perception document} of the rooms perceived (apply_scene them first for their\n"
          "detections). Returns {query, area, target_class, target_object, perceived_room, presence,\n"
          "chain, p, notes}.")
      .def_property_readonly("areas", &ConceptualMap::areas, "The area ids, in order.")
      .def(
          "area_places",
          [](const ConceptualMap& map, AreaId a) { return map.state().segmentation().area(a).places; },
          py::arg("area"), "The ids of the area's places.")
      .def(
          "place_position",
          [](const ConceptualMap& map, PlaceId p) {
            for (const Place& pl : map.state().instance().places())
              if (pl.id == p) return std::make_pair(pl.x, pl.y);
            throw InvalidArgument("conceptual map: no place " + std::to_string(p));
          },
          py::arg("place"), "(x, y) of a place, in metres.")
      .def(
          "category_belief",
          [](const ConceptualMap& map, AreaId a) { return named(map.knowledge().categories(), map.categoryBelief(a)); },
          py::arg("area"), "P(category(area)) as {category: p}.")
      .def(
          "property_belief",
          [](const ConceptualMap& map, PlaceId p, const std::string& property) {
            return named(map.knowledge().property(property).values(), map.propertyBelief(p, property));
          },
          py::arg("place"), py::arg("property"), "P(property at the place) as {value: p}; the place must be in an area.")
      .def("count_belief", &ConceptualMap::countBelief, py::arg("area"), py::arg("object_class"),
           "P(count = 0, 1, ..., the last: that many or more).")
      .def("presence", &ConceptualMap::presence, py::arg("area"), py::arg("object_class"),
           "P(at least one object of the class in the area).")
      .def("presence_given_category", &ConceptualMap::presenceGivenCategory, py::arg("object_class"),
           py::arg("category"), "P(at least one | category), from the knowledge.")
      .def(
          "map_labelling", [](const ConceptualMap& map) { return namedLabelling(map).categories; },
          "The MAP category of every area, {area: category}.")
      .def("map_labelling_certified", &namedLabelling,
           "The MAP labelling with its certificate: a MapLabelling (categories, method, exact, log_score,\n"
           "gap, stop_reason).")
      .def(
          "report", [](const ConceptualMap& map) { return toPython(MapReport::of(map, nullptr, {}).toJson()); },
          "The beliefs as `loci map run --json` prints them.")
      .def("__repr__", [](const ConceptualMap& map) {
        return reprOf("ConceptualMap", std::to_string(map.areas().size()) + " areas, " +
                                           std::to_string(map.state().instance().places().size()) + " places");
      });
}

}  // namespace loci::python
