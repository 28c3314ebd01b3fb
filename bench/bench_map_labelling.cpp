// The conceptual map's MAP labelling at building scale (issue 11): on the category
// graph of a grid building (sim/grid_building.h) the junction tree is refused from a
// few dozen areas, and the labelling is TRW-S (engine/approx/trws_map.h); the baseline,
// run in the same command, is the decoder it replaced, max-product loopy BP with the
// map's BP parameters (residual schedule, tolerance 1e-9, 1,000 passes). Per size: the
// best CPU time of R runs of each, the ratio, each labelling's log score on the
// category graph, TRW-S's bound, gap and stop, and whether max-product BP converged.
//
//   build/bench/bench_map_labelling [--areas=1000,10000] [--runs=1] [--stall-iterations=N]
//   (N: TrwsMapParams::stallIterations, to see whether a longer run closes the gap)
//   build/bench/bench_map_labelling --trws-only ...   # no max-product baseline
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/best_cpu_seconds.h"
#include "engine/approx/loopy_bp.h"
#include "engine/approx/trws_map.h"
#include "map/conceptual_map.h"
#include "sim/grid_building.h"
#include "sim/map_demo.h"

namespace loci {
namespace {

void runSize(std::size_t areas, int runs, std::size_t stall, bool trwsOnly) {
  static const KnowledgeBase kb = MapDemo::knowledgeBase();
  GridBuildingParams gp;
  gp.rooms = areas;
  const GridBuilding b = GridBuilding::make(kb.knowledge(), gp);
  ConceptualMap m(kb.knowledge());
  m.applyAll(b.updates);
  const FactorGraph& cg = m.categoryGraph().graph();

  LoopyBPParams bp = m.params().bp;  // what mapLabelling ran before TRW-S
  bp.semiring = BPSemiring::MaxProduct;
  InferenceResult mp, trws;
  const double mpSeconds = trwsOnly ? 0.0 : bench::bestCpuSeconds(runs, [&] { mp = LoopyBP(cg, bp).run(); });
  TrwsMapParams tp = m.params().trws;
  if (stall > 0) tp.stallIterations = stall;
  const double trwsSeconds = bench::bestCpuSeconds(runs, [&] { trws = TrwsMap(cg, {}, tp).run(); });
  const MapResult& t = trws.map.value();
  std::cout << std::setprecision(10);
  std::cout << areas << " areas (" << cg.numVariables() << " category variables, " << cg.numFactors()
            << " factors), best CPU time of " << runs << " run(s):\n";
  if (!trwsOnly)
    std::cout << "  max-product BP: " << std::setprecision(4) << mpSeconds << " s, " << mp.iterations << " passes, "
              << toString(mp.stop) << ", log score " << std::setprecision(10) << mp.map->logScore << "\n";
  std::cout << "  TRW-S:          " << std::setprecision(4) << trwsSeconds << " s, " << trws.iterations
            << " iterations, " << toString(trws.stop) << ", log score " << std::setprecision(10) << t.logScore
            << ", bound " << *t.upperBound << ", gap " << std::setprecision(3) << std::scientific << *t.gap()
            << std::defaultfloat << (t.exact ? " (certified optimal)" : " (not certified)") << std::endl;
  if (!trwsOnly)
    std::cout << "  ratio (max-product BP / TRW-S): " << std::setprecision(3) << mpSeconds / trwsSeconds << "x"
              << std::endl;
}

}  // namespace
}  // namespace loci

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes{1000, 10000};
  int runs = 1;
  std::size_t stall = 0;
  bool trwsOnly = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--areas=", 8) == 0) {
      sizes.clear();
      std::stringstream ss(argv[i] + 8);
      std::string item;
      while (std::getline(ss, item, ',')) sizes.push_back(std::strtoull(item.c_str(), nullptr, 10));
    } else if (std::strncmp(argv[i], "--runs=", 7) == 0) {
      runs = std::atoi(argv[i] + 7);
    } else if (std::strncmp(argv[i], "--stall-iterations=", 19) == 0) {
      stall = std::strtoull(argv[i] + 19, nullptr, 10);
    } else if (std::strcmp(argv[i], "--trws-only") == 0) {
      trwsOnly = true;
    } else {
      std::cerr << "usage: bench_map_labelling [--areas=N,N,...] [--runs=R] [--stall-iterations=N] [--trws-only]\n";
      return 2;
    }
  }
  if (sizes.empty() || runs < 1) {
    std::cerr << "bench_map_labelling: need at least one size and one run\n";
    return 2;
  }
  for (std::size_t n : sizes) loci::runSize(n, runs, stall, trwsOnly);
  return 0;
}
