// `loci kb --kb FILE.yaml... [--key PATH]... [--json]`: loads and validates stacked
// knowledge files (docs/knowledge-base.md), prints what they define, and for each --key
// the value and where it came from (file, line, YAML path; "default" when a default
// entry supplies it). A checking aid for site-specific knowledge files.
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "cli/command_registry.h"
#include "cli/readable_file.h"
#include "kb/default/knowledge_base.h"

namespace loci::cli {
namespace {

// P(at least one object of class k | category c) = 1 - exp(-lambda_k(c)), [k][c].
std::vector<std::vector<double>> presenceTable(const DefaultKnowledge& k) {
  std::vector<std::vector<double>> t;
  for (const auto& oc : k.objectClasses()) {
    std::vector<double> row;
    for (std::size_t c = 0; c < k.numCategories(); ++c) row.push_back(oc.presence(c));
    t.push_back(std::move(row));
  }
  return t;
}

struct KbOptions {
  std::vector<std::string> files;
  std::vector<std::string> keys;
  bool json = false;
};

// The value as written at the origin (a scalar, a row, ...), in YAML flow style.
std::string valueText(const KnowledgeBase& kb, const ValueOrigin& o) {
  const LayeredYaml::Node* n = kb.layers().find(o.yamlPath);
  if (!n || n->kind != LayeredYaml::Kind::Leaf) return "";
  YAML::Emitter e;
  e << YAML::Flow << n->value;
  return e.c_str();
}

void runKb(const KbOptions& o) {
  const KnowledgeBase kb = KnowledgeBase::load(o.files);
  const DefaultKnowledge& k = kb.knowledge();
  if (o.json) {
    nlohmann::ordered_json out;
    out["files"] = kb.files();
    out["categories"] = k.categories();
    out["properties"] = nlohmann::ordered_json::object();
    for (const auto& p : k.properties()) out["properties"][p.name()] = p.values();
    out["object_classes"] = nlohmann::ordered_json::array();
    for (const auto& c : k.objectClasses()) out["object_classes"].push_back(c.name());
    // For planners: P(present | category), per class and category.
    out["presence_given_category"] = nlohmann::ordered_json::object();
    const auto pt = presenceTable(k);
    for (std::size_t i = 0; i < pt.size(); ++i) {
      auto& row = out["presence_given_category"][k.objectClasses()[i].name()];
      for (std::size_t c = 0; c < k.numCategories(); ++c) row[k.categories()[c]] = pt[i][c];
    }
    out["provenance"] = nlohmann::ordered_json::object();
    for (const auto& key : o.keys) {
      const ValueOrigin v = kb.provenance(key);
      out["provenance"][key] = {{"file", v.file},       {"layer", v.layer},
                                {"line", v.line},       {"yaml_path", v.yamlPath},
                                {"via_default", v.viaDefault}, {"value", valueText(kb, v)}};
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  for (std::size_t i = 0; i < kb.files().size(); ++i) std::cout << "layer " << i << ": " << kb.files()[i] << "\n";
  std::cout << k.numCategories() << " categories:";
  for (const auto& c : k.categories()) std::cout << " " << c;
  std::cout << "\n";
  for (const auto& p : k.properties()) {
    std::cout << "property " << p.name() << " (" << p.numValues() << " values):";
    for (const auto& v : p.values()) std::cout << " " << v;
    std::cout << "\n";
  }
  std::cout << k.objectClasses().size() << " object classes:";
  for (const auto& c : k.objectClasses()) std::cout << " " << c.name();
  std::cout << "\n";
  std::cout << "P(at least one | category):\n" << std::left << std::setw(18) << "category";
  for (const auto& c : k.objectClasses()) std::cout << std::right << std::setw(12) << c.name();
  std::cout << "\n";
  const auto pt = presenceTable(k);
  for (std::size_t c = 0; c < k.numCategories(); ++c) {
    std::cout << std::left << std::setw(18) << k.categories()[c] << std::right << std::fixed << std::setprecision(3);
    for (const auto& row : pt) std::cout << std::setw(12) << row[c];
    std::cout << "\n";
  }
  std::cout << std::defaultfloat;
  for (const auto& key : o.keys) {
    const ValueOrigin v = kb.provenance(key);
    std::cout << key << " = " << valueText(kb, v) << "    (" << v.file << ":" << v.line << ": " << v.yamlPath
              << (v.viaDefault ? ", default" : "") << ")\n";
  }
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto opts = std::make_shared<KbOptions>();
  CLI::App* cmd = app.add_subcommand("kb", "Check stacked knowledge files and show where values come from");
  cmd->add_option("--kb", opts->files, "knowledge YAML files, generic first (docs/knowledge-base.md)")
      ->required()
      ->expected(1, -1)
      ->check(kReadableFile);
  cmd->add_option("--key", opts->keys, "YAML path of a value to trace, e.g. connectivity/hallway/kitchen");
  cmd->add_flag("--json", opts->json, "print JSON instead of text");
  cmd->callback([opts]() { runKb(*opts); });
});

}  // namespace
}  // namespace loci::cli
