#include "geometry/chebyshev_center.h"

#include <algorithm>
#include <limits>

#include <nlopt.h>

namespace loci {
namespace {

double objective(unsigned /*n*/, const double* z, double* grad, void* /*data*/) {
  if (grad != nullptr) {
    grad[0] = grad[1] = grad[2] = 0.0;
    grad[3] = -1.0;
  }
  return -z[3];
}

// result[i] = n_i . x + r - b_i <= 0
void constraints(unsigned m, double* result, unsigned /*n*/, const double* z, double* grad, void* data) {
  const auto& planes = *static_cast<const std::vector<Plane>*>(data);
  for (unsigned i = 0; i < m; ++i) {
    const Plane& h = planes[i];
    result[i] = h.normal.x() * z[0] + h.normal.y() * z[1] + h.normal.z() * z[2] + z[3] - h.offset;
    if (grad != nullptr) {
      grad[4 * i + 0] = h.normal.x();
      grad[4 * i + 1] = h.normal.y();
      grad[4 * i + 2] = h.normal.z();
      grad[4 * i + 3] = 1.0;
    }
  }
}

Eigen::Vector3d solve(nlopt_algorithm algorithm, const std::vector<Plane>& planes, const Eigen::Vector3d& lower,
                      const Eigen::Vector3d& upper, const Eigen::Vector3d& start, const ChebyshevParams& params) {
  nlopt_opt opt = nlopt_create(algorithm, 4);
  if (opt == nullptr) return start;
  const double span = (upper - lower).maxCoeff();
  const double r0 = insideRadius(planes, start);
  double lb[4] = {lower.x(), lower.y(), lower.z(), std::min(r0, 0.0) - span};
  double ub[4] = {upper.x(), upper.y(), upper.z(), span};
  nlopt_set_lower_bounds(opt, lb);
  nlopt_set_upper_bounds(opt, ub);
  nlopt_set_min_objective(opt, objective, nullptr);
  std::vector<double> tol(planes.size(), 1e-12);
  nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(planes.size()), constraints,
                                   const_cast<std::vector<Plane>*>(&planes), tol.data());
  nlopt_set_xtol_rel(opt, params.relativeTolerance);
  nlopt_set_maxeval(opt, params.maxEvaluations);
  if (algorithm == NLOPT_LN_COBYLA) {
    double step[4] = {0.25 * span, 0.25 * span, 0.25 * span, 0.25 * span};
    nlopt_set_initial_step(opt, step);
  }
  double z[4] = {start.x(), start.y(), start.z(), r0};
  double f = 0.0;
  const nlopt_result res = nlopt_optimize(opt, z, &f);
  nlopt_destroy(opt);
  if (res < 0) return start;
  return Eigen::Vector3d(z[0], z[1], z[2]);
}

}  // namespace

double insideRadius(const std::vector<Plane>& planes, const Eigen::Vector3d& x) {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& h : planes) r = std::min(r, h.offset - h.normal.dot(x));
  return r;
}

ChebyshevBall chebyshevCenter(const std::vector<Plane>& planes, const Eigen::Vector3d& lower,
                              const Eigen::Vector3d& upper, const ChebyshevParams& params) {
  ChebyshevBall best;
  if (planes.empty() || !(lower.array() <= upper.array()).all()) {
    best.radius = -std::numeric_limits<double>::infinity();
    return best;
  }
  best.center = 0.5 * (lower + upper);
  best.radius = insideRadius(planes, best.center);
  for (nlopt_algorithm a : {NLOPT_LD_SLSQP, NLOPT_LN_COBYLA}) {
    const Eigen::Vector3d c = solve(a, planes, lower, upper, best.center, params);
    const double r = insideRadius(planes, c);
    if (r > best.radius) {
      best.center = c;
      best.radius = r;
    }
    // SLSQP normally reaches the optimum; COBYLA only runs when it found no interior.
    if (best.radius > 0.0) break;
  }
  return best;
}

}  // namespace loci
