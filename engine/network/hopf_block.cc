// The Hopf oscillator in polar form (amplitude and phase): dr/dt = gamma (mu - r^2) r,
// dphi/dt = omega + sum_i K_i sin(phi_i - phi - psi_i). The limit cycle has radius sqrt(mu).
#include <cmath>

#include "engine/network/coupling.h"
#include "engine/network/kinds.h"
#include "engine/network/params.h"

namespace sp::network {
namespace {

class HopfBlock : public Block {
 public:
  HopfBlock(const spec::Oscillator& osc, engine::BuildContext& ctx) : inputs_(osc.inputs) {
    ParamReader r(osc, ctx);
    r.reject_unknown({"omega", "mu", "gamma", "initial", "amplitude"});
    omega_expr_ = r.expr("omega", 0.0);
    mu_ = r.number("mu", 1.0);
    gamma_ = r.number("gamma", 1.0);
    initial_ = r.number("initial", 0.0);
    r0_ = r.number("amplitude", std::sqrt(std::max(mu_, 0.0)));
    if (mu_ < 0) r.error("mu", "mu (the squared amplitude) must be >= 0");
    if (r0_ < 0) r.error("amplitude", "the initial amplitude must be >= 0");
    size = 2;
    state_signals.push_back({osc.name + ".amplitude", 0, 1});
    state_signals.push_back({osc.name + ".phase", 1, 1});
  }

  void connect(Linker& link) override {
    omega_ = link.param(omega_expr_, "omega");
    coupling_.connect(inputs_, link);
    phase_out_ = declare(link, *this, "phase", 1, true);
    amp_out_ = declare(link, *this, "amplitude", 1, false);
    x_out_ = declare(link, *this, "x", 1, false);
    y_out_ = declare(link, *this, "y", 1, false);
    omega_out_ = declare(link, *this, "omega", 1, false);
  }
  void initial(double* y) const override {
    y[offset] = r0_;
    y[offset + 1] = initial_;
  }
  int rhs(const RhsEnv& e, double* ydot, std::string*) const override {
    double r = e.y[offset], phi = e.y[offset + 1];
    ydot[offset] = gamma_ * (mu_ - r * r) * r;
    ydot[offset + 1] = omega_.value(e) + coupling_.sum(e, phi);
    return 0;
  }
  bool has_jacobian() const override { return true; }
  void jacobian(const RhsEnv& e, const JacobianSink& J) const override {
    double r = e.y[offset];
    J.add(offset, offset, gamma_ * (mu_ - 3 * r * r));
    coupling_.jacobian(e, e.y[offset + 1], offset + 1, offset + 1, 1.0, J);
  }
  void publish(const RhsEnv& e, double* signals, double*) const override {
    double r = e.y[offset], phi = e.y[offset + 1];
    put(signals, phase_out_, phi);
    put(signals, amp_out_, r);
    put(signals, x_out_, r * std::cos(phi));
    put(signals, y_out_, r * std::sin(phi));
    put(signals, omega_out_, omega_.value(e) + coupling_.sum(e, phi));
  }

 private:
  std::vector<spec::OscInput> inputs_;
  spec::Expr omega_expr_;
  double mu_ = 1, gamma_ = 1, initial_ = 0, r0_ = 1;
  Param omega_;
  PhaseCoupling coupling_;
  engine::SignalSlot phase_out_, amp_out_, x_out_, y_out_, omega_out_;
};

}  // namespace

std::unique_ptr<Block> make_hopf_block(const spec::Oscillator& osc, engine::BuildContext& ctx) {
  return std::make_unique<HopfBlock>(osc, ctx);
}

}  // namespace sp::network
