#include "cli/model_inputs.h"
#include "cli/readable_file.h"

#include "dsl/ground/grounder.h"
#include "dsl/ground/instances.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map_grounding.h"
#include "scene/spatial_axiom_model.h"

namespace loci::cli {

void ModelInputs::addOptions(CLI::App& cmd, bool withInstances) {
  cmd.add_option("models", models, "Model files (.loci); includes are followed")->required()->check(kReadableFile);
  cmd.add_option("--kb", kb,
                 "Parameter YAML or knowledge file (schema: loci-knowledge/1) for param(\"...\"); repeatable, "
                 "later files override")
      ->check(kReadableFile);
  if (withInstances)
    cmd.add_option("--instances", instances, "Instances JSON (docs/instances-json.md)")->required()->check(kReadableFile);
  cmd.add_option("--max-nesting", limits.maxNesting, "Deepest formula nesting accepted")->capture_default_str();
  cmd.add_option("--max-model-bytes", limits.maxFileBytes, "Largest model file accepted, in bytes")->capture_default_str();
  cmd.add_option("--max-include-depth", limits.maxIncludeDepth, "Longest chain of included files")->capture_default_str();
  cmd.add_option("--max-range-states", limits.maxRangeStates, "Most states of a range domain lo..hi")->capture_default_str();
  cmd.add_option("--max-table-entries", limits.maxTableEntries, "Most entries of one table template")->capture_default_str();
  timings.addTo(cmd);
}

std::unique_ptr<dsl::ParameterSet> ModelInputs::parameters() const {
  if (kb.empty()) return nullptr;
  std::vector<std::string> knowledge;
  std::vector<bool> isKnowledge;
  for (const auto& f : kb) {
    isKnowledge.push_back(KnowledgeBase::isKnowledgeFile(f));
    if (isKnowledge.back()) knowledge.push_back(f);
  }
  // In command-line order; the knowledge base, built from all knowledge files, stands
  // where its last file stands.
  auto ps = std::make_unique<dsl::ParameterSet>();
  std::size_t seen = 0;
  for (std::size_t i = 0; i < kb.size(); ++i) {
    if (!isKnowledge[i]) ps->layer(dsl::ParameterSet::fromFiles({kb[i]}));
    else if (++seen == knowledge.size()) {
      const KnowledgeBase kbase = KnowledgeBase::load(knowledge);
      ps->layer(ConceptualMapGrounding::parameters(kbase.knowledge()));
      // The class-pair priors at the paths models/spatial_classes.loci reads, as `loci
      // scene --kb` sets them (the two sets of paths do not overlap).
      ps->layer(classPriorParameters(kbase.knowledge().relations()));
    }
  }
  return ps;
}

dsl::Model ModelInputs::check() const {
  timings.stage("read");
  auto ps = parameters();
  return dsl::checkModel(dsl::loadModels(models, limits), ps.get(), limits);
}

dsl::GroundModel ModelInputs::ground() const {
  timings.stage("read");
  auto ps = parameters();
  const dsl::Model model = dsl::checkModel(dsl::loadModels(models, limits), ps.get(), limits);
  timings.stage("ground");
  return dsl::Grounder().ground(model, dsl::Instances::fromFile(instances), ps.get());
}

}  // namespace loci::cli
