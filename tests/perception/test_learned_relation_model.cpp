// LearnedRelationModel: its value against a direct logistic computation, the YAML read
// back, malformed model files named by file, line and key path, the ON / IN mapping,
// and perceiveSparse with learned models in place of the hand-coded ON and IN.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/base/error.h"
#include "perception/learned_perception.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

LearnedRelationModel sepModel(const std::string& relation) {
  LearnedRelationModel m;
  m.relation = relation;
  m.bias = 1.5;
  m.terms.push_back({40, "sep", 0.01, 0.02, -4.0, 0.1});         // close: likely
  m.terms.push_back({81, "containment", 0.1, 0.3, 2.0, 0.2});  // inside: likely
  m.provenance.data = "data.jsonl";
  m.provenance.scenes = 3;
  m.provenance.stop = "converged";
  return m;
}

TEST(LearnedRelationModel, ValueIsTheLogisticOfTheStandardisedFeatures) {
  const LearnedRelationModel m = sepModel("FOR");
  RelationFeatures::Vector f = RelationFeatures::Vector::Constant(7.0);  // other features carry no weight
  f(39) = 0.05, f(80) = 0.4;
  const double a = 1.5 - 4.0 * (0.05 - 0.01) / 0.02 + 2.0 * (0.4 - 0.1) / 0.3;
  EXPECT_NEAR(m.logit(f), a, 1e-12);
  EXPECT_NEAR(m.value(f), 1.0 / (1.0 + std::exp(-a)), 1e-12);
  f(39) = -1e6;  // far out: saturates without overflow
  EXPECT_EQ(m.value(f), 1.0);
}

TEST(LearnedRelationModel, YamlRoundTripAndMalformedFiles) {
  const testing::TempDir dir("loci-learned-model");
  const std::string path = (dir.path() / "m.yaml").string();
  LearnedRelationModel m = sepModel("CON");
  m.provenance.excludedTypes = {"sphere"};
  m.save(path);
  const LearnedRelationModel back = LearnedRelationModel::load(path);
  EXPECT_TRUE(back.equals(m));
  EXPECT_EQ(back.provenance.excludedTypes, std::vector<std::string>{"sphere"});

  const std::string head = "format: loci-learned-relation\nversion: 1\nrelation: FOR\nthreshold: 0.5\nbias: 1\nbias_stddev: 0\n";
  const std::string prov = "provenance: {data: d, scenes: 1, pairs: 2, positives: 1, excluded_types: [], stop: converged, iterations: 3, restarts: 0}\n";
  const auto expectError = [&](const std::string& name, const std::string& text, const std::string& what) {
    const std::string file = dir.write(name, text);
    try {
      LearnedRelationModel::load(file);
      ADD_FAILURE() << name << ": expected a FormatError";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(file + ":"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  const std::string ok = "features:\n  - {index: 40, name: sep, mean: 0, scale: 1, weight: 2, stddev: 0.1}\n";
  EXPECT_NO_THROW(LearnedRelationModel::load(dir.write("ok.yaml", head + ok + prov)));
  expectError("scale.yaml", head + "features:\n  - {index: 40, name: sep, mean: 0, scale: 0, weight: 2, stddev: 0}\n" + prov,
              ":8: /features/0/scale: expected a positive number");
  expectError("name.yaml", head + "features:\n  - {index: 40, name: dist, mean: 0, scale: 1, weight: 2, stddev: 0}\n" + prov,
              "/features/0/name: feature 40 is 'sep', not 'dist'");
  expectError("index.yaml", head + "features:\n  - {index: 94, name: sep, mean: 0, scale: 1, weight: 2, stddev: 0}\n" + prov,
              "/features/0/index: expected a feature index from 1 to 93");
  expectError("twice.yaml", head + ok + "  - {index: 40, name: sep, mean: 0, scale: 1, weight: 1, stddev: 0}\n" + prov,
              "/features/1: feature 40 is listed twice");
  expectError("relation.yaml", "format: loci-learned-relation\nversion: 1\nrelation: ON\n", ":3: /relation: expected FOR");
  expectError("format.yaml", "format: something\n", "/format: expected 'loci-learned-relation'");
  expectError("weight.yaml", head + "features:\n  - {index: 40, name: sep, mean: 0, scale: 1, weight: .nan, stddev: 0}\n" + prov,
              "/features/0/weight: expected a finite number");
  expectError("missing.yaml", head + ok, "missing key 'provenance'");
  expectError("syntax.yaml", "format: [unclosed\n", "YAML syntax");
  EXPECT_THROW(LearnedRelationModel::load((dir.path() / "absent.yaml").string()), FormatError);
  const std::string second = dir.write("second.yaml", head + ok + prov);
  EXPECT_THROW(LearnedRelationModel::loadAll({second, second}), InvalidArgument);
}

TEST(LearnedRelationModel, OnFromForElseSupAndInFromConElsePro) {
  const std::vector<LearnedRelationModel> all = {sepModel("LOC"), sepModel("SUP"), sepModel("PRO"), sepModel("FOR"),
                                                 sepModel("CON")};
  const LearnedPerception p = LearnedPerception::from(all);
  ASSERT_TRUE(p.on && p.in);
  EXPECT_EQ(p.on->relation, "FOR");
  EXPECT_EQ(p.in->relation, "CON");
  const LearnedPerception q = LearnedPerception::from({sepModel("SUP"), sepModel("PRO")});
  EXPECT_EQ(q.on->relation, "SUP");
  EXPECT_EQ(q.in->relation, "PRO");
  const LearnedPerception onlyOn = LearnedPerception::from({sepModel("SUP")});
  EXPECT_TRUE(onlyOn.on && !onlyOn.in);
  EXPECT_TRUE(LearnedPerception::from({}).empty());
  EXPECT_THROW(LearnedPerception::from({sepModel("LOC")}), InvalidArgument);
}

Scene bookOnTableAndFarBox() {
  Scene s;
  const auto add = [&](const std::string& id, bool base, const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
    SceneObject o;
    o.id = id;
    o.base = base;
    o.geometry = GeometrySpec::box(size);
    o.pose = Pose{};
    o.pose->position = at;
    s.objects.push_back(o);
  };
  add("table", true, {1.0, 1.0, 0.05}, {0, 0, 0.7});
  add("book", false, {0.2, 0.15, 0.04}, {0, 0, 0.745});
  add("box", false, {0.1, 0.1, 0.1}, {3.0, 0, 0.05});  // on no table, far from both
  return s;
}

TEST(PerceiveSparse, LearnedModelsReplaceTheHandCodedOnAndIn) {
  const Scene s = bookOnTableAndFarBox();
  LearnedPerception p;
  p.on = std::make_shared<LearnedRelationModel>(sepModel("FOR"));
  const std::vector<PerceivedRelation> learned = perceiveLearnedSparse(s, PerceptionParams{}, p);
  const std::vector<PerceivedRelation> hand = perceiveSparse(s);
  const RelationFeatures features;
  const FeatureBody book = features.prepare(*s.objects[1].geometry, *s.objects[1].pose);
  const FeatureBody table = features.prepare(*s.objects[0].geometry, *s.objects[0].pose);
  bool sawOn = false;
  for (const auto& r : learned) {
    EXPECT_NE(r.trajector, 2u);  // the far box: exactly 0 both ways, as with the hand-coded models
    EXPECT_NE(r.landmark, 2u);
    if (r.relation == SpatialRelation::On && r.trajector == 1 && r.landmark == 0) {
      sawOn = true;
      EXPECT_NEAR(*r.p, sepModel("FOR").value(features.compute(book, table)), 1e-12);
      EXPECT_EQ(r.source, PerceptionSource::Geometry);
    }
    if (r.relation == SpatialRelation::In)  // IN stays hand-coded
      for (const auto& h : hand)
        if (h.relation == r.relation && h.trajector == r.trajector && h.landmark == r.landmark) {
          EXPECT_EQ(*h.p, *r.p);
        }
  }
  EXPECT_TRUE(sawOn);
  // The dense list: the same values, every pair; none learned is perceiveRelations.
  for (const auto& r : perceiveLearned(s, PerceptionParams{}, p))
    for (const auto& q : learned)
      if (q.relation == r.relation && q.trajector == r.trajector && q.landmark == r.landmark) {
        EXPECT_EQ(*q.p, *r.p);
      }
  const auto plain = perceiveRelations(s), none = perceiveLearned(s, PerceptionParams{}, LearnedPerception{});
  ASSERT_EQ(plain.size(), none.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(*plain[i].p, *none[i].p);
}

}  // namespace
}  // namespace loci
