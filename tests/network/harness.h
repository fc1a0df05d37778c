// A harness that compiles a scene's network and steps it like the run loop does (inputs
// held over each step), with helpers to build spec objects by hand.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dsl/spec/scene.h"
#include "engine/network/network.h"
#include "engine/network/standalone_context.h"

namespace sp::network::testing {

using TestContext = StandaloneContext;

/// Compiles `scene` with external signals `externals` (name, size) declared first.
struct Harness {
  spec::Scene scene;
  std::unique_ptr<TestContext> ctx;
  std::unique_ptr<const NetworkModel> model;
  std::unique_ptr<NetworkSim> sim;
  std::vector<engine::SignalSlot> inputs;
  std::vector<double> signals;
  double t = 0.0;
  long steps = 0;   ///< steps taken (all runs of one harness use the same dt)

  bool build(std::vector<std::pair<std::string, int>> externals = {}, NetworkOptions opt = {}) {
    ctx = std::make_unique<TestContext>(scene);
    for (auto& [n, s] : externals) ctx->table.add(n, s);
    model = compile_network(scene, *ctx, opt);
    inputs = ctx->resolve();
    if (!ctx->errors.empty()) return false;
    sim = std::make_unique<NetworkSim>(*model);
    signals.assign(ctx->table.total_size(), 0.0);
    sim->publish(signals);
    return true;
  }
  double& sig(const std::string& name) {
    auto s = ctx->table.find(name);
    EXPECT_TRUE(s.has_value()) << name;
    return signals[s->offset];
  }
  /// Advances n steps of dt; `drive(t)` may write external signals before each step.
  engine::StepStatus run(int n, double dt, const std::function<void(double)>& drive = {}) {
    for (int i = 0; i < n; ++i) {
      if (drive) drive(t);
      auto st = sim->advance(t, dt, signals, inputs);
      if (!st.ok) return st;
      ++steps;
      t = steps * dt;   // like a run loop: t = k dt, no accumulated rounding
    }
    return engine::StepStatus::fine();
  }
  std::string errors() const {
    std::string s;
    for (auto& e : ctx->errors) s += e + "\n";
    return s;
  }
};

/// An expression node with arguments (and a name for calls, locals and signals).
inline spec::Expr op(spec::Expr::Op o, std::vector<spec::Expr> args = {}, std::string name = {}) {
  spec::Expr e;
  e.op = o;
  e.args = std::move(args);
  e.name = std::move(name);
  return e;
}
/// A name local to a custom oscillator type.
inline spec::Expr loc(const std::string& n) { return op(spec::Expr::Op::Local, {}, n); }
/// An Expr constant / a signal reference, for building specs by hand.
inline spec::Expr num(double v) { return spec::Expr::constant(v); }
inline spec::Expr sig(const std::string& n) {
  spec::Expr e;
  e.op = spec::Expr::Op::Signal;
  e.name = n;
  return e;
}
inline spec::Value value(double v) {
  spec::Value x;
  x.expr = num(v);
  return x;
}
inline spec::Value value(spec::Expr e) {
  spec::Value x;
  x.expr = std::move(e);
  return x;
}
/// A phase oscillator with natural frequency omega and inputs (signal, gain).
inline spec::Oscillator phase_osc(const std::string& name, double omega, double initial,
                                  std::vector<std::pair<std::string, double>> inputs) {
  spec::Oscillator o;
  o.name = name;
  o.kind = "phase";
  o.params["omega"] = value(omega);
  o.params["initial"] = value(initial);
  for (auto& [s, k] : inputs) o.inputs.push_back({s, num(k), num(0.0), {}});
  return o;
}

}  // namespace sp::network::testing
