// `loci infer FILE`: marginals, log Z and MAP of a .uai, .fg, .bif or .xmlbif model (of the --query
// variables only, when given), with the stage times under --timings.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "cli/command_registry.h"
#include "cli/evidence_option.h"
#include "cli/junction_tree_options.h"
#include "cli/method_option.h"
#include "cli/readable_file.h"
#include "cli/timings_option.h"
#include "cli/variable_lookup.h"
#include "engine/approx/gibbs_marginals.h"
#include "engine/approx/trw_bp.h"
#include "engine/approx/trws_map.h"
#include "engine/base/error.h"
#include "engine/inference.h"
#include "engine/io/model_file.h"
#include "engine/io/result_json.h"
#include "engine/io/uai_answers.h"

namespace loci::cli {
namespace {

struct InferArgs {
  std::string model, answers;
  EvidenceOption evidence;
  JunctionTreeOptions jt;
  CliMethod method = CliMethod::JunctionTree;
  TreeReweightedBPParams trw;
  GibbsMarginalsParams gibbs;
  BPSchedule schedule = BPSchedule::Sequential;
  BPFallback fallback = BPFallback::None;
  Ordering ordering = Ordering::Best;
  double damping = 0.0, tol = 1e-9, maxSeconds = 0.0;
  std::size_t maxIter = 10000, threads = 1;
  bool map = false, json = false, logDomain = false;
  std::vector<std::string> queries;
  IoLimits io;
  TimingsOption timings;
};

InferenceResult runTreeReweighted(const InferArgs& a, const FactorGraph& g, const Evidence& e) {
  TreeReweightedBPParams p = a.trw;
  p.damping = a.damping;
  p.tolerance = a.tol;
  p.maxIterations = a.maxIter;
  if (a.maxSeconds > 0) p.maxSeconds = a.maxSeconds;
  return TreeReweightedBP(g, e, p).run();
}

// TRW-S takes the iteration and time limits; its other knobs keep their defaults.
InferenceResult runTrws(const InferArgs& a, const FactorGraph& g, const Evidence& e) {
  TrwsMapParams p;
  p.maxIterations = a.maxIter;
  if (a.maxSeconds > 0) p.maxSeconds = a.maxSeconds;
  return TrwsMap(g, e, p).run();
}

// Per variable, the Monte-Carlo standard error of each marginal entry.
void printStdErrors(std::ostream& os, const GibbsMarginalsResult& mc, const GibbsMarginalsParams& p,
                    const FactorGraph& g) {
  os << "Monte-Carlo standard errors (batch means over " << p.chains << " chains x " << p.batches << " batches, "
     << mc.samplesPerChain << " samples per chain):\n";
  for (VarId v = 0; v < mc.stdError.size(); ++v) {
    os << "  " << g.variable(v).name() << ":";
    for (double se : mc.stdError[v]) os << " " << se;
    os << "\n";
  }
}

nlohmann::ordered_json stdErrorsJson(const GibbsMarginalsResult& mc, const FactorGraph& g) {
  nlohmann::ordered_json se = nlohmann::ordered_json::object();
  for (VarId v = 0; v < mc.stdError.size(); ++v) se[g.variable(v).name()] = mc.stdError[v];
  return se;
}

// The variables --query names (a name, else a numeric id); all when none is given.
std::vector<VarId> queriedIds(const InferArgs& a, const FactorGraph& g) {
  std::vector<VarId> ids;
  for (const std::string& q : a.queries) {
    const auto v = findVariable(g, q);
    if (!v) throw CLI::ValidationError("--query", "the model has no variable named '" + q + "' (nor one of that id)");
    ids.push_back(*v);
  }
  if (ids.empty())
    for (VarId v = 0; v < g.numVariables(); ++v) ids.push_back(v);
  return ids;
}

// The text report; with --query, the summary and the queried variables' lines only.
void printResult(const InferenceResult& r, const FactorGraph& g, const InferArgs& a, const std::vector<VarId>& ids) {
  if (a.queries.empty()) {
    r.print(std::cout, &g);
    return;
  }
  InferenceResult summary = r;
  summary.marginals.clear();
  std::ostringstream head;
  summary.print(head, &g);
  std::cout << head.str() << std::fixed << std::setprecision(6);
  for (VarId v : ids) {
    const Variable& var = g.variable(v);
    std::cout << "  " << std::left << std::setw(24) << var.name() << std::right;
    for (std::size_t s = 0; s < var.card() && v < r.marginals.size(); ++s)
      std::cout << " " << var.states()[s] << "=" << r.marginals[v][s];
    if (r.map && v < r.map->assignment.size()) std::cout << "   map: " << var.states()[r.map->assignment[v]];
    std::cout << "\n";
  }
  std::cout << std::defaultfloat;
}

void runInfer(const InferArgs& a) {
  a.timings.stage("read");
  const FactorGraph g = readModelFile(a.model, a.io);
  const Evidence e = a.evidence.evidenceFor(g, a.io);
  const std::vector<VarId> ids = queriedIds(a, g);
  InferOptions o;
  // TRW, Gibbs and TRW-S run here, not through infer(): their results carry more than
  // an InferenceResult (TRW's log Z is a bound, Gibbs has standard errors, TRW-S is MAP
  // only).
  const bool trw = a.method == CliMethod::TreeReweighted, gibbs = a.method == CliMethod::Gibbs,
             trws = a.method == CliMethod::Trws;
  if (!trw && !gibbs && !trws) o.method = engineMethod(a.method);
  o.jt.threads = a.threads;
  o.map = a.map;
  o.jt.ordering.method = a.ordering;
  a.jt.applyTo(o.jt, a.json);
  o.bp.schedule = a.schedule;
  o.bp.damping = a.damping;
  o.bp.tolerance = a.tol;
  o.bp.maxIterations = a.maxIter;
  o.bp.logDomain = a.logDomain;
  o.bp.fallback = a.fallback;
  o.bp.threads = a.threads;
  o.bp.factorBeliefs = false;  // the CLI reports variable marginals only
  if (a.maxSeconds > 0) o.bp.maxSeconds = a.maxSeconds;
  double shownAt = 0.0;
  if (a.method == CliMethod::LoopyBP && !a.json) {
    std::cerr << "loci: running loopy BP on " << g.numVariables() << " variables, " << g.numFactors()
              << " factors...\n";
    // A line a second while it runs; quick runs print none.
    o.bp.progress = [&shownAt, tol = a.tol](const BPProgress& p) {
      if (p.seconds < shownAt + 1.0) return;
      shownAt = p.seconds;
      std::cerr << "loci: BP pass " << p.passes << ", largest message change " << p.maxDiff << " (tolerance " << tol
                << "), " << static_cast<long>(p.seconds) << " s\n";
    };
  }
  std::optional<GibbsMarginalsResult> mc;
  InferenceResult r;
  if ((trw || gibbs) && a.map)
    throw CLI::ValidationError("--map", "needs --method jt, bp, brute or trws (trw and gibbs give marginals only)");
  if (trws && !a.map) throw CLI::ValidationError("--method", "trws gives a MAP assignment only: add --map");
  a.timings.stage("solve");
  if (trw) {
    r = runTreeReweighted(a, g, e);
  } else if (trws) {
    r = runTrws(a, g, e);
  } else if (gibbs) {
    GibbsMarginalsParams p = a.gibbs;
    p.threads = a.threads;
    mc = GibbsMarginals(p).run(g, e);
    r = mc->inference;
  } else {
    withJunctionTreeHint([&] { r = infer(g, e, o); });
  }
  a.timings.stage("write");
  if (!a.answers.empty()) {
    std::ofstream mar(a.answers + ".MAR");
    UaiAnswers::writeMar(mar, r.marginals);
    if (r.logZ) {
      std::ofstream pr(a.answers + ".PR");
      UaiAnswers::writePr(pr, *r.logZ);
    }
    if (r.map) {
      std::ofstream mp(a.answers + ".MAP");
      UaiAnswers::writeMap(mp, r.map->assignment);
    }
    if (!mar) throw Error("cannot write " + a.answers + ".MAR");
  }
  if (a.json) {
    writeResultJson(std::cout, r, g, &ids, [&] {
      nlohmann::ordered_json j;
      if (trw) j["log_z_is_upper_bound"] = r.converged();  // the TRW bound holds at a fixed point
      if (mc) {
        j["marginal_std_errors"] = stdErrorsJson(*mc, g);
        j["std_error_method"] = "batch means";
        j["samples_per_chain"] = mc->samplesPerChain;
        j["chains"] = a.gibbs.chains;
      }
      a.timings.addTo(j);
      return j;
    });
  } else {
    std::cout << a.model << ": " << g.numVariables() << " variables, " << g.numFactors() << " factors";
    if (!e.empty()) std::cout << ", evidence " << e.describe(g);
    std::cout << "\n";
    printResult(r, g, a, ids);
    if (trw)
      std::cout << (r.converged() ? "log Z above: the TRW upper bound\n"
                                  : "log Z above: TRW value at the last iterate (not converged: no bound)\n");
    if (mc) printStdErrors(std::cout, *mc, a.gibbs, g);
  }
  std::cout.flush();
  a.timings.report();
  if (r.map && !r.map->feasible)
    std::cerr << "loci: warning: the MAP assignment found has probability zero (infeasible)\n";
}

const CommandRegistrar registrar([](CLI::App& app) {
  auto args = std::make_shared<InferArgs>();
  CLI::App* cmd = app.add_subcommand("infer", "Marginals, log Z and MAP of a .uai, .fg, .bif or .xmlbif model");
  cmd->add_option("FILE", args->model, "Model file (.uai, .fg, .bif, .xmlbif or .xml; names of a .uai or .fg from FILE.names.json)")->required()->check(kReadableFile);
  args->evidence.addTo(*cmd);
  addMethodOption(*cmd, args->method,
                  {CliMethod::JunctionTree, CliMethod::LoopyBP, CliMethod::BruteForce, CliMethod::TreeReweighted,
                   CliMethod::Gibbs, CliMethod::Trws},
                  "jt (exact junction tree), bp (loopy BP), brute (enumeration), trw (tree-reweighted BP: "
                  "marginals and an upper bound on log Z), gibbs (Gibbs sampling with standard errors) or trws "
                  "(TRW-S, with --map only: a MAP assignment and an upper bound on its log score that certifies "
                  "it when the gap closes)");
  const std::map<std::string, BPSchedule> schedules{{"parallel", BPSchedule::Parallel},
                                                    {"sequential", BPSchedule::Sequential},
                                                    {"random", BPSchedule::Random},
                                                    {"residual", BPSchedule::Residual}};
  cmd->add_option("--schedule", args->schedule, "BP schedule: parallel, sequential, random or residual")
      ->transform(CLI::CheckedTransformer(schedules, CLI::ignore_case).description(""))
      ->type_name("parallel|sequential|random|residual")
      ->default_str("sequential");
  const std::map<std::string, BPFallback> fallbacks{
      {"none", BPFallback::None}, {"damping", BPFallback::Damping}, {"residual", BPFallback::Residual}};
  cmd->add_option("--fallback", args->fallback,
                  "BP: when a pass schedule oscillates, continue with raised damping or the residual schedule")
      ->transform(CLI::CheckedTransformer(fallbacks, CLI::ignore_case).description(""))
      ->type_name("none|damping|residual")
      ->default_str("none");
  cmd->add_option("--threads", args->threads,
                  "Threads for BP's parallel schedule, the junction tree's subtrees and Gibbs chains (0: one per "
                  "hardware thread)")
      ->capture_default_str();
  cmd->add_option("--damping", args->damping, "BP and TRW damping: weight of the old message, in [0, 1)")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  cmd->add_option("--tol", args->tol, "BP and TRW tolerance on the largest message change")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-iter", args->maxIter, "BP, TRW and TRW-S iteration (pass) limit")->capture_default_str();
  cmd->add_option("--max-time", args->maxSeconds, "BP, TRW and TRW-S time limit in seconds (0: none)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--log-domain", args->logDomain, "BP messages in the log domain");
  cmd->add_option("--trees", args->trw.spanningTrees, "TRW: random spanning trees averaged into the edge weights")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--samples", args->gibbs.samples, "Gibbs: samples per chain after the burn-in")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--burn-in", args->gibbs.burnIn, "Gibbs: sweeps before a chain's first sample")->capture_default_str();
  cmd->add_option("--thinning", args->gibbs.thinning, "Gibbs: sweeps between samples")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--chains", args->gibbs.chains, "Gibbs: independent chains")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--batches", args->gibbs.batches, "Gibbs: batches per chain for the batch-means standard error")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed", args->gibbs.seed, "Gibbs (chain c: seed + c) and TRW (spanning trees): random seed")
      ->capture_default_str();
  const std::map<std::string, Ordering> orderings{{"best", Ordering::Best},         {"amd", Ordering::Amd},
                                                  {"camd", Ordering::Camd},         {"minfill", Ordering::MinFill},
                                                  {"mindegree", Ordering::MinDegree}, {"minweight", Ordering::MinWeight}};
  cmd->add_option("--ordering", args->ordering, "JT elimination order: best, amd, camd, minfill, mindegree, minweight")
      ->transform(CLI::CheckedTransformer(orderings, CLI::ignore_case).description(""))
      ->type_name("NAME")
      ->default_str("best");
  args->jt.addTo(*cmd);
  cmd->add_flag("--map", args->map, "Also compute a MAP assignment");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_option("--query", args->queries, "Print only these variables (names, or ids when no name matches)")
      ->expected(1, -1);
  cmd->add_option("--max-model-bytes", args->io.maxFileBytes, "Largest model or evidence file read, in bytes")
      ->capture_default_str();
  cmd->add_option("--max-model-memory", args->io.maxMemoryBytes,
                  "Memory budget of the model read (tables and variables), in bytes (docs/limits.md)")
      ->capture_default_str();
  args->timings.addTo(*cmd);
  cmd->add_option("--uai-answers", args->answers, "Also write PREFIX.MAR, PREFIX.PR (log10 Z) and PREFIX.MAP");
  cmd->callback([args] {
    args->trw.seed = args->gibbs.seed;
    runInfer(*args);
  });
});

}  // namespace
}  // namespace loci::cli
