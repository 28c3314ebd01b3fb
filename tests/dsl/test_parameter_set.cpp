// Parameter sets: YAML documents and values set in code, layered; the semantic pass
// checks parameter paths against them.
#include "dsl/ground/parameter_set.h"

#include <gtest/gtest.h>

#include <vector>

#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"

namespace loci::dsl {
namespace {

TEST(ParameterSet, ValuesSetInCodeReadAsYaml) {
  ParameterSet set;
  set.set("shape/office/0", 0.25);
  set.set("shape.office.1", 0.75);  // '.' separates as '/' does
  const ParameterSet yaml = ParameterSet::fromText("shape:\n  office: [0.25, 0.75]\n");
  for (const ParameterSet* ps : std::vector<const ParameterSet*>{&set, &yaml}) {
    EXPECT_EQ(ps->lookup("shape/office/1"), 0.75);
    EXPECT_EQ(ps->lookup("shape/office"), std::nullopt);  // a mapping, not a number
    EXPECT_EQ(ps->explainMissing("shape/kitchen/0"), "no key 'kitchen' under 'shape'");
    EXPECT_EQ(ps->explainMissing("colour/office"), "no key 'colour'");
    EXPECT_EQ(ps->explainMissing("shape/office/1/x"), "no key 'x' under 'shape/office/1'");
    EXPECT_EQ(ps->explainMissing("shape/office"), "the value at 'shape/office' is not a number");
  }
  EXPECT_TRUE(ParameterSet().empty());
  EXPECT_FALSE(set.empty());
}

TEST(ParameterSet, LaterLayersOverrideEarlierOnes) {
  ParameterSet ps = ParameterSet::fromText("a: {b: 1, c: 2}\n");
  ps.set("a/b", 10);
  EXPECT_EQ(ps.lookup("a/b"), 10);
  EXPECT_EQ(ps.lookup("a/c"), 2);  // values over a document hide only what they set
  const ParameterSet copy = ps;
  ps.layer(ParameterSet::fromText("a: {c: 3}\n"));
  EXPECT_EQ(ps.lookup("a/c"), 3);
  EXPECT_EQ(ps.lookup("a/b"), 10);
  ps.set("a/c", 4);
  EXPECT_EQ(ps.lookup("a/c"), 4);
  EXPECT_EQ(copy.lookup("a/c"), 2);  // a copy keeps its own values
  ParameterSet shared = copy;
  shared.set("a/b", 20);
  EXPECT_EQ(copy.lookup("a/b"), 10);
  EXPECT_EQ(shared.lookup("a/b"), 20);
}

TEST(ParameterSet, KbCheckTriesEveryStateOfATableParameterPath) {
  const std::string text =
      "domain Category = {office, kitchen};\ndomain Shape = {square, round};\ntype Area;\n"
      "var category(a: Area): Category;\nvar shape(a: Area): Shape;\n"
      "cpt shape_given_category: shape(a) | category(a) for a: Area {\n"
      "  default: [param(\"shape/{$2}/square\"), param(\"shape/{$2}/round\")]\n}\n";
  const ParameterSet partial = ParameterSet::fromText("shape:\n  office: {square: 0.5, round: 0.5}\n");
  try {
    checkModel(parseModel(text, "kb.loci"), &partial);
    FAIL() << "no error";
  } catch (const SemanticError& e) {
    EXPECT_EQ(e.message(), "unknown parameter 'shape/kitchen/square': no key 'kitchen' under 'shape'");
    EXPECT_EQ(e.line(), 7u);
  }
  const ParameterSet full =
      ParameterSet::fromText("shape:\n  office: {square: 0.5, round: 0.5}\n  kitchen: {square: 0.2, round: 0.8}\n");
  EXPECT_NO_THROW(checkModel(parseModel(text, "kb.loci"), &full));
}

}  // namespace
}  // namespace loci::dsl
