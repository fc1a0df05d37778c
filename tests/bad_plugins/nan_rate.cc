// A plugin kind "nan_rate" (tests/network/plugin_test.cc) with one output, `phase` (no
// `omega`), whose rate turns NaN after t = 0.1 s: the checker must refuse `x.omega`, and a
// run must fail naming the kind instead of completing with NaN outputs.
#include <cmath>
#include <limits>

#include "engine/plugin/oscillator_plugin.h"

namespace {

using namespace sp;

class NanRate : public plugin::OscillatorKind {
 public:
  spec::NodeSchema schema() const override {
    spec::NodeSchema s;
    s.kind = "nan_rate";
    s.oscillator = true;
    s.doc = "a phase that runs at 1 rad/s until t = 0.1 s, then at NaN";
    s.outputs = {{"phase", 1, "phase"}};
    return s;
  }
  int state_size(std::span<const double>) const override { return 1; }
  void initial_state(std::span<const double>, std::span<double> y) const override { y[0] = 0.0; }
  int rhs(const plugin::OscillatorCall& c, std::span<double> ydot) const override {
    ydot[0] = c.t < 0.1 ? 1.0 : std::numeric_limits<double>::quiet_NaN();
    return 0;
  }
  void outputs(const plugin::OscillatorCall& c, std::span<double> out) const override { out[0] = c.y[0]; }
};

}  // namespace

extern "C" int stylephase_plugin_abi() { return sp::plugin::kOscillatorPluginAbi; }
extern "C" void stylephase_plugin_register(sp::plugin::PluginHost* host) { host->add_oscillator(std::make_unique<NanRate>()); }
