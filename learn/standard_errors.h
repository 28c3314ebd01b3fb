// Standard errors of learned values from the curvature of the maximised objective.
//   information  F = -H over the free coordinates u, H by central differences of the
//                analytic gradient: H_jk = (g_j(u + h_k e_k) - g_j(u - h_k e_k)) / (2 h_k),
//                h_k = step * max(1, |u_k|), then symmetrised;
//   covariance   Cov(u) = F^+ (maximum likelihood: the inverse observed Fisher
//                information), or F^+ K F^+ with K = sum_r g_r g_r^T over the records'
//                gradients (pseudo-likelihood: the sandwich, Godambe, estimator);
//   values       Cov(v) = J Cov(u) J^T, J = dv/du (delta method).
// F^+ is the pseudo-inverse over the eigenvalues above rcond * the largest. A value
// that moves along a null direction (|J e| above tol for a null eigenvector e, e.g. the
// scale of potentials without a fixed one, or a cpt row no record reaches) or along
// one of negative curvature is not identified by the data: its standard error is
// unknown (nullopt). Directions the values do not see (a softmax shift) are harmless.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace loci::learn {

// H over the coordinates `coords` of u (the others held), from `gradient` (the full
// gradient over u at a point).
Eigen::MatrixXd numericalHessian(const std::function<std::vector<double>(const std::vector<double>&)>& gradient,
                                 const std::vector<double>& u, const std::vector<std::size_t>& coords, double step);

// Per value (rows of J): the standard error, or nullopt when not identified. `meat`
// null: Cov(u) = F^+; else F^+ meat F^+.
std::vector<std::optional<double>> standardErrors(const Eigen::MatrixXd& information, const Eigen::MatrixXd* meat,
                                                  const Eigen::MatrixXd& jacobian, double rcond = 1e-9);

}  // namespace loci::learn
