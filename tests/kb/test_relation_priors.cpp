// Relation priors P(trajector ON / IN landmark class) in the layered knowledge: the
// shipped seed, layering and provenance, and errors naming the file, line and YAML path.
#include <gtest/gtest.h>

#include <sstream>

#include "engine/base/error.h"
#include "kb/default/knowledge_base.h"
#include "kb/yaml/knowledge_error.h"

namespace loci {
namespace {

const char* kGeneric = R"(categories: [office, kitchen]
relations:
  default: {on: 0.01}
  book:
    on: {table: 0.2, shelf: 0.5}
    in: {box: 0.3}
  cup:
    on: {table: 0.6}
)";

std::string errorOf(const std::string& relations) {
  try {
    KnowledgeBase::fromTexts({{"g.yaml", std::string("categories: [office]\nrelations:\n") + relations}});
  } catch (const KnowledgeError& e) {
    return e.what();
  }
  return "(no error)";
}

// The seed against the reference's Table I, conditioned on the room (see the comment in
// kb/default/conceptual-map.yaml): room 1 holds the book with 0.55, room 2 with 0.40.
TEST(RelationPriors, ShippedDefaultIsSeededFromTheReferenceExperiment) {
  const KnowledgeBase kb = KnowledgeBase::load({KnowledgeBase::defaultFile()});
  const RelationPriors& r = kb.knowledge().relations();
  const double room1 = 0.55, room2 = 0.40;
  EXPECT_NEAR(r.on("book", "bookcase"), 0.30 / room1, 5e-4);
  EXPECT_NEAR(r.in("book", "bookcase"), (0.05 + 0.05) / room1, 5e-4);
  EXPECT_NEAR(r.in("book", "box"), 0.15 / room1, 5e-4);
  EXPECT_NEAR(r.on("book", "table"), 0.05 / room2, 5e-4);
  EXPECT_NEAR(r.in("book", "crate"), 0.30 / room2, 5e-4);
  EXPECT_NEAR(r.in("book", "shelves"), 0.05 / room2, 5e-4);
  EXPECT_NEAR(r.on("box", "table"), 0.05 / 0.15, 5e-4);
  // In each room of the experiment the book is always on or in something.
  EXPECT_NEAR(r.on("book", "bookcase") + r.in("book", "bookcase") + r.in("book", "box"), 1.0, 2e-3);
  EXPECT_NEAR(r.on("book", "table") + r.in("book", "crate") + r.in("book", "shelves"), 1.0, 2e-3);
  EXPECT_EQ(r.in("book", "table"), 0.0);
  EXPECT_EQ(r.onLandmarks("book"), (std::vector<std::string>{"bookcase", "table"}));
  EXPECT_EQ(r.inLandmarks("book"), (std::vector<std::string>{"bookcase", "box", "crate", "shelves"}));
  const ValueOrigin o = kb.provenance("relations/book/in/crate");
  EXPECT_EQ(o.yamlPath, "relations/book/in/crate");
  EXPECT_FALSE(o.viaDefault);
  EXPECT_GT(o.line, 0u);
}

TEST(RelationPriors, SiteOverridesValueByValueWithProvenance) {
  const std::string site =
      "relations:\n"
      "  book:\n"
      "    on: {table: 0.4, desk: 0.35}\n"  // line 3: one changed, one new
      "  default: {in: 0.02}\n";           // line 4
  const KnowledgeBase kb = KnowledgeBase::fromTexts({{"generic.yaml", kGeneric}, {"site.yaml", site}});
  const RelationPriors& r = kb.knowledge().relations();
  EXPECT_DOUBLE_EQ(r.on("book", "table"), 0.4);
  EXPECT_DOUBLE_EQ(r.on("book", "desk"), 0.35);
  EXPECT_DOUBLE_EQ(r.on("book", "shelf"), 0.5);  // untouched generic values
  EXPECT_DOUBLE_EQ(r.in("book", "box"), 0.3);
  EXPECT_DOUBLE_EQ(r.on("cup", "table"), 0.6);
  EXPECT_DOUBLE_EQ(r.on("cup", "shelf"), 0.01);  // defaults: generic ON, site IN
  EXPECT_DOUBLE_EQ(r.in("cup", "box"), 0.02);
  EXPECT_FALSE(r.listedOn("cup", "shelf").has_value());
  EXPECT_EQ(r.listedIn("book", "box"), 0.3);

  const ValueOrigin changed = kb.provenance("relations/book/on/table");
  EXPECT_EQ(changed.file, "site.yaml");
  EXPECT_EQ(changed.layer, 1u);
  EXPECT_EQ(changed.line, 3u);
  const ValueOrigin kept = kb.provenance("relations/book/on/shelf");
  EXPECT_EQ(kept.file, "generic.yaml");
  EXPECT_EQ(kept.line, 5u);
  const ValueOrigin viaOn = kb.provenance("relations/cup/on/shelf");
  EXPECT_TRUE(viaOn.viaDefault);
  EXPECT_EQ(viaOn.yamlPath, "relations/default/on");
  EXPECT_EQ(viaOn.file, "generic.yaml");
  const ValueOrigin viaIn = kb.provenance("relations/cup/in/box");
  EXPECT_TRUE(viaIn.viaDefault);
  EXPECT_EQ(viaIn.file, "site.yaml");
  EXPECT_EQ(viaIn.line, 4u);

  // Without a default for the relation nothing supplies an unlisted pair: the value is
  // 0 and provenance says so.
  const KnowledgeBase bare = KnowledgeBase::fromTexts({{"g.yaml", "categories: [office]\nrelations:\n  book:\n    in: {box: 0.3}\n"}});
  EXPECT_EQ(bare.knowledge().relations().on("book", "table"), 0.0);
  EXPECT_THROW(bare.provenance("relations/book/on/table"), InvalidArgument);
  EXPECT_THROW(bare.provenance("relations/book/under/table"), InvalidArgument);

  std::ostringstream os;
  kb.knowledge().print(os);
  EXPECT_NE(os.str().find("book ON desk: 0.35"), std::string::npos) << os.str();
  EXPECT_FALSE(kb.knowledge().equals(bare.knowledge()));
}

TEST(RelationPriors, BadValuesNameTheFileLineAndPath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  book:\n    on: {table: 1.5}\n", "g.yaml:4: relations/book/on/table: probability 1.500000 is outside [0, 1]"},
      {"  book:\n    on: {table: -0.1}\n", "relations/book/on/table: probability"},
      {"  book:\n    on: {table: often}\n", "g.yaml:4: relations/book/on/table: expected a number"},
      {"  book:\n    under: {table: 0.2}\n", "relations/book/under: unknown key 'under'"},
      {"  book:\n    on: 0.2\n", "relations/book/on: expected a mapping"},
      {"  book:\n    on: {default: 0.2}\n", "relations/book/on/default: 'default' is reserved"},
      {"  default: {on: 2}\n", "g.yaml:3: relations/default/on: probability"},
      {"  book: 0.3\n", "relations/book: expected a mapping"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string e = errorOf(yaml);
    EXPECT_NE(e.find(expected), std::string::npos) << e;
  }
  EXPECT_THROW(RelationPriors({{{"book", "table"}, 1.2}}, {}), InvalidArgument);
  EXPECT_THROW(RelationPriors({}, {}, 0.0, -0.5), InvalidArgument);
}

}  // namespace
}  // namespace loci
