// A Kuramoto network of N phase oscillators given by a gain matrix K (N x N):
//   dphi_i/dt = omega_i + sum_j K_ij sin(phi_j - phi_i)
//            = omega_i + cos(phi_i) (K s)_i - sin(phi_i) (K c)_i,  s = sin(phi), c = cos(phi),
// so one evaluation costs N sines/cosines and two matrix-vector products. Outputs: the
// phases, the order parameter r and its phase psi (r e^{i psi} = mean_j e^{i phi_j}).
#include <cmath>

#include "engine/network/kinds.h"
#include "engine/network/params.h"

namespace sp::network {
namespace {

class KuramotoBlock : public Block {
 public:
  KuramotoBlock(const spec::Oscillator& osc, engine::BuildContext& ctx) {
    ParamReader r(osc, ctx);
    r.reject_unknown({"omega", "K", "initial"});
    omega_ = r.vector("omega", -1);
    n_ = int(omega_.size());
    if (n_ == 0) ctx.error(osc.span, "oscillator '" + osc.name + "' (kuramoto) needs 'omega', a vector of natural frequencies");
    K_ = r.matrix("K", n_, n_);
    if (K_.empty() && n_ > 0) {
      if (!r.has("K")) ctx.error(osc.span, "oscillator '" + osc.name + "' (kuramoto) needs 'K', an N x N gain matrix");
      K_.assign(size_t(n_) * n_, 0.0);
    }
    initial_ = r.vector("initial", n_);
    if (initial_.empty()) initial_.assign(n_, 0.0);
    if (!osc.inputs.empty())
      ctx.error(osc.inputs[0].span, "oscillator '" + osc.name + "' (kuramoto) is coupled through 'K', not inputs");
    size = n_;
    state_signals.push_back({osc.name + ".phase", 0, n_});
  }

  void connect(Linker& link) override {
    phase_out_ = declare(link, *this, "phase", n_, true);
    r_out_ = declare(link, *this, "r", 1, false);
    psi_out_ = declare(link, *this, "psi", 1, true);
  }
  void initial(double* y) const override { std::copy(initial_.begin(), initial_.end(), y + offset); }
  int rhs(const RhsEnv& e, double* ydot, std::string*) const override {
    thread_local std::vector<double> sc;
    sc.resize(2 * size_t(n_));
    double *s = sc.data(), *c = s + n_;
    const double* phi = e.y + offset;
    for (int j = 0; j < n_; ++j) {
      s[j] = std::sin(phi[j]);
      c[j] = std::cos(phi[j]);
    }
    for (int i = 0; i < n_; ++i) {
      const double* Ki = K_.data() + size_t(i) * n_;
      double ks = 0.0, kc = 0.0;
      for (int j = 0; j < n_; ++j) {
        ks += Ki[j] * s[j];
        kc += Ki[j] * c[j];
      }
      ydot[offset + i] = omega_[i] + c[i] * ks - s[i] * kc;
    }
    return 0;
  }
  bool has_jacobian() const override { return true; }
  void jacobian(const RhsEnv& e, const JacobianSink& J) const override {
    const double* phi = e.y + offset;
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) {
        if (i == j) continue;
        double d = K_[size_t(i) * n_ + j] * std::cos(phi[j] - phi[i]);
        J.add(offset + i, offset + j, d);
        J.add(offset + i, offset + i, -d);
      }
  }
  int unwrap_count() const override { return 1; }
  void publish(const RhsEnv& e, double* signals, double* unwrap) const override {
    const double* phi = e.y + offset;
    double sx = 0.0, sy = 0.0;
    for (int j = 0; j < n_; ++j) {
      sx += std::cos(phi[j]);
      sy += std::sin(phi[j]);
    }
    if (phase_out_.valid()) std::copy(phi, phi + n_, signals + phase_out_.offset);
    put(signals, r_out_, n_ ? std::hypot(sx, sy) / n_ : 0.0);
    double psi = std::atan2(sy, sx);
    double* u = unwrap + unwrap_offset;   // [seen, last unwrapped]
    psi = u[0] != 0.0 ? unwrap_next(u[1], psi) : psi;
    u[0] = 1.0;
    u[1] = psi;
    put(signals, psi_out_, psi);
  }

 private:
  int n_ = 0;
  std::vector<double> omega_, K_, initial_;
  engine::SignalSlot phase_out_, r_out_, psi_out_;
};

}  // namespace

std::unique_ptr<Block> make_kuramoto_block(const spec::Oscillator& osc, engine::BuildContext& ctx) {
  return std::make_unique<KuramotoBlock>(osc, ctx);
}

}  // namespace sp::network
