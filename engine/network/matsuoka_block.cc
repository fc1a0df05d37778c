// Matsuoka's two-neuron oscillator (Matsuoka 1985), mutual inhibition with adaptation:
//   tau du1/dt = -u1 - beta v1 - w y2 + s + g x,   tau' dv1/dt = -v1 + y1
//   tau du2/dt = -u2 - beta v2 - w y1 + s - g x,   tau' dv2/dt = -v2 + y2,   y = max(u, 0)
// Output: y1 - y2. The optional input x is any scalar signal with gain g.
#include <algorithm>

#include "engine/network/kinds.h"
#include "engine/network/params.h"

namespace sp::network {
namespace {

class MatsuokaBlock : public Block {
 public:
  MatsuokaBlock(const spec::Oscillator& osc, engine::BuildContext& ctx) {
    ParamReader r(osc, ctx);
    r.reject_unknown({"tau", "tau_prime", "beta", "w", "tonic", "signal", "gain"});
    tau_ = r.number("tau", 0.05);
    tau_prime_ = r.number("tau_prime", 0.6);
    beta_ = r.number("beta", 2.5);
    w_ = r.number("w", 2.5);
    tonic_expr_ = r.expr("tonic", 1.0);
    signal_ = r.signal("signal");
    gain_expr_ = r.expr("gain", signal_.empty() ? 0.0 : 1.0);
    if (tau_ <= 0) r.error("tau", "'tau' must be > 0");
    if (tau_prime_ <= 0) r.error("tau_prime", "'tau_prime' must be > 0");
    if (!osc.inputs.empty())
      ctx.error(osc.inputs[0].span, "oscillator '" + osc.name + "' (matsuoka) takes 'signal' and 'gain', not phase inputs");
    size = 4;
  }

  void connect(Linker& link) override {
    if (!signal_.empty()) source_ = link.scalar(signal_, span), has_input_ = true;
    tonic_ = link.param(tonic_expr_, "tonic");
    gain_ = link.param(gain_expr_, "gain");
    out_ = declare(link, *this, "output", 1, false);
    y1_out_ = declare(link, *this, "y1", 1, false);
    y2_out_ = declare(link, *this, "y2", 1, false);
  }
  void initial(double* y) const override {
    y[offset] = 0.1;  // breaks the symmetry so that the oscillation starts
    y[offset + 1] = y[offset + 2] = y[offset + 3] = 0.0;
  }
  int rhs(const RhsEnv& e, double* ydot, std::string*) const override {
    const double u1 = e.y[offset], v1 = e.y[offset + 1], u2 = e.y[offset + 2], v2 = e.y[offset + 3];
    const double y1 = std::max(u1, 0.0), y2 = std::max(u2, 0.0);
    const double s = tonic_.value(e), x = has_input_ ? gain_.value(e) * source_.value(e) : 0.0;
    ydot[offset] = (-u1 - beta_ * v1 - w_ * y2 + s + x) / tau_;
    ydot[offset + 1] = (-v1 + y1) / tau_prime_;
    ydot[offset + 2] = (-u2 - beta_ * v2 - w_ * y1 + s - x) / tau_;
    ydot[offset + 3] = (-v2 + y2) / tau_prime_;
    return 0;
  }
  bool stiff() const override { return true; }
  void publish(const RhsEnv& e, double* signals, double*) const override {
    const double y1 = std::max(e.y[offset], 0.0), y2 = std::max(e.y[offset + 2], 0.0);
    put(signals, out_, y1 - y2);
    put(signals, y1_out_, y1);
    put(signals, y2_out_, y2);
  }

 private:
  double tau_, tau_prime_, beta_, w_;
  spec::Expr tonic_expr_, gain_expr_;
  std::string signal_;
  Source source_;
  bool has_input_ = false;
  Param tonic_, gain_;
  engine::SignalSlot out_, y1_out_, y2_out_;
};

}  // namespace

std::unique_ptr<Block> make_matsuoka_block(const spec::Oscillator& osc, engine::BuildContext& ctx) {
  return std::make_unique<MatsuokaBlock>(osc, ctx);
}

}  // namespace sp::network
