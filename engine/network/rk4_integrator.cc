// A hand-written classical RK4 with a fixed step (the co-simulation step unless fixed_step
// is set): the baseline the SUNDIALS methods are measured against.
#include <cmath>
#include <vector>

#include "engine/network/integrator.h"
#include "engine/network/network.h"

namespace sp::network {
namespace {

class Rk4Integrator : public Integrator {
 public:
  Rk4Integrator(const spec::Integrator& c, const OdeProblem& p)
      : sim_(p.sim), n_(p.n), fixed_(c.fixed_step), k_(5 * size_t(p.n)) {}

  void reset(double, const double*) override {}

  int advance(double t, double dt, double* y, std::string* message) override {
    int steps = fixed_ > 0 ? std::max(1, int(std::ceil(dt / fixed_ - 1e-9))) : 1;
    double h = dt / steps;
    for (int s = 0; s < steps; ++s) {
      double ts = t + s * h;
      if (int f = step(ts, h, y)) {
        *message = "rk4: right-hand side failed";
        return f > 0 ? -f : f;
      }
    }
    return 0;
  }

  std::string name() const override { return "rk4"; }
  bool restarts_on_input_jump() const override { return false; }

 private:
  int step(double t, double h, double* y) {
    double *k1 = k_.data(), *k2 = k1 + n_, *k3 = k2 + n_, *k4 = k3 + n_, *tmp = k4 + n_;
    if (int f = sim_->rhs(t, y, k1)) return f;
    for (int i = 0; i < n_; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
    if (int f = sim_->rhs(t + 0.5 * h, tmp, k2)) return f;
    for (int i = 0; i < n_; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
    if (int f = sim_->rhs(t + 0.5 * h, tmp, k3)) return f;
    for (int i = 0; i < n_; ++i) tmp[i] = y[i] + h * k3[i];
    if (int f = sim_->rhs(t + h, tmp, k4)) return f;
    for (int i = 0; i < n_; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    return 0;
  }

  NetworkSim* sim_;
  int n_;
  double fixed_;
  std::vector<double> k_;
};

}  // namespace

std::unique_ptr<Integrator> make_rk4(const spec::Integrator& c, const OdeProblem& p, std::string*) {
  return std::make_unique<Rk4Integrator>(c, p);
}

}  // namespace sp::network
