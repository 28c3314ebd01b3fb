// `loci density SCENE.json --relation On|In --trajector ID --landmark ID`: where the
// trajector would stand in the relation to the landmark, as a density over a 3-D grid
// of its positions (perception/relation_density.h), for object search: the most likely
// position (or the centre of the cells that share it), the mean position, the top
// cells, and with --png a picture seen from above and from the front.
// The trajector keeps its perceived orientation; the grid covers the landmark's bounding
// box grown by the trajector's half extent and --margin, and above the landmark twice
// the trajector's height.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/readable_file.h"
#include "engine/base/error.h"
#include "geometry/world_shape.h"
#include "perception/perception_json.h"
#include "perception/relation_density.h"
#include "viz/heatmap_plot.h"

namespace loci::cli {
namespace {

struct DensityOptions {
  std::string file, relation = "On", trajector, landmark, png;
  std::size_t resolution = 20;
  double margin = 0.1;
  std::size_t top = 5;
  bool json = false;
};

const SceneObject& shapedObject(const Scene& s, const std::string& id, const char* role) {
  const auto i = s.find(id);
  if (!i) throw CLI::ValidationError(std::string("--") + role, "the scene has no object '" + id + "'");
  const SceneObject& o = s.objects[*i];
  if (!o.hasShape()) throw InvalidArgument(std::string("density: the ") + role + " '" + id + "' has no geometry");
  return o;
}

DensityGrid gridAround(const WorldShape& landmark, const WorldShape& trajector, const DensityOptions& o) {
  const Eigen::Vector3d half = (trajector.upper() - trajector.lower()) / 2;
  DensityGrid g;
  g.lower = landmark.lower() - half - Eigen::Vector3d::Constant(o.margin);
  g.upper = landmark.upper() + half + Eigen::Vector3d::Constant(o.margin);
  g.upper.z() = landmark.upper().z() + 4 * half.z() + o.margin;
  g.resolution = {o.resolution, o.resolution, o.resolution};
  return g;
}

// Sums the density over one axis (2: seen from above, 1: from the front).
viz::Heatmap project(const RelationDensity& d, int axis, const std::string& title, const Eigen::Vector3d& marker) {
  const DensityGrid& g = d.grid();
  const std::size_t u = 0, v = axis == 2 ? 1 : 2;
  viz::Heatmap h;
  h.title = title;
  h.yLabel = axis == 2 ? "y (m)" : "z (m)";
  h.nx = g.resolution[u];
  h.ny = g.resolution[v];
  h.values.assign(h.nx * h.ny, 0.0);
  h.xMin = g.lower[u], h.xMax = g.upper[u], h.yMin = g.lower[v], h.yMax = g.upper[v];
  h.marker = std::make_pair(marker[u], marker[v]);
  for (std::size_t k = 0; k < g.resolution[2]; ++k)
    for (std::size_t j = 0; j < g.resolution[1]; ++j)
      for (std::size_t i = 0; i < g.resolution[0]; ++i) {
        const std::size_t a = i, b = axis == 2 ? j : k;
        h.values[a + h.nx * b] += d.at(i, j, k);
      }
  return h;
}

nlohmann::ordered_json vec(const Eigen::Vector3d& x) { return {x.x(), x.y(), x.z()}; }

void runDensity(const DensityOptions& o) {
  const auto rel = parseRelationName(o.relation);
  if (!rel || *rel == SpatialRelation::OnT)
    throw CLI::ValidationError("--relation", "must be On or In, not '" + o.relation + "'");
  if (o.resolution < 2 || o.resolution > 200) throw CLI::ValidationError("--resolution", "must be in 2..200");
  if (!(o.margin >= 0) || !std::isfinite(o.margin)) throw CLI::ValidationError("--margin", "must be >= 0");
  const Scene scene = loadPerceptionFile(o.file);
  const SceneObject& t = shapedObject(scene, o.trajector, "trajector");
  const SceneObject& l = shapedObject(scene, o.landmark, "landmark");
  if (o.trajector == o.landmark)
    throw CLI::ValidationError("--landmark", "the trajector and the landmark are the same object");
  const WorldShape landmark = WorldShape::place(*l.geometry, *l.pose);
  const WorldShape trajector = WorldShape::place(*t.geometry, *t.pose);
  const DensityGrid grid = gridAround(landmark, trajector, o);
  const RelationDensity d = relationDensity(*rel, *t.geometry, t.pose->orientation, landmark, grid);

  std::vector<std::size_t> order(grid.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t top = std::min(o.top, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(top), order.end(),
                    [&](std::size_t a, std::size_t b) { return d.values()[a] > d.values()[b]; });
  const auto nonzero = static_cast<std::size_t>(
      std::count_if(d.values().begin(), d.values().end(), [](double x) { return x > 0; }));
  const std::string name = o.relation + "(" + o.trajector + ", " + o.landmark + ")";
  // The largest value is often shared by many cells (a whole table top): report how many,
  // and their centre, rather than the first of them; and the mean position.
  const double best = d.values()[d.argmax()];
  Eigen::Vector3d bestCentre = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
  std::size_t ties = 0;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    mean += d.values()[c] * grid.cellCentre(c);
    if (d.values()[c] >= best * (1 - 1e-9)) bestCentre += grid.cellCentre(c), ++ties;
  }
  bestCentre /= static_cast<double>(ties);

  if (!o.png.empty()) {
    viz::HeatmapPlotParams pp;
    pp.title = "density of the position of '" + o.trajector + "' for " + name;
    viz::Heatmap above = project(d, 2, "from above (summed over z)", bestCentre);
    above.outlines.push_back({landmark.lower().x(), landmark.lower().y(), landmark.upper().x(), landmark.upper().y(),
                              o.landmark});
    viz::Heatmap front = project(d, 1, "from the front (summed over y)", bestCentre);
    front.outlines.push_back({landmark.lower().x(), landmark.lower().z(), landmark.upper().x(), landmark.upper().z(),
                              o.landmark});
    const std::filesystem::path dir = std::filesystem::path(o.png).parent_path();
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);  // a failure shows when writing
    viz::HeatmapPlot::writePng(o.png, {above, front}, pp);
  }
  if (o.json) {
    nlohmann::ordered_json j;
    j["relation"] = o.relation;
    j["trajector"] = o.trajector;
    j["landmark"] = o.landmark;
    j["grid"] = {{"lower", vec(grid.lower)}, {"upper", vec(grid.upper)}, {"resolution", grid.resolution}};
    j["most_likely"] = {{"p", best}, {"cells", ties}, {"centre", vec(bestCentre)}};
    j["mean"] = vec(mean);
    j["top"] = nlohmann::ordered_json::array();
    for (std::size_t r = 0; r < top; ++r)
      j["top"].push_back({{"position", vec(grid.cellCentre(order[r]))}, {"p", d.values()[order[r]]}});
    j["nonzero_cells"] = nonzero;
    j["values"] = d.values();
    if (!o.png.empty()) j["png"] = o.png;
    std::cout << j.dump(2) << "\n";
    return;
  }
  auto pos = [](Eigen::Vector3d x) {
    for (double& c : x) c = std::abs(c) < 5e-4 ? 0.0 : c;  // no "-0.000"
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
    return s.str();
  };
  std::cout << name << ": density of the position of " << o.trajector << " over " << grid.resolution[0] << " x "
            << grid.resolution[1] << " x " << grid.resolution[2] << " cells, from " << pos(grid.lower) << " to "
            << pos(grid.upper) << " m; " << nonzero << " cells above zero\n";
  std::cout << "most likely: p = " << std::setprecision(4) << best << " per cell, in " << ties << " cell"
            << (ties == 1 ? "" : "s") << (ties == 1 ? " at " : " around ") << pos(bestCentre) << "\n";
  std::cout << "mean position: " << pos(mean) << "\n";
  std::cout << "top cells:\n";
  for (std::size_t r = 0; r < top; ++r)
    std::cout << "  " << pos(grid.cellCentre(order[r])) << "  " << std::setprecision(4) << d.values()[order[r]] << "\n";
  if (!o.png.empty()) std::cout << "wrote " << o.png << "\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto o = std::make_shared<DensityOptions>();
  CLI::App* cmd = app.add_subcommand("density", "Where an object would be in a relation to a landmark (object search)");
  cmd->add_option("file", o->file, "perception JSON file (docs/perception-json.md)")->required()->check(kReadableFile);
  cmd->add_option("--relation", o->relation, "On or In")->capture_default_str();
  cmd->add_option("--trajector", o->trajector, "the object to place (its geometry and orientation)")->required();
  cmd->add_option("--landmark", o->landmark, "the object it is on or in")->required();
  cmd->add_option("--resolution", o->resolution, "cells per axis (2..200)")->capture_default_str();
  cmd->add_option("--margin", o->margin, "metres added around the landmark")->capture_default_str();
  cmd->add_option("--top", o->top, "how many of the most likely cells to list")->capture_default_str();
  cmd->add_option("--png", o->png, "write a picture (seen from above and from the front)");
  cmd->add_flag("--json", o->json, "print JSON (with every cell's value, i fastest) instead of text");
  cmd->callback([o]() { runDensity(*o); });
});

}  // namespace
}  // namespace loci::cli
