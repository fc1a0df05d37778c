// The phase oscillator of Eq. 6 with any number of inputs.
#include "engine/network/coupling.h"
#include "engine/network/kinds.h"
#include "engine/network/params.h"

namespace sp::network {
namespace {

class PhaseBlock : public Block {
 public:
  PhaseBlock(const spec::Oscillator& osc, engine::BuildContext& ctx) : inputs_(osc.inputs) {
    ParamReader r(osc, ctx);
    r.reject_unknown({"omega", "initial"});
    omega_expr_ = r.expr("omega", 0.0);
    initial_ = r.number("initial", 0.0);
    size = 1;
    state_signals.push_back({osc.name + ".phase", 0, 1});
  }

  void connect(Linker& link) override {
    omega_ = link.param(omega_expr_, "omega");
    coupling_.connect(inputs_, link);
    phase_out_ = declare(link, *this, "phase", 1, true);
    omega_out_ = declare(link, *this, "omega", 1, false);
  }
  void initial(double* y) const override { y[offset] = initial_; }
  int rhs(const RhsEnv& e, double* ydot, std::string*) const override {
    ydot[offset] = frequency(e);
    return 0;
  }
  bool has_jacobian() const override { return true; }
  void jacobian(const RhsEnv& e, const JacobianSink& J) const override {
    coupling_.jacobian(e, e.y[offset], offset, offset, 1.0, J);
  }
  void publish(const RhsEnv& e, double* signals, double*) const override {
    put(signals, phase_out_, e.y[offset]);
    put(signals, omega_out_, frequency(e));
  }

 private:
  double frequency(const RhsEnv& e) const { return omega_.value(e) + coupling_.sum(e, e.y[offset]); }
  std::vector<spec::OscInput> inputs_;
  spec::Expr omega_expr_;
  double initial_ = 0.0;
  Param omega_;
  PhaseCoupling coupling_;
  engine::SignalSlot phase_out_, omega_out_;
};

}  // namespace

std::unique_ptr<Block> make_phase_block(const spec::Oscillator& osc, engine::BuildContext& ctx) {
  return std::make_unique<PhaseBlock>(osc, ctx);
}

}  // namespace sp::network
