#include "learn/standard_errors.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"

namespace loci::learn {

Eigen::MatrixXd numericalHessian(const std::function<std::vector<double>(const std::vector<double>&)>& gradient,
                                 const std::vector<double>& u, const std::vector<std::size_t>& coords, double step) {
  const auto n = static_cast<Eigen::Index>(coords.size());
  Eigen::MatrixXd h(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t c = coords[static_cast<std::size_t>(k)];
    const double hk = step * std::max(1.0, std::abs(u[c]));
    std::vector<double> up = u, down = u;
    up[c] += hk;
    down[c] -= hk;
    const std::vector<double> gu = gradient(up), gd = gradient(down);
    for (Eigen::Index j = 0; j < n; ++j) {
      const std::size_t cj = coords[static_cast<std::size_t>(j)];
      h(j, k) = (gu[cj] - gd[cj]) / (2.0 * hk);
    }
  }
  return 0.5 * (h + h.transpose());
}

std::vector<std::optional<double>> standardErrors(const Eigen::MatrixXd& information, const Eigen::MatrixXd* meat,
                                                  const Eigen::MatrixXd& jacobian, double rcond) {
  LOCI_REQUIRE(information.rows() == information.cols() && jacobian.cols() == information.rows(),
               "standard errors: information and Jacobian shapes differ");
  const auto nv = static_cast<std::size_t>(jacobian.rows());
  std::vector<std::optional<double>> out(nv);
  if (information.rows() == 0) return out;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(information);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const Eigen::MatrixXd& vec = eig.eigenvectors();
  const double largest = lambda.cwiseAbs().maxCoeff();
  const double cut = rcond * std::max(largest, 1e-300);
  std::vector<bool> unknown(nv, false);
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(lambda.size());
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    if (lambda(k) > cut) {
      inv(k) = 1.0 / lambda(k);
      continue;
    }
    // A null or negative direction: the values it moves are not identified.
    const Eigen::VectorXd moved = jacobian * vec.col(k);
    for (std::size_t v = 0; v < nv; ++v)
      if (std::abs(moved(static_cast<Eigen::Index>(v))) > 1e-6 * std::max(1.0, jacobian.row(static_cast<Eigen::Index>(v)).norm()))
        unknown[v] = true;
  }
  const Eigen::MatrixXd pinv = vec * inv.asDiagonal() * vec.transpose();
  const Eigen::MatrixXd cov = meat ? Eigen::MatrixXd(pinv * *meat * pinv) : pinv;
  const Eigen::MatrixXd cv = jacobian * cov * jacobian.transpose();
  for (std::size_t v = 0; v < nv; ++v) {
    const double var = cv(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(v));
    if (!unknown[v] && std::isfinite(var) && var >= 0.0) out[v] = std::sqrt(var);
  }
  return out;
}

}  // namespace loci::learn
