// `loci physics features [--json] [--markdown]`: the 93 relation features by index, their
// short names and what each group holds (the table of docs/physics.md is its output).
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/physics_command.h"
#include "perception/relation_features.h"

namespace loci::cli {
namespace {

struct FeaturesOptions {
  bool json = false, markdown = false;
};

void runFeatures(const FeaturesOptions& o) {
  const auto& names = RelationFeatures::names();
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  if (o.markdown) std::cout << "| index | name | meaning |\n|---|---|---|\n";
  for (const auto& g : RelationFeatures::groups())
    for (std::size_t k = 0; k < g.count; ++k) {
      const std::size_t i = g.first + k;
      const std::string& name = names[i - 1];
      if (o.json) {
        all.push_back({{"index", i}, {"name", name}, {"group", g.name}, {"meaning", g.meaning}});
      } else if (o.markdown) {
        std::cout << "| " << i << " | `" << name << "` | " << (k == 0 ? g.meaning : "") << " |\n";
      } else {
        std::cout << i << "\t" << name << (k == 0 ? "\t" + g.meaning : "") << "\n";
      }
    }
  if (o.json) std::cout << all.dump(2) << "\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<FeaturesOptions>();
  CLI::App* cmd = physicsCommand(app)->add_subcommand("features", "List the 93 relation features by index");
  cmd->add_flag("--json", opts->json, "print a JSON array of {index, name, group, meaning}");
  cmd->add_flag("--markdown", opts->markdown, "print the table of docs/physics.md");
  cmd->callback([opts]() { runFeatures(*opts); });
});

}  // namespace
}  // namespace loci::cli
