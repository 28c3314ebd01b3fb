// Sparse Bayesian logistic regression (Tipping's relevance vector classifier), fitted
// with the fast marginal-likelihood algorithm of Tipping and Faul (2003) and the Laplace
// approximation, as the reference learns its relation models (Sec. III-D, eq. 6).
//
// Model: P(t_n = 1 | w) = sigma(phi_n^T w), prior w_m ~ N(0, 1 / alpha_m); features
// with alpha_m = infinity are out of the model (weight 0), so the fit selects features.
// Each iteration, for the current active set:
//   Laplace:  w_MP = argmax sum_n log P(t_n | w) - w^T A w / 2   (Newton, A = diag(alpha),
//             warm-started, halving steps that would lower it; stopped by the gradient or
//             the Newton decrement, or when no step keeps the objective, i.e. at rounding),
//             Sigma = (Phi_a^T B Phi_a + A)^-1,  B = diag(y_n (1 - y_n)),  y = sigma(Phi_a w_MP)
//   for every feature m (C = Phi^T B Phi_a):
//             S_m = phi_m^T B phi_m - C_m Sigma C_m^T,   Q_m = phi_m^T (t - y)
//             s_m, q_m = S_m, Q_m (inactive) or alpha S / (alpha - S), alpha Q / (alpha - S)
//             theta_m = q_m^2 - s_m
//   then the one action that raises the marginal likelihood most: add m (inactive,
//   theta > 0, alpha = s^2 / theta), re-estimate alpha_m = s^2 / theta (active,
//   theta > 0), or delete m (active, theta <= 0). It has converged when no addition or
//   deletion gains and every re-estimate changes log alpha by less than `tolerance`.
// A run that fails (a Newton step that is not finite, a Hessian that is not positive
// definite) or does not converge in maxIterations is restarted from a prior ten times
// broader, up to `restarts` times; the result says why it stopped.
// Cost per step, N rows and k active of M features: C_m for the M - k inactive features
// is N (M - k) k (for the active ones it is the Hessian, already at hand: H - A), each
// Newton iteration N k^2 / 2. The N-row products run over blocks of `rowBlock` rows, so
// a step allocates nothing of size N: the work memory is N x M once (the active columns),
// plus a block.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace loci {

struct SparseBayesLogisticParams {
  std::size_t maxIterations = 1000;  // add / delete / re-estimate steps
  std::size_t newtonIterations = 50;
  // Newton stops when the gradient's largest entry is below this, or the Newton
  // decrement (the log posterior a full step would gain) is.
  double newtonTolerance = 1e-8;
  double tolerance = 1e-3;           // on |log alpha change| at convergence
  double initialAlpha = 1.0;         // prior precision of the first feature
  std::size_t restarts = 3;
  // Rows per block of the N-row products: bounds their work memory. It changes only the
  // order of the sums (the results agree to rounding).
  std::size_t rowBlock = 4096;
};

enum class SparseBayesStop { Converged, MaxIterations, Failed };
std::string sparseBayesStopName(SparseBayesStop s);

struct SparseBayesFit {
  Eigen::VectorXd weights;  // one per column of Phi; 0 for features out of the model
  Eigen::VectorXd stddev;   // posterior standard deviation (Laplace); 0 when out
  Eigen::VectorXd alpha;    // prior precision alpha_m; infinity when out
  std::vector<std::size_t> active;  // the columns in the model, in the order they came in
  std::size_t iterations = 0, restarts = 0;
  std::size_t additions = 0, deletions = 0, reestimates = 0;  // the actions of the last run
  SparseBayesStop stop = SparseBayesStop::Failed;

  void print(std::ostream& os) const;
};

class SparseBayesLogistic {
 public:
  using Params = SparseBayesLogisticParams;

  explicit SparseBayesLogistic(Params p = {});

  // Phi: N x M design (a column of ones for the constant term, if wanted); t: N targets
  // in {0, 1}. Throws InvalidArgument for mismatched sizes, non-finite entries, targets
  // other than 0 and 1, or a single class.
  SparseBayesFit fit(const Eigen::MatrixXd& phi, const Eigen::VectorXd& t) const;

  // sigma(Phi w) per row.
  static Eigen::VectorXd predict(const Eigen::MatrixXd& phi, const Eigen::VectorXd& weights);

 private:
  SparseBayesFit attempt(const Eigen::MatrixXd& phi, const Eigen::VectorXd& t, double initialAlpha) const;
  Params params_;
};

}  // namespace loci
