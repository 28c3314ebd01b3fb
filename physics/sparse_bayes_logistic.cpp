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

// The negative Hessian of the log posterior, Phi_a^T B Phi_a + A (B = diag(y (1 - y))),
// as a symmetric rank-N update: half the products of a general one. Only its lower
// triangle is filled, which is all LLT reads.
Eigen::MatrixXd hessian(const Eigen::MatrixXd& phiA, const Eigen::VectorXd& y, const Eigen::VectorXd& alpha) {
  const Eigen::VectorXd rootB = (y.array() * (1.0 - y.array())).sqrt().matrix();
  const Eigen::MatrixXd scaled = rootB.asDiagonal() * phiA;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(phiA.cols(), phiA.cols());
  h.selfadjointView<Eigen::Lower>().rankUpdate(scaled.transpose());
  h.diagonal() += alpha;
  return h;
}

// The Laplace approximation on the active columns: w moved to the posterior mode,
// Sigma its covariance, y the fitted probabilities. False when Newton fails.
bool laplace(const Eigen::MatrixXd& phiA, const Eigen::VectorXd& t, const Eigen::VectorXd& alpha,
             const SparseBayesLogisticParams& p, Eigen::VectorXd& w, Eigen::MatrixXd& sigma, Eigen::VectorXd& y) {
  Eigen::VectorXd a = phiA * w;
  double objective = logPosterior(a, t, w, alpha);
  for (std::size_t it = 0; it < p.newtonIterations; ++it) {
    y = sigmoid(a);
    const Eigen::VectorXd grad = phiA.transpose() * (t - y) - alpha.cwiseProduct(w);
    if (grad.cwiseAbs().maxCoeff() < p.newtonTolerance) break;
    const Eigen::LLT<Eigen::MatrixXd> llt(hessian(phiA, y, alpha));
    if (llt.info() != Eigen::Success) return false;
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
        moved = true;
      }
    }
    // No step that keeps the objective: the mode is found to rounding (on large data
    // the log posterior's rounding exceeds any further gain); more steps would repeat this.
    if (!moved) break;
  }
  y = sigmoid(a);
  const Eigen::LLT<Eigen::MatrixXd> llt(hessian(phiA, y, alpha));
  if (llt.info() != Eigen::Success) return false;
  sigma = llt.solve(Eigen::MatrixXd::Identity(phiA.cols(), phiA.cols()));
  return sigma.allFinite() && w.allFinite();
}

// The active set's columns of phi and its precisions.
void selectActive(const Eigen::MatrixXd& phi, const Eigen::VectorXd& alphaAll, const std::vector<std::size_t>& active,
                  Eigen::MatrixXd& phiA, Eigen::VectorXd& alpha) {
  const auto k = static_cast<Eigen::Index>(active.size());
  phiA.resize(phi.rows(), k);
  alpha.resize(k);
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto j = static_cast<Eigen::Index>(active[static_cast<std::size_t>(i)]);
    phiA.col(i) = phi.col(j);
    alpha(i) = alphaAll(j);
  }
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
     << " restart(s), " << active.size() << " of " << weights.size() << " features:";
  for (std::size_t m : active) os << " w" << m << "=" << weights(static_cast<Eigen::Index>(m));
  os << ")";
}

SparseBayesLogistic::SparseBayesLogistic(Params p) : params_(p) {
  LOCI_REQUIRE(params_.maxIterations > 0 && params_.newtonIterations > 0 && params_.tolerance > 0 &&
                   params_.initialAlpha > 0,
               "SparseBayesLogisticParams: iterations, tolerance and initial alpha must be positive");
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

SparseBayesFit SparseBayesLogistic::attempt(const Eigen::MatrixXd& phi, const Eigen::VectorXd& t,
                                            double initialAlpha) const {
  const Eigen::Index m = phi.cols();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd alphaAll = Eigen::VectorXd::Constant(m, kInf);
  const Eigen::MatrixXd phiSquared = phi.cwiseAbs2();  // phi_m^T B phi_m = (phi^2)_m^T b
  // The first feature: the one most aligned with the targets' deviation from 1/2.
  Eigen::Index first = 0;
  (phi.transpose() * (t.array() - 0.5).matrix()).cwiseAbs().maxCoeff(&first);
  std::vector<std::size_t> active = {static_cast<std::size_t>(first)};
  alphaAll(first) = initialAlpha;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(1);
  SparseBayesFit out;
  out.stop = SparseBayesStop::MaxIterations;
  Eigen::MatrixXd sigma;
  Eigen::VectorXd y;
  for (out.iterations = 1; out.iterations <= params_.maxIterations; ++out.iterations) {
    const auto k = static_cast<Eigen::Index>(active.size());
    Eigen::MatrixXd phiA;
    Eigen::VectorXd alpha;
    selectActive(phi, alphaAll, active, phiA, alpha);
    if (!laplace(phiA, t, alpha, params_, w, sigma, y)) {
      out.stop = SparseBayesStop::Failed;
      break;
    }
    const Eigen::VectorXd b = y.cwiseProduct(Eigen::VectorXd::Ones(y.size()) - y);
    const Eigen::MatrixXd c = phi.transpose() * (b.asDiagonal() * phiA);  // M x k: an N x k temporary, not N x M
    const Eigen::VectorXd sAll = phiSquared.transpose() * b - (c * sigma).cwiseProduct(c).rowwise().sum();
    const Eigen::VectorXd qAll = phi.transpose() * (t - y);
    // The best action over all features, and whether the re-estimates have settled.
    double bestGain = 0.0, bestAlpha = 0.0, maxLogChange = 0.0;
    Eigen::Index bestM = -1;
    bool structural = false;
    for (Eigen::Index j = 0; j < m; ++j) {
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
        maxLogChange = std::max(maxLogChange, std::abs(std::log(newAlpha / aj)));
      } else if (in && active.size() > 1) {
        gain = 0.5 * (Q * Q / (S - aj) - std::log1p(-S / aj));
      } else {
        continue;
      }
      if (std::isfinite(gain) && gain > bestGain) bestGain = gain, bestM = j, bestAlpha = newAlpha, structural = !(in && std::isfinite(newAlpha));
    }
    if (bestM < 0 || (!structural && maxLogChange < params_.tolerance)) {
      out.stop = SparseBayesStop::Converged;
      break;
    }
    const auto pos = std::find(active.begin(), active.end(), static_cast<std::size_t>(bestM));
    if (pos == active.end()) {  // add, starting at weight 0
      active.push_back(static_cast<std::size_t>(bestM));
      w.conservativeResize(k + 1);
      w(k) = 0.0;
    } else if (!std::isfinite(bestAlpha)) {  // delete
      const auto i = static_cast<Eigen::Index>(pos - active.begin());
      active.erase(pos);
      Eigen::VectorXd shrunk(k - 1);
      shrunk << w.head(i), w.tail(k - 1 - i);
      w = shrunk;
    }
    alphaAll(bestM) = bestAlpha;
  }
  out.iterations = std::min(out.iterations, params_.maxIterations);
  out.weights = Eigen::VectorXd::Zero(m);
  out.stddev = Eigen::VectorXd::Zero(m);
  out.active = active;
  if (out.stop == SparseBayesStop::Failed) return out;
  // The posterior of the final active set (an action may have followed the last one).
  const auto k = static_cast<Eigen::Index>(active.size());
  Eigen::MatrixXd phiA;
  Eigen::VectorXd alpha;
  selectActive(phi, alphaAll, active, phiA, alpha);
  if (!laplace(phiA, t, alpha, params_, w, sigma, y)) {
    out.stop = SparseBayesStop::Failed;
    return out;
  }
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto j = static_cast<Eigen::Index>(active[static_cast<std::size_t>(i)]);
    out.weights(j) = w(i);
    out.stddev(j) = std::sqrt(sigma(i, i));
  }
  return out;
}

}  // namespace loci
