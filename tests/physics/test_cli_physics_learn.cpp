// `loci physics learn`, `evaluate`, `describe` and `compare`, and `--model` on
// `loci perceive` and `loci scene`, end to end on a synthetic relation data file with a
// known rule: the model file, fold AUCs, PNGs, the learned ON in perception, and clear
// errors for malformed data and model files.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "perception/learned_relation_model.h"
#include "tests/physics/learning_fixtures.h"
#include "tests/support/png_inspect.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace {

using loci::testing::runCli;

// stdout and stderr apart, for JSON output.
loci::testing::CommandResult run(const std::string& args) {
  return loci::testing::runCommand(loci::testing::cli() + " " + args);
}

// The synthetic data set as a relation data file.
std::string writeData(const loci::testing::TempDir& dir, std::size_t scenes) {
  const loci::RelationDataset d = loci::testing::syntheticFor(scenes, 8, 21);
  const std::string path = (dir.path() / "data.jsonl").string();
  loci::RelationDatasetHeader h;
  h.seed = 21;
  h.scenes = scenes;
  loci::RelationDataWriter w(path, h);
  nlohmann::json objects = nlohmann::json::array();
  for (int k = 0; k < 9; ++k) objects.push_back({{"type", k ? "box" : "table"}});
  for (std::size_t s = 0; s < scenes; ++s) {
    const auto first = static_cast<Eigen::Index>(8 * s);
    const std::vector<loci::RelationPair> pairs(d.pairs.begin() + first, d.pairs.begin() + first + 8);
    w.writeScene(s, true, objects, pairs, d.features.middleRows(first, 8), d.truths.middleRows(first, 8));
  }
  w.close();
  return path;
}

TEST(CliPhysicsLearn, LearnEvaluateDescribeAndUse) {
  const loci::testing::TempDir dir("loci-cli-physics-learn");
  const std::string data = writeData(dir, 40), model = (dir.path() / "for.yaml").string();
  const auto learn = run("physics learn " + data + " --relation FOR --out " + model + " --json");
  ASSERT_EQ(learn.exitCode, 0) << learn.err;
  const auto j = nlohmann::json::parse(learn.out);
  EXPECT_EQ(j["pairs"], 320);
  EXPECT_EQ(j["scenes"], 40);
  const loci::LearnedRelationModel m = loci::LearnedRelationModel::load(model);
  EXPECT_EQ(m.provenance.data, data);
  bool sep = false;
  for (const auto& t : m.terms) sep = sep || t.index == 40;
  EXPECT_TRUE(sep);

  const std::string png = (dir.path() / "png").string();
  const auto ev = run("physics evaluate " + data + " --relation FOR --folds 4 --png-dir " + png + " --json");
  ASSERT_EQ(ev.exitCode, 0) << ev.err;
  EXPECT_NE(ev.err.find("evaluate ["), std::string::npos);  // the progress bar
  const auto e = nlohmann::json::parse(ev.out);
  ASSERT_EQ(e.size(), 1u);
  ASSERT_EQ(e[0]["folds"].size(), 4u);
  EXPECT_GT(e[0]["mean_auc"].get<double>(), 0.7);
  for (const auto& f : e[0]["folds"]) EXPECT_EQ(f["fit"]["stop"], "converged") << f.dump();
  // Folds trained on two threads: the same folds.
  const auto ev2 = run("physics evaluate " + data + " --relation FOR --folds 4 --threads 2 --json --quiet");
  ASSERT_EQ(ev2.exitCode, 0) << ev2.err;
  EXPECT_EQ(nlohmann::json::parse(ev2.out), e);
  for (const char* f : {"/roc-FOR.png", "/weights-FOR.png"}) EXPECT_TRUE(loci::testing::inspectPng(png + f).valid) << f;
  const auto general = runCli("physics evaluate " + data + " --relation FOR --folds 4 --exclude-type sphere --quiet");
  ASSERT_EQ(general.status, 0) << general.out;
  EXPECT_NE(general.out.find("AUC mean"), std::string::npos);

  const std::string scene = std::string(LOCI_SOURCE_DIR) + "/examples/scenes/mug_on_table.json";
  const std::string fig4 = (dir.path() / "fig4.png").string();
  const auto desc = run("physics describe " + scene + " --model " + model + " --png " + fig4 + " --json");
  ASSERT_EQ(desc.exitCode, 0) << desc.err;
  const auto dj = nlohmann::json::parse(desc.out);
  ASSERT_EQ(dj.size(), 1u);  // mug / table (the table is a base object)
  EXPECT_EQ(dj[0]["pair"], "mug / table");
  EXPECT_TRUE(loci::testing::inspectPng(fig4).valid);

  // perceive --model: the learned ON of (mug, table) is the model's output.
  const auto per = run("perceive " + scene + " --model " + model + " --json");
  ASSERT_EQ(per.exitCode, 0) << per.err;
  const auto pj = nlohmann::json::parse(per.out);
  bool found = false;
  for (const auto& r : pj["relations"])
    if (r["relation"] == "On" && r["args"][0] == "mug" && r["args"][1] == "table") {
      found = true;
      EXPECT_NEAR(r["perceived"].get<double>(), dj[0]["FOR"].get<double>(), 1e-9);
    }
  EXPECT_TRUE(found) << per.out;
  EXPECT_EQ(runCli("scene " + scene + " --model " + model).status, 0);
  const auto cmp = runCli("physics compare " + scene + " --model " + model);
  ASSERT_EQ(cmp.status, 0) << cmp.out;
  EXPECT_NE(cmp.out.find("| scene | hand-coded ON and IN | learned (ON from FOR, IN from hand-coded) | same |"),
            std::string::npos)
      << cmp.out;
}

TEST(CliPhysicsLearn, MalformedFilesAndOptionsAreNamed) {
  const loci::testing::TempDir dir("loci-cli-physics-learn-errors");
  const std::string data = writeData(dir, 12);
  const auto sup = runCli("physics learn " + data + " --relation SUP --out " + (dir.path() / "m.yaml").string());
  EXPECT_EQ(sup.status, 1);
  EXPECT_NE(sup.out.find("SUP was not measured"), std::string::npos) << sup.out;
  // A feature that is a string on the second line: the file, line and JSON path.
  std::ifstream in(data);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  const std::size_t at = line.find("\"features\":[") + 12;
  line.replace(at, line.find(',', at) - at, "\"x\"");
  const std::string bad = dir.write("bad.jsonl", header + "\n" + line + "\n");
  const auto b = runCli("physics evaluate " + bad + " --relation FOR");
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.out.find(bad + ":2: /pairs/0/features/0"), std::string::npos) << b.out;
  const std::string badModel = dir.write("bad.yaml", "format: loci-learned-relation\nversion: 1\nrelation: FOO\n");
  const std::string scene = std::string(LOCI_SOURCE_DIR) + "/examples/scenes/mug_on_table.json";
  const auto p = runCli("perceive " + scene + " --model " + badModel);
  EXPECT_EQ(p.status, 1);
  EXPECT_NE(p.out.find(badModel + ":3: /relation"), std::string::npos) << p.out;
  const auto folds = runCli("physics evaluate " + data + " --relation FOR --folds 13 --quiet");
  EXPECT_EQ(folds.status, 1);
  EXPECT_NE(folds.out.find("fewer than 13 folds"), std::string::npos) << folds.out;
}

}  // namespace
