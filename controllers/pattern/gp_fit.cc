#include "controllers/pattern/gp_fit.h"

#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <random>
#include <vector>

namespace sp::pattern {
namespace {

struct Problem {
  const Eigen::VectorXd* phases;
  const Eigen::MatrixXd* y;
  int evaluations = 0;
};

GpHyper from_log(const std::vector<double>& x) { return {std::exp(x[0]), std::exp(x[1]), std::exp(x[2])}; }

// NLopt minimises: the negative log marginal likelihood. Never throws.
double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  Eigen::Vector3d g;
  double lml = log_marginal_likelihood(*p->phases, *p->y, from_log(x), grad.empty() ? nullptr : &g);
  if (!std::isfinite(lml)) {
    if (!grad.empty()) grad.assign(3, 0.0);
    return 1e300;
  }
  if (!grad.empty())
    for (int i = 0; i < 3; ++i) grad[i] = -g[i];
  return -lml;
}

}  // namespace

GpFitResult fit_hyperparameters(const Eigen::VectorXd& phases, const Eigen::MatrixXd& y,
                                const GpFitOptions& opt) {
  const double v = std::max(y.array().square().mean(), 1e-300);
  const double lv = std::log(v);
  const std::vector<double> lo = {lv + std::log(1e-4), std::log(1e-2), -lv};
  const std::vector<double> hi = {lv + std::log(1e4), std::log(1e4), -lv + std::log(1e8)};
  Problem prob{&phases, &y};
  std::mt19937_64 rng(opt.seed);
  GpFitResult best;
  best.log_ml = -std::numeric_limits<double>::infinity();
  best.hyper = {v, 10.0, 1e4 / v};
  for (int start = 0; start <= opt.restarts; ++start) {
    std::vector<double> x;
    if (start == 0) {
      x = {lv, std::log(10.0), -lv + std::log(1e4)};  // unit variance, length 0.3, 1 % noise
    } else {
      for (int i = 0; i < 3; ++i) {
        // restarts within the middle of the box, away from the bounds
        double a = lo[i] + 0.15 * (hi[i] - lo[i]), b = hi[i] - 0.15 * (hi[i] - lo[i]);
        x.push_back(std::uniform_real_distribution<double>(a, b)(rng));
      }
    }
    nlopt::opt o(nlopt::LD_LBFGS, 3);
    o.set_lower_bounds(lo);
    o.set_upper_bounds(hi);
    o.set_min_objective(objective, &prob);
    o.set_xtol_rel(1e-8);
    o.set_ftol_rel(1e-12);
    o.set_maxeval(opt.max_evaluations);
    double f = 1e300;
    try {
      o.optimize(x, f);
    } catch (const std::exception&) {
      // roundoff-limited or a failed line search: x holds the last accepted point
      std::vector<double> g;
      f = objective(x, g, &prob);
    }
    if (f < 1e300 && -f > best.log_ml) {
      best.log_ml = -f;
      best.hyper = from_log(x);
    }
  }
  best.evaluations = prob.evaluations;
  return best;
}

}  // namespace sp::pattern
