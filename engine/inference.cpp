#include "engine/inference.h"

#include "engine/brute_force.h"
#include "engine/error.h"

namespace loci {

InferenceResult infer(const FactorGraph& g, const Evidence& e, const InferOptions& options) {
  switch (options.method) {
    case Method::BruteForce: return BruteForce().run(g, e);
    case Method::JunctionTree:
    case Method::LoopyBP:
      // Wired to JunctionTree / LoopyBP when those land; until then exact by enumeration.
      return BruteForce().run(g, e);
  }
  throw InvalidArgument("infer: unknown method");
}

}  // namespace loci
