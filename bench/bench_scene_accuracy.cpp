// Accuracy of the scene marginals against exact inference (forced Exact: junction
// tree or constrained enumeration of the whole grounding), on the shipped example
// scenes and on seeded random scenes of 4 and 5 objects (every On/In pair perceived
// with probability 0.9, p ~ U(0.02, 0.98), as the scene tests draw them).
//
// Per scene class, the mean over scenes of the mean absolute marginal error over all
// grounded relations, and the largest single error, for:
//   bp+dup    forced approximate BP with every ground table kept (as before duplicate
//             hard tables were dropped: the baseline)
//   bp        forced approximate BP on the grounding the reasoner uses now
//   nbhd      the worlds one trajector away from the MAP, exactly
//   blend     nbhd plus BP for the Bethe mass beyond them
//   gibbs     Gibbs sampling of forest-form worlds from the MAP (the default), 4000 sweeps
//   auto      the automatic rule with the exact limit lowered to 0 non-base objects, so
//             these small scenes take the large-scene path (arc consistency, exact on
//             what it leaves free when small enough, else BP)
//   build/bench/bench_scene_accuracy
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"
#include "sim/random_scenes.h"

namespace {

using namespace loci;

struct Variant {
  const char* name;
  SceneReasonerParams params;
};

std::vector<Variant> variants() {
  SceneReasonerParams dup;
  dup.method = SceneMethod::Approximate;
  dup.grounding.dropDuplicateHardFactors = false;
  SceneReasonerParams bp;
  bp.method = SceneMethod::Approximate;
  SceneReasonerParams autoLarge;
  autoLarge.method = SceneMethod::Auto;
  autoLarge.maxExactNonBase = 0;
  SceneReasonerParams nb = bp;
  nb.approximateMarginals = ApproximateMarginals::MapNeighbourhood;
  SceneReasonerParams blend = bp;
  blend.approximateMarginals = ApproximateMarginals::Blend;
  SceneReasonerParams gibbs = bp;
  gibbs.approximateMarginals = ApproximateMarginals::Sampling;
  gibbs.sampler.maxSeconds = 1e9;  // the same work on a loaded machine
  bp.approximateMarginals = ApproximateMarginals::Bethe;
  dup.approximateMarginals = ApproximateMarginals::Bethe;
  return {{"bp+dup", dup}, {"bp", bp}, {"nbhd", nb}, {"blend", blend}, {"gibbs", gibbs}, {"auto", autoLarge}};
}

struct Errors {
  double meanSum = 0, max = 0;
  int scenes = 0;
};

// False when the exact reference exceeds its budget (the scene is then left out).
bool measure(const Scene& s, std::vector<Errors>& acc) {
  SceneReasonerParams ex;
  ex.method = SceneMethod::Exact;
  ex.enumerationMaxNodes = 3e7;
  SceneReasoning exact;
  try {
    exact = SceneReasoner(ex).run(s);
  } catch (const ModelTooLarge&) {
    return false;
  }
  const auto vs = variants();
  for (std::size_t k = 0; k < vs.size(); ++k) {
    const SceneReasoning r = SceneReasoner(vs[k].params).run(s);
    double sum = 0, mx = 0;
    for (std::size_t i = 0; i < r.relations.size(); ++i) {
      const double e = std::abs(r.relations[i].marginal - exact.relations[i].marginal);
      sum += e;
      mx = std::max(mx, e);
    }
    acc[k].meanSum += r.relations.empty() ? 0.0 : sum / static_cast<double>(r.relations.size());
    acc[k].max = std::max(acc[k].max, mx);
    acc[k].scenes++;
  }
  return true;
}

void report(const std::string& what, const std::vector<Errors>& acc) {
  std::printf("%-34s %6d", what.c_str(), acc[0].scenes);
  for (const Errors& e : acc) std::printf("   %7.4f %7.4f", e.meanSum / std::max(1, e.scenes), e.max);
  std::printf("\n");
}

}  // namespace

int main() {
  std::printf("marginal error against exact: mean of per-scene mean |error|, and largest |error|\n");
  std::printf("%-34s %6s", "scenes", "count");
  for (const auto& v : variants()) std::printf("   %7s %7s", (std::string(v.name) + ":mean").c_str(), "max");
  std::printf("\n");
  const std::string dir = std::string(LOCI_SOURCE_DIR) + "/examples/scenes";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Errors> all(variants().size());
  for (const auto& f : files) {
    std::vector<Errors> one(variants().size());
    const Scene s = loadPerceptionFile(f.string());
    if (!measure(s, one)) {
      std::printf("%-34s (exact reference over its budget: left out)\n", f.filename().string().c_str());
      continue;
    }
    measure(s, all);
    report(f.filename().string(), one);
  }
  report("all examples", all);
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{4, 1}, {4, 2}, {5, 2}}) {
    std::vector<Errors> acc(variants().size());
    std::mt19937_64 rng(1000 + 10 * n + b);
    for (int seed = 0; seed < 8; ++seed) measure(testing::randomScene(n, b, 0.9, rng), acc);
    report("random n=" + std::to_string(n) + " bases=" + std::to_string(b) + " (8 seeds)", acc);
  }
  return 0;
}
