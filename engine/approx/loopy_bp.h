// Loopy belief propagation on a factor graph, sum-product and max-product.
//
// Update equations (factor a, variable i, psi_i = product of i's unary factors and
// evidence, N(i) = message factors of i):
//   cavity    q_{i\a}(x_i) = psi_i(x_i) * prod_{b in N(i), b != a} m_{b->i}(x_i)
//   message   m_{a->i}(x_i) ∝ SUM_{x_a \ x_i} f_a(x_a) * prod_{j in a, j != i} q_{j\a}(x_j)
//             (SUM is a sum for sum-product, a max for max-product)
//   belief    b_i(x_i) ∝ psi_i(x_i) * prod_{a in N(i)} m_{a->i}(x_i)
//             b_a(x_a) ∝ f_a(x_a) * prod_{i in a} q_{i\a}(x_i)
// Only factor->variable messages are stored (one contiguous array, see BPLayout);
// variable->factor messages are the cavities, recomputed from the stored messages.
// Messages are always normalised to sum 1 (log domain: log-sum-exp 0). Unary factors
// fold into psi (their message is the factor itself), which leaves the fixed points
// and the Bethe energy unchanged.
//
// Speed: a pairwise factor's message (any cardinalities, linear domain) is a dense
// matrix-vector product. Each variable also keeps its belief product P_i = psi_i prod_a m_{a->i}. For a
// binary pairwise factor the cavity is then q_{j\a} ∝ (P_j(0) m_{a->j}(1), P_j(1) m_{a->j}(0))
// (P_j / m_{a->j} without a division), so a message costs O(1) instead of O(degree);
// a zero or a product near underflow takes the general path (explicit cavities with
// rescaling, then log arithmetic), so results do not depend on the shortcut.
//
// Damping with weight d mixes each new (normalised) message with the old one,
//   m <- (1 - d) * m_new + d * m_old,
// in both domains (log domain: a log-sum-exp), so linear and log-domain runs follow the
// same iterates; the fixed points are those of undamped BP. In the linear domain that
// is one multiply-add per entry, so a damped update costs what an undamped one costs.
// The change of a message is the largest absolute difference of its (linear,
// normalised) entries; a run has converged when no message changed by more than the
// tolerance during a pass.
//
// Schedules. A pass updates every message once:
//   Parallel    all messages from the previous pass's messages (flooding); with
//               Params::threads > 1 the variables are split among threads, with the
//               same result at any thread count;
//   Sequential  in place, variable by variable in VarId order, each variable's incoming
//               messages in factor order (Gauss-Seidel);
//   Random      like Sequential, in a fresh random order each pass from a SeededRandom
//               seeded by Params::seed: blocks of 64 consecutive variables in random
//               order, each block's variables in random order (so a pass keeps the
//               memory locality of Sequential);
//   Residual    always the variable whose incoming messages would change most (their
//               largest residual), all its incoming messages at once; residuals are
//               exact, kept for every message with its candidate (the fresh message the
//               current messages give, which updating the variable applies: no message
//               is computed twice), and the variables' keys in an indexed max-heap bound
//               them from above (raised at once, lowered lazily when a variable comes to
//               the top). Converged means every residual <= tolerance.
//               A pass is as many message updates as there are edges (edges:
//               variable-factor pairs of factors of arity >= 2).
// The time limit is checked between passes (Residual: every 256 variable updates), and
// Params::progress, when set, is called after each pass.
//
// Oscillation (Params::fallback): a run of the pass schedules whose largest change has
// not reached a new minimum for Params::oscillationWindow passes is oscillating. With
// BPFallback::Damping the run then continues with damping raised (to
// Params::fallbackDamping, then halving 1 - d at each further oscillation, up to three
// times); with BPFallback::Residual it continues on the Residual schedule from the
// current messages. Each stage is reported in InferenceResult::stages (what ran, its
// passes and why it ended; StopReason::Oscillation for an abandoned stage).
//
// Threads (Params::threads, Parallel schedule only; at least 256 variables a thread,
// so small graphs run on one): the variables are cut into contiguous ranges, each
// message is computed from the previous pass alone, so the result is the same at any
// thread count. run() and the setters are for one thread at a time; the const reads
// (graph, evidence, params, layout, message, print) of a model that no thread is
// running or changing may come from several threads at once, as may reads of an
// InferenceResult (a plain value).
//
// log Z is the Bethe approximation -F_Bethe (exact on trees):
//   log Z ≈ sum_a sum_x b_a log(f_a / b_a) + sum_i [ sum_x b_i log psi_i
//                                                   + (d_i - 1) sum_x b_i log b_i ]
// with d_i = |N(i)|, 0 log 0 = 0; given for sum-product only. A factor's term is
// computed as log Z_a - sum_{i in a} sum_x b_a(x_i) log q_{i\a}(x_i) (Z_a the sum of
// f_a prod q; equal, since log(f_a / b_a) = log Z_a - sum_i log q_{i\a}), which needs
// no logarithm per table entry. Factor tables are kept
// scaled to a largest entry of 1 and the scales added back, so large potentials
// neither overflow nor lose log Z. For max-product the beliefs are normalised
// max-marginals.
//
// MAP (max-product): variables are decoded one at a time in breadth-first order of
// the graph (components in VarId order). Each takes the state maximising
//   psi_i(x_i) * prod_{a in N(i)} max_{x_a \ x_i, decoded ones fixed} f_a(x_a) prod q_{j\a}(x_j)
// (its max-marginal given the variables decoded so far); ties (within a relative 1e-12)
// go to the lowest state index. On trees this is an exact MAP assignment. The result's
// logScore is FactorGraph::logScore plus the evidence, and feasible says whether it is
// > -inf; an impossible assignment is reported with feasible = false, never silently.
//
// Zeros: an all-zero message, cavity or belief means the evidence (or the model)
// has probability zero (BP only removes states that are in no solution), and throws
// InconsistentEvidence naming the evidence. (By induction: a solution's states keep
// positive support in every message, damped or not; warm starts reset zeros.) In
// linear mode a product that runs towards underflow is rescaled or redone with log
// arithmetic, so no NaN arises; only an entry below ~1e-308 of its own normalised
// message can still round to zero there; logDomain avoids that in the messages.
// Underflow: BP's belief of a state that no hard zero rules out is positive in exact
// arithmetic, but on some loopy models it shrinks by a constant factor every pass
// (seeds 7019 and 9663 of tests/engine/test_inference_robustness.cpp: about 1e-83
// after 30 passes, 1e-253 after 100) and falls below the smallest double, in either
// domain (log domain: when the belief is made linear). Such zeros are listed in InferenceResult::underflow: the zero
// marginals at states that arc consistency (engine/graph/arc_consistency.h) keeps;
// its domains are computed when a marginal is 0 and kept until the evidence or the
// zeros of a factor change.
// Every other zero is a hard zero (BP's zeros in exact arithmetic are exactly the
// states arc consistency removes, once the zeros have propagated).
//
// Incremental use: the object keeps its messages. After setFactor (same scope),
// setEvidence or setParams, run() starts from the previous messages (warm start);
// messages holding a zero are reset to uniform first, since a zero derived from the
// old model need not hold in the new one. reset() forces a cold start.
// Local warm starts (Residual schedule without fallback): the residuals, candidates and
// heap of a run are kept, and after setFactor on unary factors only the messages out of
// their variables are recomputed, so a run after a local change costs what the change
// propagates to, not the graph's size (no pass over all messages: the check for zero
// messages is skipped unless the last run wrote one, and the zero-potential check is
// kept as a count). With factorBeliefs off, the beliefs and log Z terms of the
// variables and factors the run did not reach are kept from the previous run too.
// A non-unary setFactor is local too (the messages out of the factor change: its
// variables are treated as changed), and so is extend(). Anything else (setEvidence,
// setParams, setMessage, another schedule, a reset zero message) recomputes everything,
// as a cold start does.
//
// Structural growth (extend): variables and factors are appended in place; every kept
// message, residual, belief and table keeps its value, new messages start uniform, and
// the new factors' variables count as changed. The edge arrays grow in place
// (BPLayout::append: a variable whose spare edge slots ran out moves its edges to the
// end with twice the room), so an extend costs what it appends, amortised; when the
// holes left behind pass half the live edges the layout is built afresh and the arrays
// copied (linear in the graph, no message recomputed). Every schedule visits each
// variable's edges in factor order, as in a layout built from scratch, so an extended
// model iterates exactly as a fresh one from the same messages. A factor is taken out by
// setFactor with a table of ones: its messages become uniform, and its Bethe terms
// cancel exactly (its belief is the product of its cavities), so beliefs and log Z are
// those of the graph without it. A variable left with a table of ones and no other
// factor adds log(card) to log Z, which the caller subtracts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/approx/bp_layout.h"
#include "engine/approx/indexed_max_heap.h"
#include "engine/base/seeded_random.h"
#include "engine/graph/arc_consistency.h"
#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

class Stopwatch;

enum class BPSchedule { Parallel, Sequential, Random, Residual };
enum class BPSemiring { SumProduct, MaxProduct };
// What a pass schedule does when it oscillates (see above).
enum class BPFallback { None, Damping, Residual };

std::string toString(BPSchedule s);
// "parallel", "sequential", "random", "residual"; nullopt otherwise.
std::optional<BPSchedule> parseBPSchedule(const std::string& name);
std::string toString(BPFallback f);
// "none", "damping", "residual"; nullopt otherwise.
std::optional<BPFallback> parseBPFallback(const std::string& name);

// What a run reports between passes (LoopyBPParams::progress).
struct BPProgress {
  std::size_t passes = 0;  // completed (Residual: updates / edges)
  double maxDiff = 0.0;    // largest message change of the last pass (Residual: largest residual)
  double seconds = 0.0;    // since run() started
};

struct LoopyBPParams {
  BPSemiring semiring = BPSemiring::SumProduct;
  BPSchedule schedule = BPSchedule::Sequential;
  bool logDomain = false;    // messages and tables as logarithms (slower, no underflow)
  double damping = 0.0;      // weight of the old message, in [0, 1)
  double tolerance = 1e-9;   // on the largest message change in a pass
  std::size_t maxIterations = 10000;                            // passes
  double maxSeconds = std::numeric_limits<double>::infinity();  // wall-time limit of run()
  std::uint64_t seed = 1;     // for the Random schedule
  bool factorBeliefs = true;  // fill InferenceResult::factorMarginals
  std::size_t threads = 1;    // Parallel schedule: threads (0: one per hardware thread)
  BPFallback fallback = BPFallback::None;  // when a pass schedule oscillates
  std::size_t oscillationWindow = 50;      // passes without a new smallest change: oscillating
  double fallbackDamping = 0.5;            // BPFallback::Damping: the first damping tried
  // Called after every pass (Residual: every pass-worth of updates), e.g. to show
  // progress; empty: not called.
  std::function<void(const BPProgress&)> progress;
};

class LoopyBP {
 public:
  using Params = LoopyBPParams;

  // The object keeps its own copy of the graph (setFactor changes it); pass an rvalue
  // to move a large graph in instead of copying it.
  explicit LoopyBP(FactorGraph g, Params p = {});
  LoopyBP(FactorGraph g, const Evidence& e, Params p = {});
  // One run on g without copying it (the object lives only for the call): what
  // LoopyBP(g, e, p).run() returns.
  static InferenceResult solve(const FactorGraph& g, const Evidence& e, const Params& p);

  // Runs to convergence or a limit, from the current messages. Throws
  // InconsistentEvidence when the evidence has probability zero.
  InferenceResult run();

  // Replaces factor i (same scope); the next run() warm-starts.
  void setFactor(std::size_t i, Factor f);
  // Appends variables (ids numVariables(), ...) and then factors (which may use them)
  // to the graph; the next run() warm-starts (see "Structural growth"). Throws
  // InvalidArgument, leaving the object unchanged, on a bad scope or a taken name.
  void extend(const std::vector<Variable>& vars, const std::vector<Factor>& factors);
  // Replaces the evidence; the next run() warm-starts.
  void setEvidence(const Evidence& e);
  void setParams(const Params& p);
  // Uniform messages: the next run() starts cold.
  void reset();

  const FactorGraph& graph() const { return borrowed_ ? *borrowed_ : own_; }
  const Evidence& evidence() const { return e_; }
  const Params& params() const { return p_; }
  const BPLayout& layout() const { return L_; }
  // Normalised linear copy of the message from factor a to variable v (a must be a
  // factor of arity >= 2 holding v): for tests and diagnostics.
  std::vector<double> message(std::size_t a, VarId v) const;
  // Seeds the message from factor a to variable v (linear, any positive scale; it is
  // normalised), so that a rebuilt graph can start from the messages of a previous run
  // matched by name. Messages not seeded start uniform; the next run() warm-starts.
  void setMessage(std::size_t a, VarId v, const std::vector<double>& m);

  void print(std::ostream& os) const;

 private:
  struct PairEdge {  // binary pairwise fast path: edge into i from the other variable j
    double t[4];     // f(x_i, x_j) at t[2 * x_i + x_j], working domain
    std::uint32_t rev, prodJ;  // offsets of the message m_{a->j} and of j's belief product
  };

  // Scratch memory of the generic kernels, one per thread.
  struct Work {
    std::vector<double> cav;             // cavities: maxArity * maxCard
    std::vector<double> out, acc;        // one message
    std::vector<std::uint32_t> states;   // odometer
  };

  // borrowed: the graph to run on without a copy (solve()); null: own.
  LoopyBP(const FactorGraph* borrowed, FactorGraph own, const Evidence& e, Params p);
  // extend()'s two ways to grow the layout and the edge arrays: in place (amortised
  // O(appended)), or built afresh when the holes of moved edges pass half the live ones.
  void growInPlace(std::size_t nf0, bool keepRes);
  void relayout(std::size_t n0, bool keepRes);
  void loadAll();
  void loadFactor(std::size_t a);
  void loadPsi(VarId v);
  // Sets a factor's or psi's log scale, keeping zeroScales_.
  void setScale(double& slot, double logScale);
  void initMessages();
  void resetZeroMessages();
  [[noreturn]] void inconsistent(const std::string& where) const;

  // How a schedule's run ended.
  struct ScheduleRun {
    std::size_t passes = 0, updates = 0;
    double maxDiff = 0.0;
    StopReason stop = StopReason::IterationLimit;
  };

  template <bool Log, bool Max> InferenceResult runImpl();
  template <bool Log, bool Max> ScheduleRun runSchedule(const Stopwatch& clock);
  // The stages of a run with a fallback; p_ is the user's again afterwards.
  template <bool Log, bool Max> ScheduleRun runStages(const Stopwatch& clock, std::vector<RunStage>& stages);
  void setDamping(double d);
  void makeWork(Work& w) const;
  // The schedules, one unit each (bp_schedule_<name>.cpp): each runs from the current
  // messages to convergence or a limit, keeping prod_ up to date.
  template <bool Log, bool Max> ScheduleRun runParallel(const Stopwatch& clock);
  template <bool Log, bool Max> ScheduleRun runSequential(const Stopwatch& clock);
  template <bool Log, bool Max> ScheduleRun runRandom(const Stopwatch& clock);
  template <bool Log, bool Max> ScheduleRun runResidual(const Stopwatch& clock);
  // The loop of the schedules that work in passes (pass() updates every message once
  // and returns the largest change): time limit, progress, convergence.
  ScheduleRun passLoop(const Stopwatch& clock, const std::function<double()>& pass);

  // Kernels (bp_kernels.h).
  template <bool Log> bool cavity(std::uint32_t j, std::uint32_t exclude, const double* M, double* out) const;
  template <bool Log, bool Max> bool computeGeneric(std::uint32_t e, const double* M, double* out, Work& w) const;
  template <bool Log> void refreshProd(std::uint32_t v, const double* M, double* P) const;
  template <bool Log, bool Max>
  double sweepVariable(std::uint32_t v, const double* Min, const double* Pin, double* Mout, double* Pout, Work& w) const;
  template <bool Log> double finish(std::uint32_t e, double* out, const double* old) const;
  template <bool Log> double damp(double fresh, double old) const;
  template <bool Log, bool Max>
  double update(std::uint32_t e, const double* M, const double* P, double* dst, const double* old, Work& w) const;
  template <bool Log, bool Max>
  double updateGeneric(std::uint32_t e, const double* M, double* dst, const double* old, Work& w) const;
  template <bool Log, bool Max>
  bool pairMessage(const PairEdge& pe, const double* M, const double* P, double& o0, double& o1) const;
  // Residual schedule: edge e's fresh message (normalised, undamped) into dst; returns
  // the change its (damped) update would make, the residual.
  template <bool Log, bool Max>
  double candidate(std::uint32_t e, const double* M, const double* P, double* dst, Work& w) const;
  // Results (bp_beliefs.cpp, bp_map_decoding.cpp).
  template <bool Log, bool Max> void beliefs(InferenceResult& r);
  // Variable v's belief into marg_[v] and its log Z term; factor a's log Z term (and
  // its belief into B, scaled to sum 1).
  template <bool Log, bool Max> double variableTerm(VarId v);
  template <bool Log, bool Max> double factorTerm(std::size_t a, std::vector<double>& B);
  // Whether this run's residuals (and, with factorBeliefs off, beliefs) are kept for
  // the next: the Residual schedule without a fallback.
  bool localWarmStarts() const { return p_.schedule == BPSchedule::Residual && p_.fallback == BPFallback::None; }
  // Forgets the kept residuals and beliefs: the next run recomputes them all.
  void dropLocalState() { resValid_ = false, beliefsValid_ = false; }
  template <bool Log> void decodeMap(InferenceResult& r);

  // The graph this object owns, copied from the borrowed one first: for edits.
  FactorGraph& ownedGraph();
  const FactorGraph* borrowed_ = nullptr;  // set by solve() only; ownedGraph() copies it before an edit
  FactorGraph own_;
  Evidence e_;
  Params p_;
  BPLayout L_;
  // Working tables, scaled to a largest entry of 1 (log: 0); the scales go to log Z.
  std::vector<double> table_, logScale_;
  std::vector<double> psi_, psiLogScale_;
  std::vector<double> prod_, prodNext_;  // psi_v * prod of the messages into v (unnormalised belief)
  std::vector<PairEdge> pair_;
  std::vector<std::uint8_t> fast_;     // edge uses pair_
  std::vector<std::uint8_t> fastVar_;  // binary variable whose edges are all fast
  std::vector<double> msg_, next_;
  std::vector<Work> work_;                 // one per thread (work_[0]: the caller's)
  std::vector<std::uint32_t> order_;       // Random schedule
  SeededRandom rng_;
  double logDamp_ = 0.0, logKeep_ = 0.0;  // log d and log(1 - d), for log-domain damping
  bool warm_ = false;
  // Local warm starts (see above): each edge's residual and candidate message after the
  // last Residual run and the heap of the variables' largest residuals, the variables
  // whose psi changed since, and which variables the current run reached.
  std::vector<double> res_, cand_;
  IndexedMaxHeap heap_;
  std::vector<std::uint32_t> dirty_;
  std::vector<std::uint8_t> touched_;
  bool resValid_ = false;
  bool resStart_ = false, beliefStart_ = false;  // this run started from kept state
  // A Residual run wrote a message holding a zero since the last check of every message
  // (which a local warm start skips otherwise).
  bool zeroMessage_ = false;
  // Factors and local potentials zero everywhere (run() then throws): counted as they
  // are loaded, so that a run need not look at all of them.
  std::size_t zeroScales_ = 0;
  // The last run's variable beliefs and log Z terms (kept when factorBeliefs is off).
  std::vector<std::vector<double>> marg_;
  std::vector<double> varTerm_, factorTerm_;
  bool beliefsValid_ = false;
  bool detectOscillation_ = false;  // passLoop gives up an oscillating stage
  // Arc consistency's domains, for InferenceResult::underflow; kept while the zero
  // pattern of the factors and the evidence stays (a unary update keeps it).
  std::optional<ArcConsistency::Domains> domains_;
  bool domainsValid_ = false;
};

}  // namespace loci
