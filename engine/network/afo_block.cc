// The adaptive-frequency oscillator pool of Ronsse et al. (2011), after Righetti et al.
// (2006): the usual exoskeleton phase estimator, learning the frequency, phase and a Fourier
// model of a periodic teaching signal theta(t):
//   F = theta - (alpha_0 + sum_i alpha_i sin(phi_i)),  n = max(sum_i |alpha_i|, alpha_min)
//   dphi_i/dt = i omega + nu_phi F / n cos(phi_i),  domega/dt = nu_omega F / n cos(phi_1)
//   dalpha_0/dt = eta F,  dalpha_i/dt = eta F sin(phi_i)           (i = 1..M harmonics)
#include <algorithm>
#include <cmath>

#include "engine/network/kinds.h"
#include "engine/network/params.h"

namespace sp::network {
namespace {

class AfoBlock : public Block {
 public:
  AfoBlock(const spec::Oscillator& osc, engine::BuildContext& ctx) {
    ParamReader r(osc, ctx);
    r.reject_unknown({"signal", "omega", "nu_phi", "nu_omega", "eta", "harmonics", "initial",
                      "amplitude", "alpha_min"});
    signal_ = r.signal("signal");
    if (signal_.empty()) ctx.error(osc.span, "oscillator '" + osc.name + "' (afo) needs 'signal', the teaching signal");
    if (!osc.inputs.empty())
      ctx.error(osc.inputs[0].span, "oscillator '" + osc.name + "' (afo) has no phase inputs; use 'signal'");
    omega0_ = r.number("omega", 2 * M_PI);
    nu_phi_ = r.number("nu_phi", 10.0);
    nu_omega_ = r.number("nu_omega", 10.0);
    eta_ = r.number("eta", 2.0);
    double m = r.number("harmonics", 1);
    if (m < 1 || m > 32 || m != std::floor(m)) r.error("harmonics", "'harmonics' must be an integer in [1, 32]");
    m_ = std::clamp(int(m), 1, 32);
    initial_ = r.number("initial", 0.0);
    amplitude_ = r.number("amplitude", 1.0);
    alpha_min_ = r.number("alpha_min", 1e-3);
    if (alpha_min_ <= 0) r.error("alpha_min", "'alpha_min' must be > 0");
    size = 2 * m_ + 2;
    state_signals.push_back({osc.name + ".phase", 0, 1});
    state_signals.push_back({osc.name + ".omega", m_, 1});
  }

  void connect(Linker& link) override {
    source_ = link.scalar(signal_, span);
    phase_out_ = declare(link, *this, "phase", 1, true);
    omega_out_ = declare(link, *this, "omega", 1, false);
    estimate_out_ = declare(link, *this, "estimate", 1, false);
  }
  void initial(double* y) const override {
    for (int i = 0; i < m_; ++i) y[offset + i] = (i + 1) * initial_;
    y[offset + m_] = omega0_;
    for (int i = 0; i <= m_; ++i) y[offset + m_ + 1 + i] = 0.0;
    y[offset + m_ + 2] = amplitude_;
  }
  int rhs(const RhsEnv& e, double* ydot, std::string*) const override {
    const double* phi = e.y + offset;
    const double omega = e.y[offset + m_];
    const double* alpha = e.y + offset + m_ + 1;
    double estimate = alpha[0], norm = 0.0;
    for (int i = 1; i <= m_; ++i) {
      estimate += alpha[i] * std::sin(phi[i - 1]);
      norm += std::abs(alpha[i]);
    }
    const double F = source_.value(e) - estimate;
    const double g = F / std::max(norm, alpha_min_);
    double* d = ydot + offset;
    for (int i = 0; i < m_; ++i) d[i] = (i + 1) * omega + nu_phi_ * g * std::cos(phi[i]);
    d[m_] = nu_omega_ * g * std::cos(phi[0]);
    d[m_ + 1] = eta_ * F;
    for (int i = 1; i <= m_; ++i) d[m_ + 1 + i] = eta_ * F * std::sin(phi[i - 1]);
    return 0;
  }
  void publish(const RhsEnv& e, double* signals, double*) const override {
    const double* alpha = e.y + offset + m_ + 1;
    double estimate = alpha[0];
    for (int i = 1; i <= m_; ++i) estimate += alpha[i] * std::sin(e.y[offset + i - 1]);
    put(signals, phase_out_, e.y[offset]);
    put(signals, omega_out_, e.y[offset + m_]);
    put(signals, estimate_out_, estimate);
  }

 private:
  std::string signal_;
  Source source_;
  int m_ = 1;
  double omega0_, nu_phi_, nu_omega_, eta_, initial_, amplitude_, alpha_min_;
  engine::SignalSlot phase_out_, omega_out_, estimate_out_;
};

}  // namespace

std::unique_ptr<Block> make_afo_block(const spec::Oscillator& osc, engine::BuildContext& ctx) {
  return std::make_unique<AfoBlock>(osc, ctx);
}

}  // namespace sp::network
