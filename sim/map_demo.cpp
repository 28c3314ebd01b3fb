#include "sim/map_demo.h"

#include <filesystem>

#include "engine/base/data_files.h"
#include "engine/base/error.h"
#include "viz/area_graph_dot.h"
#include "viz/belief_plot.h"
#include "viz/graphviz_renderer.h"

namespace loci {

KnowledgeBase MapDemo::knowledgeBase() {
  return KnowledgeBase::load({KnowledgeBase::defaultFile(), DataFiles::find("examples/map/site-example.yaml")});
}

FloorPlan MapDemo::floorPlan(const DefaultKnowledge& k) {
  return FloorPlan::fromFile(DataFiles::find("examples/map/floorplan.json"), &k);
}

SensorModel MapDemo::sensors(const DefaultKnowledge& k) {
  return SensorModel::fromFile(DataFiles::find("examples/map/sensors.json"), &k);
}

MapDemoResult MapDemo::run(const DefaultKnowledge& k, const FloorPlan& plan, const SensorModel& sensors,
                           const MapDemoParams& p) {
  ExplorationSimulatorParams sp;
  sp.seed = p.seed;
  const ExplorationSimulator sim(plan, k, sensors, sp);
  const std::vector<SimulationStep> steps = sim.run();
  ConceptualMap map(k, p.map);
  MapDemoResult out;
  std::vector<double> ms;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const UpdateReport u = map.applyAll(steps[i].updates);
    ms.push_back(u.milliseconds);
    for (AreaId a : map.areas()) {
      out.steps[a].push_back(static_cast<double>(i + 1));
      out.beliefs[a].push_back(map.categoryBelief(a));
    }
    if (p.progress) p.progress(i + 1, steps.size());
  }
  out.numSteps = steps.size();
  out.report = MapReport::of(map, [&plan](const std::vector<PlaceId>& places) { return plan.truthOf(places); },
                             std::move(ms));
  for (const AreaLink& l : map.state().segmentation().links()) out.links.emplace_back(l.a, l.b);
  for (const MapArea& a : map.state().segmentation().areas()) {
    double x = 0, y = 0;
    for (PlaceId pl : a.places) {
      x += map.state().instance().place(pl).x;
      y += map.state().instance().place(pl).y;
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, a.places.size()));
    out.positions[a.id] = {x / n, y / n};
  }
  // Areas that did not survive to the end (merged away) are left out of the history.
  for (auto it = out.steps.begin(); it != out.steps.end();) {
    if (!map.hasArea(it->first)) {
      out.beliefs.erase(it->first);
      it = out.steps.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

std::vector<std::string> MapDemo::writeOutputs(const MapDemoResult& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create output directory '" + dir + "': " + ec.message());
  std::vector<std::string> written;
  const MapReport& rep = r.report;

  std::vector<viz::BeliefSeries> series;
  for (const AreaBelief& b : rep.areas) {
    viz::BeliefSeries s;
    s.title = (b.room ? *b.room + " " : std::string()) + "(area " + std::to_string(b.id) + ")";
    s.truth = b.truth;
    s.steps = r.steps.at(b.id);
    s.beliefs = r.beliefs.at(b.id);
    series.push_back(std::move(s));
  }
  viz::BeliefPlotParams bp;
  bp.title = "Category beliefs per room over the exploration (thick: true category; dot: final MAP)";
  const std::string png = dir + "/beliefs.png";
  viz::BeliefPlot::writePng(png, rep.categories, series, bp);
  written.push_back(png);

  std::vector<viz::AreaGraphNode> nodes;
  for (const AreaBelief& b : rep.areas) {
    viz::AreaGraphNode n;
    n.id = b.id;
    n.name = b.room ? *b.room : "";
    n.category = rep.categories.at(b.map);
    n.categoryIndex = b.map;
    n.probability = b.category.at(b.map);
    if (b.truth) n.truth = rep.categories.at(*b.truth);
    if (auto it = r.positions.find(b.id); it != r.positions.end()) n.position = it->second;
    nodes.push_back(std::move(n));
  }
  std::vector<viz::AreaGraphEdge> edges;
  for (const auto& [a, b] : r.links) edges.push_back({a, b, ""});
  const std::string dot = dir + "/areas.dot";
  viz::writeTextFile(dot, viz::areaGraphDot(nodes, edges));
  written.push_back(dot);
  viz::GraphvizParams gp;
  gp.program = "neato";
  gp.usePositions = true;
  const std::string areasPng = dir + "/areas.png";
  viz::RenderStatus st = viz::GraphvizRenderer::renderPng(dot, areasPng, gp);
  if (st == viz::RenderStatus::Failed) st = viz::GraphvizRenderer::renderPng(dot, areasPng, {});
  if (st == viz::RenderStatus::Rendered) written.push_back(areasPng);
  return written;
}

}  // namespace loci
