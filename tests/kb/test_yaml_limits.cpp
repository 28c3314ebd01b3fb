// The YAML readers refuse a cycle through an alias, nesting past the limit and
// duplicate keys, naming the file, the line and the YAML path, before any merge or
// lookup walks the tree: the knowledge layers (LayeredYaml) and the model parameters
// (ParameterSet).
#include <gtest/gtest.h>

#include "dsl/semantic/parameter_set.h"
#include "kb/yaml/knowledge_error.h"
#include "kb/yaml/layered_yaml.h"

namespace loci {
namespace {

KnowledgeError layeredError(const std::string& text, YamlLimits limits = {}) {
  LayeredYaml layers({}, limits);
  try {
    layers.addText(text, "site.yaml");
  } catch (const KnowledgeError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return KnowledgeError("", 0, "", "");
}

TEST(LayeredYamlLimits, ACycleIsRefusedBeforeTheMerge) {
  const KnowledgeError e = layeredError("categories: [office]\nrooms: &r\n  office:\n    next: *r\n");
  EXPECT_EQ(e.file(), "site.yaml");
  EXPECT_EQ(e.line(), 4u);
  EXPECT_EQ(e.yamlPath(), "rooms/office/next");
  EXPECT_EQ(layeredError("x: &c {<<: *c}").yamlPath(), "x/<<");
}

TEST(LayeredYamlLimits, DepthIsBoundedAndRaisable) {
  const std::string deep = "a: " + std::string(70, '[') + std::string(70, ']');
  EXPECT_EQ(layeredError(deep).line(), 1u);
  YamlLimits limits;
  limits.maxDepth = 100;
  LayeredYaml layers({}, limits);
  EXPECT_NO_THROW(layers.addText(deep, "deep.yaml"));
}

TEST(LayeredYamlLimits, ATopLevelKeyGivenTwiceIsRefused) {
  const KnowledgeError e = layeredError("categories: [office]\nshape: {}\ncategories: [kitchen]\n");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(e.yamlPath(), "categories");
}

TEST(ParameterSetLimits, ACycleIsRefusedWithItsLineAndPath) {
  try {
    dsl::ParameterSet::fromText("ok: 1\na: &c {k: *c}\n", "params.yaml");
    ADD_FAILURE() << "no error";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "params.yaml");
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(std::string(e.what()).find("a/k: an alias refers to a node that contains it"), std::string::npos);
  }
  EXPECT_EQ(dsl::ParameterSet::fromText("b: &b {x: 2}\nc: *b\n").lookup("c/x"), 2.0);
}

}  // namespace
}  // namespace loci
