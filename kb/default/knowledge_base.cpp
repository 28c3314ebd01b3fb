#include "kb/default/knowledge_base.h"

#include <ostream>

#include <yaml-cpp/yaml.h>

#include "engine/base/data_files.h"
#include "engine/base/error.h"
#include "engine/base/input_file.h"
#include "engine/base/yaml_structure.h"
#include "kb/default/default_knowledge_reader.h"
#include "kb/default/learned_layer.h"

namespace loci {

namespace {

std::vector<std::string> segments(const std::string& key) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = key.find('/', start);
    out.push_back(key.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

namespace {

// yaml-cpp reports odd input with its own exceptions; callers get a loci::FormatError.
template <class AddLayers>
KnowledgeBase build(AddLayers add, const std::string& lastName,
                    KnowledgeBase (*make)(LayeredYaml, DefaultKnowledge)) {
  LayeredYaml layers(DefaultKnowledgeReader::rules());
  try {
    add(layers);
    DefaultKnowledge k = DefaultKnowledgeReader::read(layers);
    return make(std::move(layers), std::move(k));
  } catch (const YAML::Exception& e) {
    const std::string file = layers.files().empty() ? lastName : layers.files().back();
    throw FormatError(file, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, e.msg);
  }
}

}  // namespace

KnowledgeBase KnowledgeBase::load(const std::vector<std::string>& files) {
  LOCI_REQUIRE(!files.empty(), "no knowledge files given");
  // A learned layer (loci learn --out) stacks like a site file, in the knowledge's layout.
  return build([&](LayeredYaml& l) { for (const auto& f : files) l.addFile(f, &LearnedLayer::asKnowledge); },
               files.back(), &KnowledgeBase::make);
}

KnowledgeBase KnowledgeBase::fromTexts(const std::vector<std::pair<std::string, std::string>>& namedTexts) {
  LOCI_REQUIRE(!namedTexts.empty(), "no knowledge texts given");
  return build([&](LayeredYaml& l) { for (const auto& [name, text] : namedTexts) l.addText(text, name); },
               namedTexts.back().first, &KnowledgeBase::make);
}

void KnowledgeBase::print(std::ostream& os) const {
  for (std::size_t i = 0; i < files().size(); ++i) os << "layer " << i << ": " << files()[i] << "\n";
  knowledge_.print(os);
}

std::string KnowledgeBase::defaultFile() { return DataFiles::find("kb/default/conceptual-map.yaml"); }

bool KnowledgeBase::isKnowledgeFile(const std::string& file) {
  YAML::Node doc;
  // Through readRegularFile: a device such as /dev/zero would never end.
  const std::string text = readRegularFile(file, YamlLimits{}.maxFileBytes, "knowledge or parameter file");
  // Before the load, which fails without a position on nesting past yaml-cpp's own limit.
  if (const auto problem = findYamlStructureProblem(text, YamlLimits{}))
    throw FormatError(file, problem->line, (problem->path.empty() ? "(top)" : problem->path) + ": " + problem->message);
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw FormatError(file, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, e.msg);
  }
  const YAML::Node& root = doc;  // const: operator[] must not add the key
  if (!root.IsMap() || !root["schema"] || !root["schema"].IsScalar()) return false;
  const std::string schema = DefaultKnowledgeReader::kSchema;
  return root["schema"].Scalar().rfind(schema.substr(0, schema.find('/') + 1), 0) == 0;
}

ValueOrigin KnowledgeBase::provenance(const std::string& key) const {
  const auto s = segments(key);
  const auto isCategory = [&](const std::string& c) { return knowledge_.categoryIndex(c).has_value(); };
  if (s.size() == 3 && s[0] == "connectivity" && isCategory(s[1]) && isCategory(s[2])) {
    // Either order may be written; the later layer wins (as in the reader).
    const LayeredYaml::Node* ab = layers_.find(key);
    const LayeredYaml::Node* ba = layers_.find("connectivity/" + s[2] + "/" + s[1]);
    if (ab && ba) return (ba->origin.layer > ab->origin.layer ? ba : ab)->origin;
    if (ab || ba) return (ab ? ab : ba)->origin;
  }
  if (const LayeredYaml::Node* n = layers_.find(key)) return n->origin;
  const auto viaDefault = [&](const std::string& dkey) {
    const LayeredYaml::Node* d = layers_.find(dkey);
    if (!d) throw InvalidArgument("no knowledge value at '" + key + "' and no default '" + dkey + "'");
    ValueOrigin o = d->origin;
    o.viaDefault = true;
    return o;
  };
  if (s.size() == 3 && s[0] == "connectivity" && isCategory(s[1]) && isCategory(s[2]))
    return viaDefault("connectivity/default");
  if (s.size() == 4 && s[0] == "properties" && s[2] == "given" && knowledge_.findProperty(s[1]) && isCategory(s[3]))
    return viaDefault("properties/" + s[1] + "/default");
  if (s.size() == 5 && s[0] == "objects" && s[1] == "classes" && s[3] == "given" &&
      knowledge_.findObjectClass(s[2]) && isCategory(s[4]))
    return viaDefault("objects/default_presence");
  if (s.size() == 4 && s[0] == "detectors" && knowledge_.findObjectClass(s[2]) &&
      (s[3] == "true_positive" || s[3] == "true_negative"))
    return viaDefault("detectors/default/" + s[3]);
  if (s.size() == 4 && s[0] == "relations" && s[1] != "default" && (s[2] == "on" || s[2] == "in"))
    return viaDefault("relations/default/" + s[2]);
  throw InvalidArgument("no knowledge value at '" + key +
                        "' (keys are YAML paths such as connectivity/A/B, properties/P/given/C, "
                        "objects/classes/K/given/C, detectors/CONTEXT/K/true_positive, relations/T/on/L; "
                        "docs/knowledge-base.md)");
}

}  // namespace loci
