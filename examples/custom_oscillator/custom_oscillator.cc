// An example oscillator plugin: "plugin_phase", the phase oscillator of Eq. 6 written
// against the plugin ABI, with an analytic Jacobian. Because it is the same equation as
// the built-in `phase` kind, tests can compare the two exactly.
//   dphi/dt = omega + sum_i gain_i sin(input_i - phi - offset_i)
#include <cmath>

#include "engine/plugin/oscillator_plugin.h"

namespace {

using namespace sp;

class PluginPhase : public plugin::OscillatorKind {
 public:
  spec::NodeSchema schema() const override {
    spec::NodeSchema s;
    s.kind = "plugin_phase";
    s.oscillator = true;
    s.doc = "phase oscillator (Eq. 6) implemented as a C++ plugin";
    spec::ParamSchema omega;
    omega.name = "omega";
    omega.dim = spec::dims::frequency;
    omega.required = true;
    omega.allow_time_varying = true;
    omega.min = 0.0;
    omega.doc = "natural frequency [rad/s]";
    spec::ParamSchema initial;
    initial.name = "initial";
    initial.dim = spec::dims::none;
    spec::Value zero;
    zero.expr = spec::Expr::constant(0.0);
    initial.fallback = zero;
    initial.doc = "initial phase [rad]";
    s.params = {omega, initial};
    s.outputs = {{"phase", 1, "unwrapped phase"}, {"omega", 1, "instantaneous frequency"}};
    return s;
  }
  int state_size(std::span<const double>) const override { return 1; }
  void initial_state(std::span<const double> p, std::span<double> y) const override { y[0] = p[1]; }
  int rhs(const plugin::OscillatorCall& c, std::span<double> ydot) const override {
    ydot[0] = frequency(c);
    return std::isfinite(ydot[0]) ? 0 : 1;
  }
  bool has_jacobian() const override { return true; }
  int jacobian(const plugin::OscillatorCall& c, std::span<double> J) const override {
    for (size_t i = 0; i < c.inputs.size(); ++i)
      J[0] -= c.gains[i] * std::cos(c.inputs[i] - c.y[0] - c.offsets[i]);
    return 0;
  }
  void outputs(const plugin::OscillatorCall& c, std::span<double> out) const override {
    out[0] = c.y[0];
    out[1] = frequency(c);
  }
  bool output_is_phase(int i) const override { return i == 0; }
  std::vector<std::pair<std::string, int>> state_outputs() const override { return {{"phase", 0}}; }

 private:
  static double frequency(const plugin::OscillatorCall& c) {
    double d = c.params[0];
    for (size_t i = 0; i < c.inputs.size(); ++i) d += c.gains[i] * std::sin(c.inputs[i] - c.y[0] - c.offsets[i]);
    return d;
  }
};

}  // namespace

extern "C" int stylephase_plugin_abi() { return sp::plugin::kOscillatorPluginAbi; }

extern "C" void stylephase_plugin_register(sp::plugin::PluginHost* host) {
  host->add_oscillator(std::make_unique<PluginPhase>());
}
