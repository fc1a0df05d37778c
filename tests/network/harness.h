// A tiny BuildContext backed by an engine::SignalTable, and a harness that compiles a
// scene's network and steps it like the run loop does (inputs held over each step).
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dsl/spec/scene.h"
#include "engine/network/network.h"

namespace sp::network::testing {

class TestContext : public engine::BuildContext {
 public:
  explicit TestContext(const spec::Scene& s) : scene_(s) {}
  engine::SignalSlot output(const std::string& node, const std::string& out, int size, bool phase,
                            const spec::Span& span) override {
    auto slot = table.add(node + "." + out, size, phase, span);
    if (!slot.valid()) error(span, "duplicate output '" + node + "." + out + "'");
    return slot;
  }
  engine::InputId input(const std::string& signal, int size, const spec::Span& span) override {
    requests_.push_back({signal, size, span});
    return int(requests_.size()) - 1;
  }
  void error(const spec::Span& span, const std::string& message) override {
    errors.push_back(span.file + ":" + std::to_string(span.line) + ":" + std::to_string(span.col) + ": " + message);
  }
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& p, const spec::Span&) const override { return p; }
  /// Resolves every requested input (after all outputs are declared).
  std::vector<engine::SignalSlot> resolve() {
    std::vector<engine::SignalSlot> out;
    for (const auto& r : requests_) {
      auto s = table.find(r.signal);
      if (!s) {
        error(r.span, "unknown signal '" + r.signal + "'");
        out.push_back({});
      } else if (r.size >= 0 && s->size != r.size) {
        error(r.span, "signal '" + r.signal + "' has size " + std::to_string(s->size) + ", expected " +
                          std::to_string(r.size));
        out.push_back(*s);
      } else {
        out.push_back(*s);
      }
    }
    return out;
  }
  engine::SignalTable table;
  std::vector<std::string> errors;

 private:
  struct Request { std::string signal; int size; spec::Span span; };
  const spec::Scene& scene_;
  std::vector<Request> requests_;
};

/// Compiles `scene` with external signals `externals` (name, size) declared first.
struct Harness {
  spec::Scene scene;
  std::unique_ptr<TestContext> ctx;
  std::unique_ptr<const NetworkModel> model;
  std::unique_ptr<NetworkSim> sim;
  std::vector<engine::SignalSlot> inputs;
  std::vector<double> signals;
  double t = 0.0;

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
      t = (i + 1 == n) ? t + dt : t + dt;
    }
    return engine::StepStatus::fine();
  }
  std::string errors() const {
    std::string s;
    for (auto& e : ctx->errors) s += e + "\n";
    return s;
  }
};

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
