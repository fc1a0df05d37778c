// Built-in schemas of the network area: the oscillator kinds (engine/network/*_block.cc).
// Owned by that area; see dsl/spec/schema.h and docs/network.md for every parameter.
#include "dsl/spec/schema.h"

namespace sp::spec {
namespace {

using K = Value::Kind;

ParamSchema num(std::string name, Dim dim, std::optional<double> fallback, std::string doc,
                bool time_varying = false, std::optional<double> min = std::nullopt,
                std::optional<double> max = std::nullopt) {
  ParamSchema p;
  p.name = std::move(name);
  p.kind = K::Expr;
  p.dim = dim;
  if (fallback) {
    Value v;
    v.kind = K::Expr;
    v.expr = Expr::constant(*fallback);
    v.dim = dim;
    p.fallback = v;
  }
  p.required = !fallback && name != "amplitude";
  p.allow_time_varying = time_varying;
  p.min = min;
  p.max = max;
  p.doc = std::move(doc);
  return p;
}

ParamSchema of_kind(std::string name, K kind, bool required, Dim dim, std::string doc) {
  return make_param(std::move(name), kind, dim, required, std::move(doc));
}

NodeSchema oscillator(std::string kind, std::string doc, std::vector<ParamSchema> params,
                      std::vector<std::string> outputs) {
  NodeSchema s;
  s.kind = std::move(kind);
  s.oscillator = true;
  s.doc = std::move(doc);
  s.params = std::move(params);
  for (auto& o : outputs) s.outputs.push_back({o, 1, ""});
  return s;
}

constexpr Dim kPerSecondSquared{0, 0, -2};

}  // namespace

void register_network_schemas(SchemaRegistry& reg) {
  reg.add(oscillator(
      "phase", "phase oscillator, Eq. 6: dphi/dt = omega + sum_i K_i sin(phi_i - phi - psi_i)",
      {num("omega", dims::frequency, std::nullopt, "natural frequency [rad/s]", true),
       num("initial", dims::none, 0.0, "initial phase [rad]")},
      {"phase", "omega"}));
  auto hopf_amp = num("amplitude", dims::none, std::nullopt, "initial amplitude (default sqrt(mu))", false, 0.0);
  hopf_amp.required = false;
  reg.add(oscillator(
      "hopf", "Hopf oscillator in polar form: dr/dt = gamma (mu - r^2) r, dphi/dt = omega + coupling",
      {num("omega", dims::frequency, std::nullopt, "natural frequency [rad/s]", true),
       num("mu", dims::none, 1.0, "squared limit-cycle amplitude", false, 0.0),
       num("gamma", dims::frequency, 1.0, "amplitude convergence rate [1/s]", false, 0.0),
       num("initial", dims::none, 0.0, "initial phase [rad]"), hopf_amp},
      {"phase", "omega", "amplitude", "x", "y"}));
  reg.add(oscillator(
      "afo", "adaptive-frequency oscillator pool (Righetti et al. 2006; Ronsse et al. 2011)",
      {of_kind("signal", K::Signal, true, dims::none, "teaching signal theta(t)"),
       num("omega", dims::frequency, 6.283185307179586, "initial frequency [rad/s]"),
       num("nu_phi", dims::frequency, 10.0, "phase coupling [1/s]", false, 0.0),
       num("nu_omega", kPerSecondSquared, 10.0, "frequency learning rate [1/s^2]", false, 0.0),
       num("eta", dims::frequency, 2.0, "amplitude learning rate [1/s]", false, 0.0),
       num("harmonics", dims::none, 1.0, "number of harmonics M", false, 1.0, 32.0),
       num("initial", dims::none, 0.0, "initial phase [rad]"),
       num("amplitude", dims::none, 1.0, "initial first-harmonic amplitude"),
       num("alpha_min", dims::none, 1e-3, "floor of the amplitude normalisation", false, 1e-12)},
      {"phase", "omega", "estimate"}));
  reg.add(oscillator(
      "matsuoka", "Matsuoka two-neuron oscillator (Matsuoka 1985); output y1 - y2",
      {num("tau", dims::time, 0.05, "membrane time constant [s]", false, 1e-6),
       num("tau_prime", dims::time, 0.6, "adaptation time constant [s]", false, 1e-6),
       num("beta", dims::none, 2.5, "adaptation gain", false, 0.0),
       num("w", dims::none, 2.5, "mutual inhibition", false, 0.0),
       num("tonic", dims::none, 1.0, "tonic input s", true),
       of_kind("signal", K::Signal, false, dims::none, "optional external input x"),
       num("gain", dims::none, 1.0, "gain of the external input", true)},
      {"output", "y1", "y2"}));
  reg.add(oscillator(
      "kuramoto", "Kuramoto network: dphi_i/dt = omega_i + sum_j K_ij sin(phi_j - phi_i)",
      {of_kind("omega", K::Vector, true, dims::frequency, "natural frequencies [rad/s], size N"),
       of_kind("K", K::Matrix, true, dims::frequency, "gain matrix [1/s], N x N"),
       of_kind("initial", K::Vector, false, dims::none, "initial phases [rad], size N (default 0)")},
      {"phase", "r", "psi"}));
}

}  // namespace sp::spec
