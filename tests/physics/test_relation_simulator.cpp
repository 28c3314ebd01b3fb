// Random table scenes settle; the simulation is seeded and the same on any thread count;
// the relation data file round-trips and malformed files name file, line and path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/base/error.h"
#include "physics/relation_simulator.h"
#include "tests/physics/simulator_fixtures.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

using testing::smallRun;

// A file in a directory of this test process's own.
std::string tempFile(const std::string& name) {
  static const testing::TempDir dir("loci-physics-data");
  return (dir.path() / name).string();
}

TEST(TableScene, RandomScenesSettleOnTheTable) {
  const TableSceneParams p;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SeededRandom rng(seed);
    TableScene s = TableScene::randomBodies(rng, p);
    ASSERT_GE(s.size(), 3u);
    ASSERT_LE(s.size(), 11u);
    s.settle(rng, p);
    EXPECT_TRUE(s.settled) << "seed " << seed;
    for (std::size_t i = 1; i < s.size(); ++i) {
      const Eigen::Vector3d at = s.bodies[i].pose.position;
      EXPECT_GT(at.z(), p.tableTop) << "body " << i << " is below the table top";
      EXPECT_LT(std::abs(at.x()), 0.5 * p.tableSize.x());
      EXPECT_GT(s.bodies[i].mass, 0.0);
      EXPECT_GE(s.bodies[i].friction, p.minFriction);
      EXPECT_LE(s.bodies[i].friction, p.maxFriction);
    }
  }
}

TEST(RelationSimulator, SameSeedSameSceneOnAnyThreadCount) {
  const RelationSimulator one(smallRun(3, 1)), two(smallRun(3, 2));
  std::vector<SimulatedScene> a, b;
  one.run([&](const SimulatedScene& s) { a.push_back(s); });
  two.run([&](const SimulatedScene& s) { b.push_back(s); });
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, i);
    EXPECT_EQ(b[i].index, i);
    ASSERT_TRUE(a[i].scene.settled);
    EXPECT_EQ(a[i].features, b[i].features);
    // NaN != NaN: every truth is measured here, so none is NaN.
    EXPECT_FALSE(a[i].truths.hasNaN());
    EXPECT_EQ(a[i].truths, b[i].truths);
    const std::size_t objects = a[i].scene.size() - 1;
    EXPECT_EQ(a[i].pairs.size(), objects * objects);  // o an object, o' any other body
    EXPECT_TRUE((a[i].truths.array() >= 0).all() && (a[i].truths.array() <= 1).all());
  }
  // Another seed gives another scene: other features, or another number of pairs (then
  // isApprox, which assumes equal sizes, would read past the smaller matrix).
  RelationSimulatorParams other = smallRun(1, 1);
  other.seed = 43;
  const Eigen::MatrixXd otherFeatures = RelationSimulator(other).simulate(0).features;
  const Eigen::MatrixXd& first = a[0].features;
  EXPECT_TRUE(otherFeatures.rows() != first.rows() || otherFeatures.cols() != first.cols() ||
              !otherFeatures.isApprox(first));
  // simulate(i) alone repeats what the run gave.
  EXPECT_EQ(one.simulate(2).features, a[2].features);
}

TEST(RelationSimulator, WritesADataFileThatLoadsBack) {
  RelationSimulatorParams p = smallRun(2, 2);
  p.relations = {FunctionalRelation::FOR, FunctionalRelation::SUP};
  const RelationSimulator sim(p);
  const std::string path = tempFile("roundtrip.jsonl");
  const SimulationSummary summary = sim.write(path);
  const RelationDataset d = RelationDataset::load(path);
  EXPECT_EQ(d.header.seed, 42u);
  EXPECT_EQ(d.scenesRead, 2u);
  EXPECT_EQ(d.size(), summary.pairs);
  ASSERT_EQ(d.features.rows(), static_cast<Eigen::Index>(d.size()));
  EXPECT_EQ(d.features.cols(), 93);
  const SimulatedScene first = sim.simulate(0);
  // Written with 6 significant digits.
  for (Eigen::Index r = 0; r < first.features.rows(); ++r)
    for (Eigen::Index c = 0; c < 93; ++c)
      EXPECT_NEAR(d.features(r, c), first.features(r, c), 1e-5 * (1.0 + std::abs(first.features(r, c))));
  // Unmeasured relations are null in the file and NaN in memory; targets refuse them.
  EXPECT_FALSE(std::isnan(d.truths(0, 0)));
  EXPECT_TRUE(std::isnan(d.truths(0, 2)));
  EXPECT_NO_THROW(d.targets(FunctionalRelation::SUP));
  EXPECT_THROW(d.targets(FunctionalRelation::LOC), InvalidArgument);
  // The CSV table: a header and one line per pair, measured truths filled, others empty.
  const std::string csv = tempFile("roundtrip.csv");
  d.writeCsv(csv);
  std::ifstream in(csv);
  std::string head, row;
  std::getline(in, head);
  EXPECT_EQ(head.rfind("scene,o,o2,type_o,type_o2,FOR,SUP,LOC,PRO,CON,o.r.x,", 0), 0u) << head;
  EXPECT_EQ(std::count(head.begin(), head.end(), ','), 5 + 5 + 93 - 1);
  std::size_t rowsRead = 0;
  while (std::getline(in, row)) {
    if (rowsRead == 0) {
      EXPECT_NE(row.find(",,,"), std::string::npos) << row;  // LOC, PRO, CON empty
    }
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 5 + 5 + 93 - 1);
    ++rowsRead;
  }
  EXPECT_EQ(rowsRead, d.size());
  std::filesystem::remove(csv);
  std::filesystem::remove(path);
}

// Writes `lines` to a file and returns the load error's message.
std::string loadError(const std::vector<std::string>& lines) {
  const std::string path = tempFile("bad.jsonl");
  {
    std::ofstream out(path);
    for (const auto& l : lines) out << l << "\n";
  }
  try {
    RelationDataset::load(path);
  } catch (const FormatError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "no error";
}

TEST(RelationDataset, MalformedFilesNameFileLineAndPath) {
  const std::string header =
      R"({"format":"loci-physics-relations","version":1,"features":93,"relations":["FOR","SUP","LOC","PRO","CON"],"seed":1,"scenes":1})";
  std::string features;
  for (int i = 0; i < 93; ++i) features += (i ? "," : "") + std::string(i == 17 ? "\"x\"" : "0");
  const std::string objects = R"([{"type":"table"},{"type":"box"}])";
  const auto scene = [&](const std::string& pair) {
    return R"({"scene":0,"settled":true,"objects":)" + objects + R"(,"pairs":[)" + pair + "]}";
  };
  const std::string goodTruth = R"("truth":[1,1,1,0,0])";
  const std::string pair = R"({"o":1,"o2":0,"types":["box","table"],)" + goodTruth + R"(,"features":[)" + features + "]}";
  const std::string e1 = loadError({header, scene(pair)});
  EXPECT_NE(e1.find("bad.jsonl:2: /pairs/0/features/17: expected a number"), std::string::npos) << e1;
  EXPECT_NE(loadError({R"({"format":"other"})"}).find("bad.jsonl:1: /format"), std::string::npos);
  EXPECT_NE(loadError({header, "{not json"}).find("bad.jsonl:2: not JSON"), std::string::npos);
  const std::string badType = R"({"o":1,"o2":0,"types":["box","teapot"],)" + goodTruth + R"(,"features":[0]})";
  EXPECT_NE(loadError({header, scene(badType)}).find("/pairs/0/types/1: unknown body type 'teapot'"), std::string::npos);
  const std::string badTruth = R"({"o":1,"o2":0,"types":["box","table"],"truth":[1,2,1,0,0],"features":[0]})";
  EXPECT_NE(loadError({header, scene(badTruth)}).find("/pairs/0/truth/1"), std::string::npos);
  const std::string selfPair = R"({"o":1,"o2":1,"types":["box","box"],)" + goodTruth + R"(,"features":[0]})";
  EXPECT_NE(loadError({header, scene(selfPair)}).find("/pairs/0/o2"), std::string::npos);
  EXPECT_NE(loadError({}).find("empty relation data file"), std::string::npos);
  EXPECT_THROW(RelationDataset::load(tempFile("does-not-exist.jsonl")), FormatError);
}

}  // namespace
}  // namespace loci
