// The parser: every construct of the language parses into the expected Program, and
// syntax errors name file:line:column with the line, a caret and what was expected.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dsl/parser/parse.h"

namespace loci::dsl {
namespace {

const char* kAll = R"(# every construct
include "other.loci";
domain Category = {office, corridor, kitchen};
domain Count = 0..3;
type Area, Object;
relation adjacent(Area, Area);
const strength = 2.5;   // a constant
const lambda_office = param("objects/computer/office");
var category(a: Area): Category;
var present(a: Area): bool where !adjacent(a, a);
var n(a: Area): Count;
evidence seen(a: Area) -> present(a);
cpt prior: category(a) for a: Area { [0.2, 0.5, 0.3] }
poisson objects: n(a) | category(a) for a: Area {
  office: lambda_office, corridor: 0.1, kitchen: 0.5
}
function has: present(a) | n(a) for a: Area { 0: false; default: true }
potential link: category(a), category(b) for a: Area, b: Area where adjacent(a, b) {
  (office, corridor): strength
  default: 1
}
formula f weight 1.5: forall a: Area. present(a) <-> category(a) == office | !(category(a) != kitchen);
formula g prob 0.9: forall a: Area. exists b: Area where adjacent(a, b). present(b) -> present(a) -> true;
formula h hard: forall a: Area. not present(a) or n(a) == 3 and false;
)";

TEST(Parser, EveryConstruct) {
  Program p = parseModel(kAll, "all.loci");
  ASSERT_EQ(p.statements.size(), 19u);
  const auto& inc = std::get<IncludeDecl>(p.statements[0]);
  EXPECT_EQ(inc.path, "other.loci");
  EXPECT_EQ(inc.pos.line, 2u);
  EXPECT_EQ(inc.pos.column, 1u);
  const auto& cat = std::get<DomainDecl>(p.statements[1]);
  EXPECT_EQ(cat.states, (std::vector<std::string>{"office", "corridor", "kitchen"}));
  const auto& count = std::get<DomainDecl>(p.statements[2]);
  EXPECT_TRUE(count.isRange);
  EXPECT_EQ(count.states, (std::vector<std::string>{"0", "1", "2", "3"}));
  EXPECT_EQ(std::get<TypeDecl>(p.statements[3]).name, "Area");
  EXPECT_EQ(std::get<TypeDecl>(p.statements[4]).name, "Object");
  EXPECT_EQ(std::get<RelationDecl>(p.statements[5]).types, (std::vector<std::string>{"Area", "Area"}));
  EXPECT_EQ(std::get<ConstDecl>(p.statements[6]).value.number, 2.5);
  EXPECT_EQ(std::get<ConstDecl>(p.statements[7]).value.kind, Value::Kind::Param);
  EXPECT_EQ(std::get<ConstDecl>(p.statements[7]).value.text, "objects/computer/office");
  const auto& present = std::get<VarDecl>(p.statements[9]);
  ASSERT_TRUE(present.condition.has_value());
  EXPECT_EQ(present.condition->kind, Formula::Kind::Not);
  const auto& seen = std::get<EvidenceDecl>(p.statements[11]);
  EXPECT_EQ(seen.target.name, "present");
  const auto& prior = std::get<FactorDecl>(p.statements[12]);
  EXPECT_EQ(prior.kind, FactorDecl::Kind::Cpt);
  ASSERT_EQ(prior.entries.size(), 1u);
  EXPECT_TRUE(prior.entries[0].key.empty());
  EXPECT_EQ(prior.entries[0].values.size(), 3u);
  const auto& objects = std::get<FactorDecl>(p.statements[13]);
  EXPECT_EQ(objects.kind, FactorDecl::Kind::Poisson);
  ASSERT_EQ(objects.entries.size(), 3u);
  EXPECT_EQ(objects.entries[0].key, (std::vector<std::string>{"office"}));
  EXPECT_EQ(objects.entries[0].values[0].kind, Value::Kind::Name);
  EXPECT_EQ(objects.parents.size(), 1u);
  const auto& has = std::get<FactorDecl>(p.statements[14]);
  EXPECT_EQ(has.entries[0].key, (std::vector<std::string>{"0"}));
  EXPECT_EQ(has.entries[1].key, (std::vector<std::string>{"default"}));
  const auto& link = std::get<FactorDecl>(p.statements[15]);
  EXPECT_EQ(link.children.size(), 2u);
  EXPECT_EQ(link.entries[0].key, (std::vector<std::string>{"office", "corridor"}));
  EXPECT_EQ(link.entries[0].pos.line, 19u);
  EXPECT_EQ(link.entries[0].pos.column, 3u);
  // f: forall a. (present(a) <-> (category(a) == office | !(category(a) != kitchen)))
  const auto& f = std::get<FormulaDecl>(p.statements[16]);
  EXPECT_EQ(f.mode, FormulaDecl::Mode::LogWeight);
  EXPECT_EQ(f.weight.number, 1.5);
  ASSERT_EQ(f.body.kind, Formula::Kind::Forall);
  const Formula& iff = f.body.children[0];
  ASSERT_EQ(iff.kind, Formula::Kind::Iff);
  EXPECT_EQ(iff.children[0].kind, Formula::Kind::Atom);
  ASSERT_EQ(iff.children[1].kind, Formula::Kind::Or);
  EXPECT_EQ(iff.children[1].children[0].kind, Formula::Kind::Equal);
  EXPECT_EQ(iff.children[1].children[0].rhsName, "office");
  EXPECT_EQ(iff.children[1].children[1].kind, Formula::Kind::Not);
  EXPECT_EQ(iff.children[1].children[1].children[0].kind, Formula::Kind::NotEqual);
  // g: implication is right associative, exists has a condition.
  const auto& g = std::get<FormulaDecl>(p.statements[17]);
  EXPECT_EQ(g.mode, FormulaDecl::Mode::Probability);
  const Formula& ex = g.body.children[0];
  ASSERT_EQ(ex.kind, Formula::Kind::Exists);
  EXPECT_TRUE(ex.hasCondition);
  ASSERT_EQ(ex.children[0].kind, Formula::Kind::Implies);
  EXPECT_EQ(ex.children[0].children[1].kind, Formula::Kind::Implies);
  EXPECT_EQ(ex.children[0].children[1].children[1].kind, Formula::Kind::True);
  // h: and binds tighter than or; words and symbols mean the same.
  const auto& h = std::get<FormulaDecl>(p.statements[18]);
  EXPECT_EQ(h.mode, FormulaDecl::Mode::Hard);
  const Formula& orNode = h.body.children[0];
  ASSERT_EQ(orNode.kind, Formula::Kind::Or);
  EXPECT_EQ(orNode.children[0].kind, Formula::Kind::Not);
  ASSERT_EQ(orNode.children[1].kind, Formula::Kind::And);
  EXPECT_EQ(orNode.children[1].children[1].kind, Formula::Kind::False);
}

TEST(Parser, ShippedAxiomModelParses) {
  std::ifstream in(std::string(LOCI_SOURCE_DIR) + "/models/spatial_axioms.loci");
  std::stringstream ss;
  ss << in.rdbuf();
  Program p = parseModel(ss.str(), "spatial_axioms.loci");
  std::size_t formulas = 0;
  for (const auto& s : p.statements) formulas += std::holds_alternative<FormulaDecl>(s);
  EXPECT_EQ(formulas, 12u);
}

TEST(Parser, SyntaxErrorNamesPositionLineCaretAndExpectation) {
  try {
    parseModel("type Object;\nvar On(x: Object, y: Object) bool;\n", "m.loci");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "m.loci");
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 30u);
    EXPECT_EQ(std::string(e.what()),
              "m.loci:2:30: error: expected ':', found 'bool'\n"
              "  var On(x: Object, y: Object) bool;\n"
              "                               ^");
  }
}

TEST(Parser, UnknownStatementIsAnError) {
  EXPECT_THROW(parseModel("type A;\nvariable x(a: A): bool;\n", "m.loci"), ParseError);
  EXPECT_THROW(parseModel("formula f hard: forall x: A. ;", "m.loci"), ParseError);
  EXPECT_THROW(parseModel("domain D = {a, b", "m.loci"), ParseError);
}

TEST(Parser, LoadFollowsIncludesOnce) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream(dir + "/loci_inc_a.loci") << "include \"loci_inc_b.loci\";\ntype A;\n";
    std::ofstream(dir + "/loci_inc_b.loci") << "include \"loci_inc_a.loci\";\ntype B;\n";
  }
  Program p = loadModels({dir + "/loci_inc_a.loci"});
  std::size_t types = 0;
  for (const auto& s : p.statements) types += std::holds_alternative<TypeDecl>(s);
  EXPECT_EQ(types, 2u);
  EXPECT_EQ(p.sources.size(), 2u);
}

}  // namespace
}  // namespace loci::dsl
