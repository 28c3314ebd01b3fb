// `loci sample` and `loci learn` end to end: records sampled by the command are learned
// back by the command to what the library learns from them, the written PARAMS.yaml
// reads back as a parameter layer, and bad data exits 1 naming the file and JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "dsl/semantic/parameter_set.h"
#include "learn/learner.h"
#include "tests/learn/learn_fixtures.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

const char* kInstances = R"({"instances": {"T": ["t0", "t1", "t2"]}, "relations": {"link": [["t0", "t1"], ["t1", "t2"]]}})";
const char* kParams = R"(
phi: {a: {a: 1.0, b: 2.0, c: 0.5}, b: {a: 0.7, b: 1.5, c: 1.0}, c: {a: 1.2, b: 0.4, c: 2.5}}
py: {a: {0: 0.3, 1: 0.7}, b: {0: 0.6, 1: 0.4}, c: {0: 0.8, 1: 0.2}}
lambda: {a: 0.5, b: 1.5, c: 2.5}
q: {"false": {a: 1.0, b: 1.0, c: 1.0}, "true": {a: 2.0, b: 0.5, c: 1.5}}
w: 0.8
p: 0.4
)";

TEST(LearnCommand, HelpListsTheOptions) {
  const auto l = testing::runCommand(testing::cli() + " learn --help");
  EXPECT_EQ(l.exitCode, 0);
  for (const char* opt : {"--data", "--out", "--method", "--instances", "--kb", "--fix", "--symmetric", "--optimiser"})
    EXPECT_NE(l.out.find(opt), std::string::npos) << opt;
  const auto s = testing::runCommand(testing::cli() + " sample --help");
  EXPECT_EQ(s.exitCode, 0);
  for (const char* opt : {"--records", "--seed", "--hide", "--out", "--instances"})
    EXPECT_NE(s.out.find(opt), std::string::npos) << opt;
}

TEST(LearnCommand, SampledRecordsLearnBackAsTheLibraryLearnsThem) {
  testing::TempDir tmp("loci-learn");
  const std::string model = tmp.write("m.loci", testing::kLearnModel), inst = tmp.write("i.json", kInstances),
                    params = tmp.write("p.yaml", kParams), data = (tmp.path() / "d.json").string(),
                    out = (tmp.path() / "learned.yaml").string();
  const auto s = testing::runCommand(testing::cli() + " sample " + model + " --instances " + inst + " --kb " + params +
                                     " --records 500 --seed 4 --hide 'n(t1)' --out " + data);
  ASSERT_EQ(s.exitCode, 0) << s.err;
  const learn::LearningData records = learn::LearningData::fromFile(data);
  ASSERT_EQ(records.size(), 500u);
  EXPECT_FALSE(records.records()[0].assignment.count("n(t1)"));
  const std::string fix = " --fix phi/a/a --fix q/false/a --fix q/false/b --fix q/false/c --fix w";
  for (const std::string method : {"ml", "em"}) {
    const auto r = testing::runCommand(testing::cli() + " learn " + model + " --instances " + inst + " --kb " + params +
                                       " --data " + data + " --out " + out + " --method " + method + fix + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], method);
    // The library on the same records and start.
    learn::LearnerParams p;
    p.method = method == "ml" ? learn::LearnMethod::MaximumLikelihood : learn::LearnMethod::EM;
    p.parameters.fixed = {"phi/a/a", "q/false/a", "q/false/b", "q/false/c", "w"};
    p.standardErrors = false;
    const dsl::ParameterSet start = dsl::ParameterSet::fromFiles({params});
    const dsl::Instances in = dsl::Instances::fromFile(inst);
    const learn::LearnResult lib = learn::Learner(p).learn(testing::learnModel(), &in, &start, records);
    const dsl::ParameterSet learned = dsl::ParameterSet::fromFiles({out});
    for (const learn::LearnedValue& v : lib.values)
      for (const std::string& path : v.paths) {
        ASSERT_TRUE(learned.lookup(path)) << path;
        EXPECT_NEAR(*learned.lookup(path), v.value, 1e-6 * std::max(1.0, std::abs(v.value))) << path;
      }
  }
  std::ifstream f(out);
  const std::string yaml((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  for (const char* key : {"provenance:", "source: learned", "data: " , "standard_errors:"})
    EXPECT_NE(yaml.find(key), std::string::npos) << key;
}

TEST(LearnCommand, BadDataNamesTheFileAndPath) {
  testing::TempDir tmp("loci-learn-bad");
  const std::string model = tmp.write("m.loci", testing::kLearnModel), inst = tmp.write("i.json", kInstances),
                    data = tmp.write("d.json", R"J({"records": [{"assignment": {"x(t0)": "a"}}, {"assignment": {"x(t1)": "q"}}]})J");
  const auto r = testing::runCommand(testing::cli() + " learn " + model + " --instances " + inst + " --data " + data +
                                     " --from-scratch --out " + (tmp.path() / "o.yaml").string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("d.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/records/1/assignment/x(t1)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loci
