#include "physics/sparse_bayes_logistic.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {
namespace {

// log sigma(a), without overflow for large |a|.
double logSigmoid(double a) { return a >= 0 ? -std::log1p(std::exp(-a)) : a - std::log1p(std::exp(a)); }

Eigen::VectorXd sigmoid(const Eigen::VectorXd& a) {
  return a.unaryExpr([](double x) { return x >= 0 ? 1.0 / (1.0 + std::exp(-x)) : std::exp(x) / (1.0 + std::exp(x)); });
}

double logPosterior(const Eigen::VectorXd& a, const Eigen::VectorXd& t, const Eigen::VectorXd& w,
                    const Eigen::VectorXd& alpha) {
  double l = 0.0;
  for (Eigen::Index n = 0; n < a.size(); ++n) l += t(n) > 0.5 ? logSigmoid(a(n)) : logSigmoid(-a(n));
  return l - 0.5 * (alpha.array() * w.array().square()).sum();
}

using ConstRef = Eigen::Ref<const Eigen::MatrixXd>;

// The active columns of phi, in the order they came in. Room for more is kept, so that
// adding or deleting one moves columns instead of rebuilding an N x k matrix every step.
class ActiveColumns {
 public:
  explicit ActiveColumns(const Eigen::MatrixXd& phi) : phi_(phi) {}
  void add(Eigen::Index j) {
    if (k_ == store_.cols()) store_.conservativeResize(phi_.rows(), std::min(phi_.cols(), std::max<Eigen::Index>(8, 2 * k_)));
    store_.col(k_++) = phi_.col(j);
  }
  void remove(Eigen::Index i) {
    for (Eigen::Index c = i; c + 1 < k_; ++c) store_.col(c) = store_.col(c + 1);
    --k_;
  }
  ConstRef matrix() const { return store_.leftCols(k_); }

 private:
  const Eigen::MatrixXd& phi_;
  Eigen::MatrixXd store_;
  Eigen::Index k_ = 0;
};

// Scratch for the row blocks of the N-row products (rowBlock x M each).
struct BlockScratch {
  Eigen::MatrixXd a, b;
  Eigen::Index rows = 0;
  BlockScratch(Eigen::Index n, Eigen::Index m, std::size_t rowBlock)
      : a(std::min<Eigen::Index>(n, static_cast<Eigen::Index>(rowBlock)), m), b(a.rows(), m), rows(a.rows()) {}
};

// G = Phi_a^T B Phi_a (B = diag(y (1 - y))), as symmetric rank updates over row blocks:
// half the products of a general one. Only its lower triangle is filled.
Eigen::MatrixXd gram(ConstRef phiA, const Eigen::VectorXd& y, BlockScratch& scratch) {
  const Eigen::Index n = phiA.rows(), k = phiA.cols();
  const Eigen::VectorXd rootB = (y.array() * (1.0 - y.array())).sqrt();
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index r = 0; r < n; r += scratch.rows) {
    const Eigen::Index len = std::min(scratch.rows, n - r);
    auto scaled = scratch.a.topLeftCorner(len, k);
    scaled.noalias() = rootB.segment(r, len).asDiagonal() * phiA.middleRows(r, len);
    g.selfadjointView<Eigen::Lower>().rankUpdate(scaled.transpose());
  }
  return g;
}

// The Laplace approximation on the active columns: w moved to the posterior mode,
// Sigma its covariance, y the fitted probabilities, g = Phi_a^T B Phi_a at them (full).
// gCurrent: g already holds it at the warm start. After an addition (weight 0) or a
// re-estimate that start is the last fit's mode, whose B the statistics used, so g comes
// from them and the first Newton step needs no pass over the rows (not after a deletion:
// dropping a weight moves the start). False when Newton fails.
bool laplace(ConstRef phiA, const Eigen::VectorXd& t, const Eigen::VectorXd& alpha, const SparseBayesLogisticParams& p,
             BlockScratch& scratch, bool gCurrent, Eigen::VectorXd& w, Eigen::MatrixXd& sigma, Eigen::VectorXd& y,
             Eigen::MatrixXd& g) {
  Eigen::VectorXd a = phiA * w;
  double objective = logPosterior(a, t, w, alpha);
  Eigen::LLT<Eigen::MatrixXd> llt;
  bool gramCurrent = gCurrent, factored = false;  // g is at the current a; llt is of g + A
  const auto factor = [&] {
    if (!gramCurrent) g = gram(phiA, y, scratch), gramCurrent = true;
    Eigen::MatrixXd h = g;
    h.diagonal() += alpha;
    llt.compute(h);
    factored = true;
    return llt.info() == Eigen::Success;
  };
  for (std::size_t it = 0; it < p.newtonIterations; ++it) {
    y = sigmoid(a);
    const Eigen::VectorXd grad = phiA.transpose() * (t - y) - alpha.cwiseProduct(w);
    if (grad.cwiseAbs().maxCoeff() < p.newtonTolerance) break;
    if (!factor()) return false;
    const Eigen::VectorXd step = llt.solve(grad);
    if (!step.allFinite()) return false;
    // The Newton decrement grad^T H^-1 grad / 2 is the gain a full step expects: below
    // the tolerance the mode is found, whatever the gradient's scale (it grows with N).
    if (0.5 * grad.dot(step) < p.newtonTolerance) break;
    // Halve the step until the log posterior does not fall (it is concave: this ends).
    bool moved = false;
    double scale = 1.0;
    for (int k = 0; k < 30 && !moved; ++k, scale *= 0.5) {
      const Eigen::VectorXd wTry = w + scale * step;
      const Eigen::VectorXd aTry = phiA * wTry;
      const double o = logPosterior(aTry, t, wTry, alpha);
      if (o >= objective - 1e-12) {
        w = wTry, a = aTry, objective = o;
        gramCurrent = factored = false, moved = true;
      }
    }
    // No step that keeps the objective: the mode is found to rounding (on large data
    // the log posterior's rounding exceeds any further gain); more steps would repeat this.
    if (!moved) break;
  }
  y = sigmoid(a);
  if (!factored && !factor()) return false;
  g.triangularView<Eigen::StrictlyUpper>() = g.transpose();
  sigma = llt.solve(Eigen::MatrixXd::Identity(phiA.cols(), phiA.cols()));
  return sigma.allFinite() && w.allFinite();
}

// S_m and Q_m of every feature (the header's equations) at the Laplace fit, with
// C_m = phi_m^T B Phi_a (rows of c) and d_m = phi_m^T B phi_m. For an active feature
// they are in g; for the others they are computed over row blocks.
void statistics(const Eigen::MatrixXd& phi, const Eigen::VectorXd& t, const std::vector<std::size_t>& active,
                ConstRef phiA, const Eigen::VectorXd& y, const Eigen::MatrixXd& g, const Eigen::MatrixXd& sigma,
                BlockScratch& scratch, Eigen::MatrixXd& c, Eigen::VectorXd& d, Eigen::VectorXd& sAll,
                Eigen::VectorXd& qAll) {
  const Eigen::Index n = phi.rows(), m = phi.cols(), k = phiA.cols();
  std::vector<Eigen::Index> rest;  // the inactive features
  std::vector<bool> in(static_cast<std::size_t>(m), false);
  for (std::size_t j : active) in[j] = true;
  for (Eigen::Index j = 0; j < m; ++j)
    if (!in[static_cast<std::size_t>(j)]) rest.push_back(j);
  const auto nRest = static_cast<Eigen::Index>(rest.size());
  const Eigen::VectorXd b = y.array() * (1.0 - y.array());
  Eigen::MatrixXd cRest = Eigen::MatrixXd::Zero(nRest, k);
  Eigen::VectorXd dRest = Eigen::VectorXd::Zero(nRest);  // phi_m^T B phi_m
  for (Eigen::Index r = 0; r < n; r += scratch.rows) {
    const Eigen::Index len = std::min(scratch.rows, n - r);
    auto bPhiA = scratch.a.topLeftCorner(len, k);
    bPhiA.noalias() = b.segment(r, len).asDiagonal() * phiA.middleRows(r, len);
    auto gathered = scratch.b.topLeftCorner(len, nRest);
    for (Eigen::Index i = 0; i < nRest; ++i) gathered.col(i) = phi.col(rest[static_cast<std::size_t>(i)]).segment(r, len);
    cRest.noalias() += gathered.transpose() * bPhiA;
    dRest.noalias() += gathered.cwiseAbs2().transpose() * b.segment(r, len);
  }
  c.resize(m, k);
  d.resize(m);
  for (Eigen::Index i = 0; i < nRest; ++i) c.row(rest[static_cast<std::size_t>(i)]) = cRest.row(i), d(rest[static_cast<std::size_t>(i)]) = dRest(i);
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto j = static_cast<Eigen::Index>(active[static_cast<std::size_t>(i)]);
    c.row(j) = g.row(i), d(j) = g(i, i);
  }
  sAll = d - (c * sigma).cwiseProduct(c).rowwise().sum();
  qAll = phi.transpose() * (t - y);
}

}  // namespace

std::string sparseBayesStopName(SparseBayesStop s) {
  switch (s) {
    case SparseBayesStop::Converged: return "converged";
    case SparseBayesStop::MaxIterations: return "iteration limit";
    case SparseBayesStop::Failed: return "failed";
  }
  return "?";
}

void SparseBayesFit::print(std::ostream& os) const {
  os << "SparseBayesFit(" << sparseBayesStopName(stop) << " after " << iterations << " iterations, " << restarts
     << " restart(s), " << additions << " additions, " << deletions << " deletions, " << reestimates
     << " re-estimates, " << active.size() << " of " << weights.size() << " features:";
  for (std::size_t m : active) os << " w" << m << "=" << weights(static_cast<Eigen::Index>(m));
  os << ")";
}

SparseBayesLogistic::SparseBayesLogistic(Params p) : params_(p) {
  LOCI_REQUIRE(params_.maxIterations > 0 && params_.newtonIterations > 0 && params_.tolerance > 0 &&
                   params_.initialAlpha > 0 && params_.rowBlock > 0,
               "SparseBayesLogisticParams: iterations, tolerance, initial alpha and row block must be positive");
}

Eigen::VectorXd SparseBayesLogistic::predict(const Eigen::MatrixXd& phi, const Eigen::VectorXd& weights) {
  LOCI_REQUIRE(phi.cols() == weights.size(), "SparseBayesLogistic::predict: one weight per column");
  return sigmoid(phi * weights);
}

SparseBayesFit SparseBayesLogistic::fit(const Eigen::MatrixXd& phi, const Eigen::VectorXd& t) const {
  LOCI_REQUIRE(phi.rows() == t.size() && phi.rows() > 0 && phi.cols() > 0,
               "SparseBayesLogistic::fit: one target per row of a non-empty design");
  LOCI_REQUIRE(phi.allFinite(), "SparseBayesLogistic::fit: the design has a non-finite entry");
  LOCI_REQUIRE((t.array() == 0.0 || t.array() == 1.0).all(), "SparseBayesLogistic::fit: targets must be 0 or 1");
  LOCI_REQUIRE(t.sum() > 0 && t.sum() < static_cast<double>(t.size()), "SparseBayesLogistic::fit: both classes are needed");
  double alpha0 = params_.initialAlpha;
  SparseBayesFit best;
  for (std::size_t r = 0; r <= params_.restarts; ++r, alpha0 /= 10.0) {
    best = attempt(phi, t, alpha0);
    best.restarts = r;
    if (best.stop == SparseBayesStop::Converged) break;
  }
  return best;
}

namespace {

// The one action that raises the marginal likelihood most (Tipping and Faul's gains),
// and the largest |log alpha change| of the re-estimates.
struct Action {
  Eigen::Index feature = -1;  // -1: none gains
  double alpha = 0.0;         // its new precision; infinity deletes
  bool structural = false;    // an addition or a deletion
  double maxLogChange = 0.0;
};

Action bestAction(const Eigen::VectorXd& sAll, const Eigen::VectorXd& qAll, const Eigen::VectorXd& alphaAll,
                  std::size_t activeCount) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Action best;
  double bestGain = 0.0;
  for (Eigen::Index j = 0; j < sAll.size(); ++j) {
    const double S = sAll(j), Q = qAll(j), aj = alphaAll(j);
    const bool in = std::isfinite(aj);
    const double s = in ? aj * S / (aj - S) : S, q = in ? aj * Q / (aj - S) : Q;
    const double theta = q * q - s;
    double gain = 0.0, newAlpha = kInf;
    if (theta > 0 && !in) {
      newAlpha = s * s / theta;
      gain = 0.5 * ((Q * Q - S) / S + std::log(S / (Q * Q)));
    } else if (theta > 0) {
      newAlpha = s * s / theta;
      const double delta = 1.0 / newAlpha - 1.0 / aj;
      gain = 0.5 * (Q * Q / (S + 1.0 / delta) - std::log1p(S * delta));
      best.maxLogChange = std::max(best.maxLogChange, std::abs(std::log(newAlpha / aj)));
    } else if (in && activeCount > 1) {
      gain = 0.5 * (Q * Q / (S - aj) - std::log1p(-S / aj));
    } else {
      continue;
    }
    if (std::isfinite(gain) && gain > bestGain) {
      bestGain = gain;
      best.feature = j, best.alpha = newAlpha, best.structural = !(in && std::isfinite(newAlpha));
    }
  }
  return best;
}

Eigen::VectorXd activePrecisions(const Eigen::VectorXd& alphaAll, const std::vector<std::size_t>& active) {
  Eigen::VectorXd alpha(static_cast<Eigen::Index>(active.size()));
  for (std::size_t i = 0; i < active.size(); ++i) alpha(static_cast<Eigen::Index>(i)) = alphaAll(static_cast<Eigen::Index>(active[i]));
  return alpha;
}

}  // namespace

SparseBayesFit SparseBayesLogistic::attempt(const Eigen::MatrixXd& phi, const Eigen::VectorXd& t,
                                            double initialAlpha) const {
  const Eigen::Index m = phi.cols();
  Eigen::VectorXd alphaAll = Eigen::VectorXd::Constant(m, std::numeric_limits<double>::infinity());
  // The first feature: the one most aligned with the targets' deviation from 1/2.
  Eigen::Index first = 0;
  (phi.transpose() * (t.array() - 0.5).matrix()).cwiseAbs().maxCoeff(&first);
  std::vector<std::size_t> active = {static_cast<std::size_t>(first)};
  ActiveColumns phiA(phi);
  phiA.add(first);
  alphaAll(first) = initialAlpha;
  BlockScratch scratch(phi.rows(), m, params_.rowBlock);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(1), y, d, sAll, qAll;
  Eigen::MatrixXd sigma, g, c;
  bool gCurrent = false;
  SparseBayesFit out;
  out.stop = SparseBayesStop::MaxIterations;
  for (out.iterations = 1; out.iterations <= params_.maxIterations; ++out.iterations) {
    if (!laplace(phiA.matrix(), t, activePrecisions(alphaAll, active), params_, scratch, gCurrent, w, sigma, y, g)) {
      out.stop = SparseBayesStop::Failed;
      break;
    }
    statistics(phi, t, active, phiA.matrix(), y, g, sigma, scratch, c, d, sAll, qAll);
    gCurrent = true;  // until a deletion
    const Action act = bestAction(sAll, qAll, alphaAll, active.size());
    if (act.feature < 0 || (!act.structural && act.maxLogChange < params_.tolerance)) {
      out.stop = SparseBayesStop::Converged;
      break;
    }
    const auto k = static_cast<Eigen::Index>(active.size());
    const auto pos = std::find(active.begin(), active.end(), static_cast<std::size_t>(act.feature));
    if (pos == active.end()) {  // add, starting at weight 0
      active.push_back(static_cast<std::size_t>(act.feature));
      phiA.add(act.feature);
      w.conservativeResize(k + 1);
      w(k) = 0.0;
      g.conservativeResize(k + 1, k + 1);
      g.row(k).head(k) = c.row(act.feature);
      g.col(k).head(k) = c.row(act.feature).transpose();
      g(k, k) = d(act.feature);
      ++out.additions;
    } else if (!std::isfinite(act.alpha)) {  // delete
      const auto i = static_cast<Eigen::Index>(pos - active.begin());
      active.erase(pos);
      phiA.remove(i);
      Eigen::VectorXd shrunk(k - 1);
      shrunk << w.head(i), w.tail(k - 1 - i);
      w = shrunk;
      gCurrent = false;
      ++out.deletions;
    } else {
      ++out.reestimates;
    }
    alphaAll(act.feature) = act.alpha;
  }
  out.iterations = std::min(out.iterations, params_.maxIterations);
  out.weights = Eigen::VectorXd::Zero(m);
  out.stddev = Eigen::VectorXd::Zero(m);
  out.alpha = alphaAll;
  out.active = active;
  if (out.stop == SparseBayesStop::Failed) return out;
  // The posterior of the final active set (an action may have followed the last one).
  if (!laplace(phiA.matrix(), t, activePrecisions(alphaAll, active), params_, scratch, gCurrent, w, sigma, y, g)) {
    out.stop = SparseBayesStop::Failed;
    return out;
  }
  for (std::size_t i = 0; i < active.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(active[i]);
    out.weights(j) = w(static_cast<Eigen::Index>(i));
    out.stddev(j) = std::sqrt(sigma(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
  }
  return out;
}

}  // namespace loci
