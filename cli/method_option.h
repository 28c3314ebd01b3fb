// --method (and learn's --inference): the one set of inference method names every
// command accepts, jt, bp, brute, trw, gibbs and trws, each command taking the ones it can
// run. The old name `bf` (loci query) is refused with a hint to `brute`.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "engine/inference.h"

namespace loci::cli {

enum class CliMethod { JunctionTree, LoopyBP, BruteForce, TreeReweighted, Gibbs, Trws };

// "jt", "bp", "brute", "trw", "gibbs", "trws".
std::string methodName(CliMethod m);
// The method `name` names (any case), if it is one of `allowed`; else throws
// CLI::ValidationError for `option` listing the allowed names.
CliMethod parseMethod(const std::string& name, const std::vector<CliMethod>& allowed, const std::string& option);
// The engine's method (engine/inference.h) for jt, bp and brute; throws InvalidArgument
// for trw, gibbs and trws, which run outside infer().
Method engineMethod(CliMethod m);

// Adds `option` (default "--method") to cmd, setting `target` (whose value is the
// default), accepting `allowed`; `what` describes the methods for --help.
CLI::Option* addMethodOption(CLI::App& cmd, CliMethod& target, const std::vector<CliMethod>& allowed,
                             const std::string& what, const std::string& option = "--method");

}  // namespace loci::cli
