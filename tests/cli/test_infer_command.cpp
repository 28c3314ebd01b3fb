// `loci infer` end to end: its JSON agrees with the library, and bad input gives a
// readable error and exit code 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/exact/brute_force.h"
#include "engine/io/fg_format.h"
#include "engine/io/uai_format.h"
#include "tests/engine/bp_fixtures.h"
#include "tests/support/random_models.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

namespace fs = std::filesystem;

class InferCommand : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) { return tmp_.write(name, text); }
  testing::TempDir tmp_{"loci-infer"};
  const fs::path& dir_ = tmp_.path();
};

TEST_F(InferCommand, HelpListsTheOptions) {
  const auto r = testing::runCommand(testing::cli() + " infer --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* opt : {"--evidence", "--method", "--schedule", "--damping", "--tol", "--max-iter", "--map", "--json"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST_F(InferCommand, JsonMatchesBruteForceForEveryMethod) {
  testing::RandomModels rm(5);
  const FactorGraph g = rm.grid(3, 3);
  const std::string uai = (dir_ / "grid.uai").string();
  UaiFormat::writeFile(uai, g);
  const std::string evid = write("grid.uai.evid", "1 4 1\n");
  const FactorGraph back = UaiFormat::read(uai).graph;
  Evidence e;
  e.clamp(4, 1);
  const InferenceResult exact = BruteForce().run(back, e);
  for (const std::string method : {"jt", "bp", "brute"}) {
    const auto r = testing::runCommand(testing::cli() + " infer " + uai + " --evidence " + evid + " --method " + method +
                                       " --map --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], method);  // the result names its method as --method does
    // BP on a loopy 3x3 grid is approximate: a loose bound there, exact elsewhere.
    const double tol = method == "bp" ? 0.05 : 1e-9;
    for (VarId v = 0; v < back.numVariables(); ++v) {
      const auto& m = j["marginals"][std::to_string(v)];
      ASSERT_EQ(m.size(), back.variable(v).card());
      for (std::size_t s = 0; s < m.size(); ++s) EXPECT_NEAR(m[s].get<double>(), exact.marginals[v][s], tol);
    }
    if (method != "bp") {
      EXPECT_NEAR(j["log_z"].get<double>(), *exact.logZ, 1e-9);
    }
    ASSERT_TRUE(j.contains("map"));
    EXPECT_EQ(j["map"]["4"], 1);
    EXPECT_TRUE(j["converged"].get<bool>());
    EXPECT_TRUE(j.contains("iterations"));
  }
}

// The convergent alternatives through the CLI: TRW-BP is exact on a tree, with its
// bound marked; Gibbs lies within a few of its reported standard errors of exact.
TEST_F(InferCommand, TreeReweightedAndGibbsThroughTheCli) {
  testing::RandomModels rm(11);
  const std::string uai = (dir_ / "tree.uai").string();
  UaiFormat::writeFile(uai, rm.tree(7));
  const FactorGraph back = UaiFormat::read(uai).graph;
  const InferenceResult exact = BruteForce().run(back, Evidence{});
  const auto trw = testing::runCommand(testing::cli() + " infer " + uai + " --method trw --json");
  ASSERT_EQ(trw.exitCode, 0) << trw.err;
  const auto t = nlohmann::json::parse(trw.out);
  EXPECT_TRUE(t["log_z_is_upper_bound"].get<bool>());
  EXPECT_NEAR(t["log_z"].get<double>(), *exact.logZ, 1e-7);
  const auto gibbs = testing::runCommand(testing::cli() + " infer " + uai +
                                         " --method gibbs --samples 20000 --chains 2 --seed 3 --json");
  ASSERT_EQ(gibbs.exitCode, 0) << gibbs.err;
  const auto g = nlohmann::json::parse(gibbs.out);
  for (VarId v = 0; v < back.numVariables(); ++v) {
    const std::string name = back.variable(v).name();
    const auto& m = g["marginals"][name];
    const auto& se = g["marginal_std_errors"][name];
    ASSERT_EQ(m.size(), back.variable(v).card());
    ASSERT_EQ(se.size(), back.variable(v).card());
    for (std::size_t s = 0; s < m.size(); ++s) {
      EXPECT_NEAR(t["marginals"][name][s].get<double>(), exact.marginals[v][s], 1e-7);
      EXPECT_NEAR(m[s].get<double>(), exact.marginals[v][s], 5 * se[s].get<double>() + 1e-3) << v << "," << s;
    }
  }
  EXPECT_NE(testing::runCommand(testing::cli() + " infer " + uai + " --method gibbs --map").exitCode, 0);
}

// TRW-S MAP: certified and equal to brute force's MAP on a tree, a bound and no
// certificate claimed wrongly on a loopy model; refused without --map.
TEST_F(InferCommand, TrwsMapThroughTheCli) {
  testing::RandomModels rm(13);
  const std::string tree = (dir_ / "trws-tree.uai").string(), loopy = (dir_ / "trws-loopy.uai").string();
  UaiFormat::writeFile(tree, rm.tree(9));
  UaiFormat::writeFile(loopy, rm.grid(3, 3));
  for (const std::string& uai : {tree, loopy}) {
    const FactorGraph back = UaiFormat::read(uai).graph;
    const MapResult exact = BruteForce().run(back, Evidence{}).map.value();
    const auto r = testing::runCommand(testing::cli() + " infer " + uai + " --method trws --map --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], "trws");
    EXPECT_TRUE(j["marginals"].empty());
    ASSERT_EQ(j["map"].size(), back.numVariables());
    std::vector<std::size_t> x(back.numVariables());
    for (VarId v = 0; v < back.numVariables(); ++v) x[v] = j["map"][back.variable(v).name()].get<std::size_t>();
    const double score = back.logScore(x), bound = j["map_upper_bound"].get<double>();
    EXPECT_GE(bound, exact.logScore - 1e-9) << uai;
    EXPECT_LE(score, exact.logScore + 1e-9) << uai;
    EXPECT_NEAR(j["map_gap"].get<double>(), bound - score, 1e-6) << uai;
    if (uai == tree) {
      EXPECT_TRUE(j["map_certified"].get<bool>());
    }
    if (j["map_certified"].get<bool>()) {
      EXPECT_NEAR(score, exact.logScore, 1e-7) << uai;
    }
  }
  const auto text = testing::runCommand(testing::cli() + " infer " + tree + " --method trws --map");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("certified optimal"), std::string::npos) << text.out;
  const auto refused = testing::runCommand(testing::cli() + " infer " + tree + " --method trws");
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("add --map"), std::string::npos) << refused.err;
}

// TRW on factors of arity 3 (through the hidden-variable encoding): exact on a tree of
// factors, an upper bound on a loopy model, and Z = 0 evidence reported.
TEST_F(InferCommand, TreeReweightedOnFactorsOfArityThree) {
  testing::RandomModels rm(12);
  const std::string tree = (dir_ / "tree3.uai").string(), loopy = (dir_ / "loopy3.uai").string();
  UaiFormat::writeFile(tree, rm.factorTree(3, 3));
  UaiFormat::writeFile(loopy, rm.dense(6, 6, 3));
  for (const std::string& uai : {tree, loopy}) {
    const FactorGraph back = UaiFormat::read(uai).graph;
    const InferenceResult exact = BruteForce().run(back, Evidence{});
    const auto r = testing::runCommand(testing::cli() + " infer " + uai + " --method trw --tol 1e-12 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["log_z_is_upper_bound"].get<bool>()) << uai;
    EXPECT_GE(j["log_z"].get<double>(), *exact.logZ - 1e-9) << uai;
    ASSERT_EQ(j["marginals"].size(), back.numVariables());
    if (uai == tree) {
      EXPECT_NEAR(j["log_z"].get<double>(), *exact.logZ, 1e-7);
      for (VarId v = 0; v < back.numVariables(); ++v)
        for (std::size_t s = 0; s < back.variable(v).card(); ++s)
          EXPECT_NEAR(j["marginals"][back.variable(v).name()][s].get<double>(), exact.marginals[v][s], 1e-7);
    }
  }
  // x0 = 0 is the only state the arity-3 factor allows.
  const std::string hard = write("hard3.uai", "MARKOV\n3\n2 2 2\n1\n3 0 1 2\n8\n1 1 1 1 0 0 0 0\n");
  const auto r = testing::runCommand(testing::cli() + " infer " + hard + " --evidence 0=1 --method trw");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("loci: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0=1"), std::string::npos) << r.err;
}

TEST_F(InferCommand, ReadsFgFilesByLabel) {
  testing::RandomModels rm(8);
  const FactorGraph g = rm.tree(5);
  const std::string fg = (dir_ / "tree.fg").string();
  writeFgFile(fg, g);
  const auto r = testing::runCommand(testing::cli() + " infer " + fg + " --method bp --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const FactorGraph back = readFgFile(fg);
  const InferenceResult exact = BruteForce().run(back);
  for (VarId v = 0; v < back.numVariables(); ++v) {
    const auto& m = j["marginals"][back.variable(v).name()];
    for (std::size_t s = 0; s < m.size(); ++s) EXPECT_NEAR(m[s].get<double>(), exact.marginals[v][s], 1e-9);
  }
}

// --fallback reports its stages in the JSON; --threads gives the single-thread answer.
TEST_F(InferCommand, BPFallbackStagesAndThreads) {
  const std::string fg = (dir_ / "glass.fg").string();
  writeFgFile(fg, bp_test::spinGlass(2));
  const auto r = testing::runCommand(testing::cli() + " infer " + fg +
                                     " --method bp --fallback damping --max-iter 4000 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  ASSERT_GE(j["stages"].size(), 2u);
  EXPECT_EQ(j["stages"][0]["what"], "sequential");
  EXPECT_EQ(j["stages"][0]["stop_reason"], "oscillation");
  EXPECT_GT(j["updates"].get<std::size_t>(), 0u);
  auto parallel = [&](const std::string& threads) {
    const auto p = testing::runCommand(testing::cli() + " infer " + fg +
                                       " --method bp --schedule parallel --damping 0.5 --json --threads " + threads);
    EXPECT_EQ(p.exitCode, 0) << p.err;
    return nlohmann::json::parse(p.out)["marginals"];
  };
  EXPECT_EQ(parallel("1"), parallel("2"));
  EXPECT_NE(testing::runCommand(testing::cli() + " infer " + fg + " --method bp --fallback sometimes").exitCode, 0);
}

TEST_F(InferCommand, MalformedFileNamesFileAndLine) {
  const std::string bad = write("bad.uai", "MARKOV\n2\n2 2\n1\n2 0 7\n");
  const auto r = testing::runCommand(testing::cli() + " infer " + bad);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("loci: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad + ":5"), std::string::npos) << r.err;
}

TEST_F(InferCommand, InconsistentEvidenceIsReported) {
  const std::string uai = write("hard.uai", "MARKOV\n1\n2\n1\n1 0\n2\n1 0\n");
  const std::string evid = write("hard.uai.evid", "1 0 1\n");
  for (const std::string method : {"jt", "bp", "trw"}) {
    const auto r = testing::runCommand(testing::cli() + " infer " + uai + " --evidence " + evid + " --method " + method);
    EXPECT_EQ(r.exitCode, 1) << method;
    EXPECT_NE(r.err.find("0=1"), std::string::npos) << method << ": " << r.err;
  }
}

TEST_F(InferCommand, RejectsUnknownOptionValues) {
  const std::string uai = write("one.uai", "MARKOV\n1\n2\n1\n1 0\n2\n1 1\n");
  EXPECT_NE(testing::runCommand(testing::cli() + " infer " + uai + " --method sideways").exitCode, 0);
  EXPECT_NE(testing::runCommand(testing::cli() + " infer " + uai + " --schedule sideways").exitCode, 0);
  EXPECT_NE(testing::runCommand(testing::cli() + " infer " + uai + " --damping 1.5").exitCode, 0);
  EXPECT_NE(testing::runCommand(testing::cli() + " infer /nonexistent.uai").exitCode, 0);
}

// --query prints only the named variables (by name, or by id when no name matches), in
// both outputs, with the same marginals as the full run; an unknown name is a usage error.
TEST_F(InferCommand, QueryPrintsOnlyTheNamedVariables) {
  testing::RandomModels rm(11);
  const std::string fg = (dir_ / "tree.fg").string();
  writeFgFile(fg, rm.tree(6));
  const FactorGraph g = readFgFile(fg);
  const std::string first = g.variable(0).name(), last = g.variable(5).name();
  const auto all = testing::runCommand(testing::cli() + " infer " + fg + " --json");
  ASSERT_EQ(all.exitCode, 0) << all.err;
  const auto full = nlohmann::json::parse(all.out);
  const auto r = testing::runCommand(testing::cli() + " infer " + fg + " --json --query " + last + " " + first);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  ASSERT_EQ(j["marginals"].size(), 2u);
  EXPECT_EQ(j["marginals"].begin().key(), last);  // the order asked for
  EXPECT_EQ(nlohmann::json(j["marginals"][first]), full["marginals"][first]);
  EXPECT_EQ(nlohmann::json(j["marginals"][last]), full["marginals"][last]);
  const auto text = testing::runCommand(testing::cli() + " infer " + fg + " --query " + first);
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("  " + first + " "), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("  " + last + " "), std::string::npos) << text.out;
  // A UAI model's variables are named by their ids.
  const std::string uai = write("one.uai", "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 3 4\n");
  const auto byId = testing::runCommand(testing::cli() + " infer " + uai + " --json --query 1");
  ASSERT_EQ(byId.exitCode, 0) << byId.err;
  EXPECT_EQ(nlohmann::json::parse(byId.out)["marginals"].size(), 1u);
  const auto bad = testing::runCommand(testing::cli() + " infer " + fg + " --query nosuchvar");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("'nosuchvar'"), std::string::npos) << bad.err;
}

// --timings: read, solve and write on stderr, and under "timings" in the JSON, which
// is otherwise the library's resultToJson.
TEST_F(InferCommand, TimingsOnStderrAndInTheJson) {
  const std::string uai = write("one.uai", "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 3 4\n");
  const auto r = testing::runCommand(testing::cli() + " infer " + uai + " --json --timings");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("loci: timings: read "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" solve "), std::string::npos) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);
  std::vector<std::string> stages;
  for (const auto& [k, v] : j["timings"].items()) {
    stages.push_back(k);
    EXPECT_GE(v.get<double>(), 0.0);
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"read", "solve", "write", "total"}));
  const auto plain = testing::runCommand(testing::cli() + " infer " + uai + " --json");
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("timings"));
  EXPECT_EQ(plain.err.find("timings"), std::string::npos);
}

// --max-model-memory lowers the budget: a model past it is refused at the table.
TEST_F(InferCommand, MemoryBudgetFlag) {
  const std::string uai = write("one.uai", "MARKOV\n2\n2 2\n1\n2 0 1\n4\n1 2 3 4\n");
  EXPECT_EQ(testing::runCommand(testing::cli() + " infer " + uai + " --max-model-memory 1000").exitCode, 0);
  const auto r = testing::runCommand(testing::cli() + " infer " + uai + " --max-model-memory 270");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(uai + ":6:1: the table of factor 0 would take the model past the memory budget of 270"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace loci
