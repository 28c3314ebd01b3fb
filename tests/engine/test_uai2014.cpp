// JT against the UAI 2014 competition's reference answers (../shared/benchmarks/uai2014).
// Instances whose largest clique exceeds the default limit must be refused with
// ModelTooLarge; every other instance is solved and compared (CSP_11, the largest,
// needs about 1.6 GB and several seconds).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/base/error.h"
#include "engine/io/uai_answers.h"
#include "engine/io/uai_format.h"
#include "engine/exact/junction_tree.h"

namespace loci {
namespace {

namespace fs = std::filesystem;

std::string dir() { return std::string(LOCI_SHARED_DIR) + "/benchmarks/uai2014"; }

std::vector<std::string> instances() {
  std::vector<std::string> out;
  if (!fs::is_directory(dir())) return out;
  for (const auto& e : fs::directory_iterator(dir()))
    if (e.path().extension() == ".uai") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The .PR files print log10 Z with 6 significant digits: allow 1e-4 or half a unit of
// the last printed digit, whichever is larger.
double prTolerance(const std::string& path) {
  std::ifstream in(path);
  std::string header, value;
  in >> header >> value;
  const auto dot = value.find('.');
  const std::size_t decimals = dot == std::string::npos ? 0 : value.size() - dot - 1;
  return std::max(1e-4, 0.5 * std::pow(10.0, -static_cast<double>(decimals)) * (1 + 1e-9));
}

TEST(Uai2014, JunctionTreeMatchesTheReferenceAnswers) {
  const auto names = instances();
  if (names.empty()) GTEST_SKIP() << dir() << " not found";
  std::size_t compared = 0;
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const std::string path = dir() + "/" + name + ".uai";
    const UaiModel model = UaiFormat::read(path);
    Evidence ev;
    if (fs::exists(path + ".evid")) ev = UaiFormat::readEvidence(path + ".evid", model.graph);
    JunctionTreeParams params;
    params.map = fs::exists(path + ".MAP");
    const JunctionTree jt(params);
    const EliminationCost cost = jt.plan(model.graph, ev).cost();
    if (cost.maxCliqueEntries > params.maxCliqueEntries) {
      EXPECT_THROW(jt.run(model.graph, ev), ModelTooLarge);
      std::cout << "[ refused  ] " << name << ": largest clique " << cost.maxCliqueEntries << " entries, width "
                << cost.width << "\n";
      continue;
    }
    const InferenceResult r = jt.run(model.graph, ev);
    ASSERT_TRUE(r.logZ);
    const auto mar = UaiAnswers::readMar(path + ".MAR");
    EXPECT_LE(maxMarginalDiff(r.marginals, mar), 1e-6);
    EXPECT_NEAR(*r.logZ / std::log(10.0), UaiAnswers::readPrLog10(path + ".PR"), prTolerance(path + ".PR"));
    if (params.map) {
      ASSERT_TRUE(r.map);
      const FactorGraph gc = ev.empty() ? model.graph : condition(model.graph, ev);
      EXPECT_TRUE(r.map->feasible);
      EXPECT_NEAR(r.map->logScore, gc.logScore(r.map->assignment), 1e-9);
      // No assignment scores higher: in particular not the max-marginal decoding.
      std::vector<std::size_t> decoded(r.marginals.size());
      for (std::size_t v = 0; v < decoded.size(); ++v)
        decoded[v] = static_cast<std::size_t>(std::max_element(r.marginals[v].begin(), r.marginals[v].end()) -
                                              r.marginals[v].begin());
      EXPECT_GE(r.map->logScore, gc.logScore(decoded) - 1e-9);
      const auto ref = UaiAnswers::readMap(path + ".MAP");
      bool fits = ref.size() == model.graph.numVariables();
      for (std::size_t v = 0; fits && v < ref.size(); ++v)
        fits = ref[v] < model.graph.variable(static_cast<VarId>(v)).card();
      if (fits) {
        EXPECT_GE(r.map->logScore, gc.logScore(ref) - 1e-6);
      } else {
        std::cout << "[ note     ] " << name << ".MAP does not fit the model (wrong size or a state out of range);"
                  << " only our own MAP is checked\n";
      }
    }
    ++compared;
  }
  std::cout << "[ compared ] " << compared << " of " << names.size() << " instances\n";
  EXPECT_GT(compared, 0u);
}

TEST(Uai2014, EvidenceFilesAreUsed) {
  const std::string path = dir() + "/Promedus_24.uai";
  if (!fs::exists(path) || !fs::exists(path + ".evid")) GTEST_SKIP() << path << " not found";
  const UaiModel model = UaiFormat::read(path);
  const Evidence ev = UaiFormat::readEvidence(path + ".evid", model.graph);
  EXPECT_FALSE(ev.empty());
  const InferenceResult with = JunctionTree().run(model.graph, ev);
  const InferenceResult without = JunctionTree().run(model.graph);
  // The reference answers are for the evidence: only the conditioned run matches.
  const auto mar = UaiAnswers::readMar(path + ".MAR");
  EXPECT_LE(maxMarginalDiff(with.marginals, mar), 1e-6);
  EXPECT_GT(maxMarginalDiff(without.marginals, mar), 1e-3);
  for (auto [v, s] : ev.hard()) EXPECT_DOUBLE_EQ(with.marginals[v][s], 1.0);
}

}  // namespace
}  // namespace loci
