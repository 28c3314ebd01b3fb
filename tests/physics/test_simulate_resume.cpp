// RelationSimulator::resume: an interrupted data file, continued, ends byte-identical to
// one uninterrupted run -- after a shorter run, after a cut at any point of the last
// line or of the header -- and a file of other settings, of more scenes or with a bad
// line before the last is refused, untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/base/error.h"
#include "physics/relation_simulator.h"
#include "tests/physics/simulator_fixtures.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

// Three of the five relations: enough to see `measured` compared, and quicker.
RelationSimulatorParams smallRun(std::size_t scenes, std::size_t threads = 1) {
  RelationSimulatorParams p = testing::smallRun(scenes, threads);
  p.relations = {FunctionalRelation::FOR, FunctionalRelation::SUP, FunctionalRelation::PRO};
  return p;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

class SimulateResume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir("loci-physics-resume");
    full_ = new std::string;
    RelationSimulator(smallRun(6)).write(file("full.jsonl"));
    *full_ = slurp(file("full.jsonl"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete full_;
  }
  static std::string file(const std::string& name) { return (dir_->path() / name).string(); }
  // The uninterrupted 6-scene file.
  static const std::string& full() { return *full_; }

 private:
  static testing::TempDir* dir_;
  static std::string* full_;
};
testing::TempDir* SimulateResume::dir_ = nullptr;
std::string* SimulateResume::full_ = nullptr;

TEST_F(SimulateResume, AShorterRunContinuedIsTheUninterruptedFile) {
  const std::string path = file("three.jsonl");
  RelationSimulator(smallRun(3)).write(path);
  ASSERT_NE(full().rfind(slurp(path), 0), 0u);  // not a prefix: the header's scene count differs
  std::vector<std::size_t> seen;
  RelationSimulatorParams p = smallRun(6, 2);
  p.progress = [&seen](std::size_t done, std::size_t) { seen.push_back(done); };
  const SimulationSummary s = RelationSimulator(p).resume(path);
  EXPECT_EQ(s.first, 3u);
  EXPECT_EQ(s.scenes, 3u);
  EXPECT_EQ(seen, (std::vector<std::size_t>{3, 4, 5, 6}));  // the start, then each scene
  EXPECT_EQ(slurp(path), full());
  EXPECT_EQ(RelationDataset::load(path).header.scenes, 6u);
  EXPECT_FALSE(std::filesystem::exists(path + ".resume-tmp"));
  // Resuming a complete file simulates nothing and changes nothing.
  EXPECT_EQ(RelationSimulator(smallRun(6)).resume(path).scenes, 0u);
  EXPECT_EQ(slurp(path), full());
}

TEST_F(SimulateResume, ACutAnywhereIsContinuedToTheUninterruptedFile) {
  const std::size_t lastLine = full().rfind('\n', full().size() - 2) + 1;
  const std::size_t headerEnd = full().find('\n') + 1;
  // Inside the last line, its newline alone missing, right after a newline (nothing
  // cut), inside the header, and an empty file.
  for (const std::size_t keep : {lastLine + 7, full().size() - 1, lastLine, headerEnd - 1, std::size_t{5},
                                 std::size_t{0}}) {
    SCOPED_TRACE(keep);
    const std::string path = file("cut.jsonl");
    spit(path, full().substr(0, keep));
    const RelationDataPrefix prefix = RelationDataset::scanPrefix(path);
    EXPECT_EQ(prefix.cutLastLine, keep != lastLine && keep != 0);
    const std::size_t newline = full().substr(0, keep).rfind('\n');
    EXPECT_EQ(prefix.bytes, newline == std::string::npos ? 0 : newline + 1);
    RelationSimulator(smallRun(6)).resume(path);
    EXPECT_EQ(slurp(path), full());
  }
  EXPECT_EQ(RelationDataset::scanPrefix(file("full.jsonl")).scenes, 6u);
}

TEST_F(SimulateResume, AMissingFileIsWrittenFromTheStart) {
  const std::string path = file("new.jsonl");
  EXPECT_EQ(RelationSimulator(smallRun(6)).resume(path).first, 0u);
  EXPECT_EQ(slurp(path), full());
}

TEST_F(SimulateResume, OtherSettingsAreRefusedNamingWhatDiffersAndTheFileIsKept) {
  const std::string path = file("other.jsonl");
  const std::string cut = full().substr(0, full().size() - 10);
  auto errorOf = [&](const RelationSimulatorParams& p) -> std::string {
    spit(path, cut);
    try {
      RelationSimulator(p).resume(path);
    } catch (const DataError& e) {
      EXPECT_EQ(slurp(path), cut);
      return e.what();
    }
    return "no error";
  };
  RelationSimulatorParams seed = smallRun(6);
  seed.seed = 43;
  const std::string e1 = errorOf(seed);
  EXPECT_NE(e1.find("seed: 42 in the file, 43 here"), std::string::npos) << e1;
  EXPECT_EQ(e1.find("settings."), std::string::npos) << e1;
  RelationSimulatorParams relations = smallRun(6);
  relations.relations = {FunctionalRelation::FOR};
  const std::string e2 = errorOf(relations);
  EXPECT_NE(e2.find(R"(settings.measured: ["FOR","SUP","PRO"] in the file, ["FOR"] here)"), std::string::npos) << e2;
  RelationSimulatorParams objects = smallRun(6);
  objects.scene.maxObjects = 4;
  EXPECT_NE(errorOf(objects).find("settings.objects: [2,3] in the file, [2,4] here"), std::string::npos);
  EXPECT_NE(errorOf(smallRun(4)).find("holds 5 scenes, more than the 4 asked for"), std::string::npos);
}

TEST_F(SimulateResume, OnlyTheLastLineMayBeCut) {
  const std::string path = file("bad.jsonl");
  const std::size_t second = full().find('\n', full().find('\n') + 1) + 1;  // scene 1's line
  const std::string bad = full().substr(0, second + 20) + "\n" + full().substr(second);
  spit(path, bad);
  try {
    RelationSimulator(smallRun(6)).resume(path);
    FAIL() << "a cut line before the last was accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("not JSON"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(path), bad);
  spit(path, "scene,o,o2");  // no complete line and not the start of a header
  EXPECT_THROW(RelationDataset::scanPrefix(path), FormatError);
}

}  // namespace
}  // namespace loci
