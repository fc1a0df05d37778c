// The C++ plugin ABI for oscillator kinds. A plugin is a shared library built against these
// headers only (no stylephase library is linked into it); it exports
//   extern "C" int  stylephase_plugin_abi();                  // returns kOscillatorPluginAbi
//   extern "C" void stylephase_plugin_register(sp::plugin::PluginHost*);
// and registers its kinds through the host. Each kind gives its parameter schema (checked
// by the scene checker with source locations, like built-ins), state size, right-hand side
// and optionally a Jacobian. Callbacks return 0, > 0 for a recoverable failure (the
// integrator retries with a smaller step), < 0 for a fatal one; they must never throw.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dsl/spec/schema.h"

namespace sp::plugin {

/// The interface's version, bumped whenever OscillatorKind or PluginHost change layout.
inline constexpr int kOscillatorPluginVersion = 2;
/// What stylephase_plugin_abi() returns: the version and, in the lowest bit, the libstdc++
/// string ABI the plugin was compiled with (`_GLIBCXX_USE_CXX11_ABI`, 1 by default): a plugin
/// built with `-D_GLIBCXX_USE_CXX11_ABI=0` passes std::string with another layout, and the
/// loader refuses it by name before any string crosses (version 1 aborted in free()).
#if defined(_GLIBCXX_USE_CXX11_ABI) && !_GLIBCXX_USE_CXX11_ABI
inline constexpr int kOscillatorPluginAbi = 2 * kOscillatorPluginVersion;
#else
inline constexpr int kOscillatorPluginAbi = 2 * kOscillatorPluginVersion + 1;
#endif

/// What one callback sees. `params` follow the schema's order (SI units); `inputs` are the
/// values of the instance's `input` lines, with their gains and offsets.
struct OscillatorCall {
  double t = 0.0;
  std::span<const double> y;
  std::span<const double> params;
  std::span<const double> inputs, gains, offsets;
};

/// One oscillator kind implemented in C++.
class OscillatorKind {
 public:
  virtual ~OscillatorKind() = default;
  /// Kind name, parameters (with Dim, bounds, defaults) and outputs (size 1 each).
  virtual spec::NodeSchema schema() const = 0;
  /// Number of state variables for these parameters.
  virtual int state_size(std::span<const double> params) const = 0;
  /// Initial state.
  virtual void initial_state(std::span<const double> params, std::span<double> y) const = 0;
  /// dy/dt.
  virtual int rhs(const OscillatorCall& c, std::span<double> ydot) const = 0;
  /// Whether jacobian() is implemented.
  virtual bool has_jacobian() const { return false; }
  /// d ydot / d y, row-major state_size x state_size, pre-zeroed.
  virtual int jacobian(const OscillatorCall& c, std::span<double> J) const { return -1; }
  /// One value per schema output (e.g. "phase", unwrapped); `out` is pre-sized.
  virtual void outputs(const OscillatorCall& c, std::span<double> out) const = 0;
  /// Whether schema output i is a phase (wrapped by the recorder).
  virtual bool output_is_phase(int i) const { return false; }
  /// Outputs that are state elements (output name, state index): other oscillators of the
  /// network then couple to the state itself, exactly, instead of to the value held over a step.
  virtual std::vector<std::pair<std::string, int>> state_outputs() const { return {}; }
};

/// What the stylephase side offers a plugin (virtual, so the plugin links nothing).
class PluginHost {
 public:
  virtual ~PluginHost() = default;
  /// Registers a kind: its schema goes into sp::spec::schemas(), so scenes are checked.
  virtual void add_oscillator(std::unique_ptr<OscillatorKind> kind) = 0;
};

/// The registry of plugin kinds in this process.
class OscillatorPlugins : public PluginHost {
 public:
  void add_oscillator(std::unique_ptr<OscillatorKind> kind) override;
  const OscillatorKind* find(const std::string& kind) const;
  std::vector<std::string> kinds() const;

 private:
  std::vector<std::pair<std::string, std::unique_ptr<OscillatorKind>>> kinds_;
};

OscillatorPlugins& oscillator_plugins();

}  // namespace sp::plugin
