// `loci physics describe SCENE.json --model M.yaml... [--png FILE] [--json]`: every
// ordered pair (o, o') of a perception JSON scene (o not a base object, both with
// geometry) with the output of each learned relation model and, beside them, the
// hand-coded ON and IN; the reference's Fig. 4 (a novel scene with every pair's
// outputs), as a table and with --png as a picture (viz/value_table_plot.h).
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "engine/base/error.h"
#include "cli/physics_command.h"
#include "cli/readable_file.h"
#include "perception/learned_relation_model.h"
#include "perception/perceive_relations.h"
#include "perception/perception_json.h"
#include "viz/value_table_plot.h"

namespace loci::cli {
namespace {

struct DescribeOptions {
  std::string scene, png;
  std::vector<std::string> models;
  bool json = false;
};

// The table: one row per pair, the models' outputs then hand-coded ON and IN.
viz::ValueTable describe(const Scene& scene, const std::vector<LearnedRelationModel>& models) {
  viz::ValueTable t;
  for (const auto& m : models) t.columns.push_back(m.relation);
  t.columns.push_back("ON");
  t.columns.push_back("IN");
  std::map<std::pair<std::size_t, std::size_t>, std::pair<double, double>> hand;
  for (const PerceivedRelation& r : perceiveRelations(scene)) {
    auto& v = hand[{r.trajector, r.landmark}];
    (r.relation == SpatialRelation::On ? v.first : v.second) = r.p.value_or(0.0);
  }
  const RelationFeatures features;
  std::vector<std::optional<FeatureBody>> bodies;
  for (const auto& o : scene.objects)
    bodies.push_back(o.hasShape() ? std::optional(features.prepare(*o.geometry, *o.pose)) : std::nullopt);
  for (std::size_t x = 0; x < scene.objects.size(); ++x) {
    if (scene.objects[x].base || !bodies[x]) continue;
    for (std::size_t y = 0; y < scene.objects.size(); ++y) {
      if (y == x || !bodies[y]) continue;
      const RelationFeatures::Vector f = features.compute(*bodies[x], *bodies[y]);
      std::vector<double> row;
      for (const auto& m : models) row.push_back(m.value(f));
      row.push_back(hand[{x, y}].first);
      row.push_back(hand[{x, y}].second);
      t.rows.push_back(scene.objects[x].id + " / " + scene.objects[y].id);
      t.values.push_back(row);
    }
  }
  return t;
}

void runDescribe(const DescribeOptions& o) {
  const Scene scene = loadPerceptionFile(o.scene);
  const std::vector<LearnedRelationModel> models = LearnedRelationModel::loadAll(o.models);
  viz::ValueTable t = describe(scene, models);
  t.title = o.scene + ": learned relation models (hand-coded ON and IN on the right)";
  if (t.rows.empty()) throw DataError("/objects", "no pair of objects with geometry to describe");
  if (!o.png.empty()) viz::ValueTablePlot::writePng(o.png, t);
  if (o.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      nlohmann::ordered_json row;
      row["pair"] = t.rows[i];
      for (std::size_t c = 0; c < t.columns.size(); ++c) row[t.columns[c]] = t.values[i][c];
      j.push_back(row);
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "| pair (o / o') |";
  for (const auto& c : t.columns) std::cout << " " << c << " |";
  std::cout << "\n|---|";
  for (std::size_t c = 0; c < t.columns.size(); ++c) std::cout << "---|";
  std::cout << "\n";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    std::cout << "| " << t.rows[i] << " |";
    for (double v : t.values[i]) std::cout << " " << std::fixed << std::setprecision(2) << v << " |";
    std::cout << "\n";
  }
  if (!o.png.empty()) std::cout << "wrote " << o.png << "\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<DescribeOptions>();
  CLI::App* cmd = physicsCommand(app)->add_subcommand(
      "describe", "Every pair of a perception JSON scene with the learned models' outputs and hand-coded ON / IN");
  cmd->add_option("scene", opts->scene, "perception JSON scene (docs/perception-json.md)")->required()->check(kReadableFile);
  cmd->add_option("--model", opts->models, "learned model files (loci physics learn --out), one per relation")
      ->required()
      ->check(kReadableFile);
  cmd->add_option("--png", opts->png, "also write the table as a PNG (the reference's Fig. 4)");
  cmd->add_flag("--json", opts->json, "print JSON instead of a table");
  cmd->callback([opts]() { runDescribe(*opts); });
});

}  // namespace
}  // namespace loci::cli
