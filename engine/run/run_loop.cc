#include "engine/run/run_loop.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/run/scalar_expr.h"

namespace sp::run {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "request_stop() is called from signal handlers");

// Online reducer of one metric over its time window.
struct MetricAccumulator {
  double sum = 0, sum_sq = 0, sum_abs = 0, max = -std::numeric_limits<double>::infinity(),
         min = std::numeric_limits<double>::infinity(), last = 0, time = 0;
  long n = 0;
  void add(double v, double dt) {
    sum += v * dt;
    sum_sq += v * v * dt;
    sum_abs += std::abs(v) * dt;
    max = std::max(max, v);
    min = std::min(min, v);
    last = v;
    time += dt;
    ++n;
  }
  double value(const std::string& reducer) const {
    if (reducer == "mean") return sum / time;
    if (reducer == "rms") return std::sqrt(sum_sq / time);
    if (reducer == "mean_abs") return sum_abs / time;
    if (reducer == "max") return max;
    if (reducer == "min") return min;
    if (reducer == "final") return last;
    return sum;  // integral
  }
};

std::string format_time(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4f s", t);
  return buf;
}

}  // namespace

void request_stop() { g_stop.store(true, std::memory_order_relaxed); }
bool stop_requested() { return g_stop.load(std::memory_order_relaxed); }

std::string Outcome::describe() const {
  switch (kind) {
    case Kind::Completed: return "completed";
    case Kind::Fell: return "fell at " + format_time(t) + (message.empty() ? "" : " (" + message + ")");
    case Kind::Diverged: return "diverged at " + format_time(t) + ": " + message;
    case Kind::Error: return "error at " + format_time(t) + ": " + message;
  }
  return "error";
}

io::Recorder make_recorder(const Model& model) {
  std::vector<io::Recorder::Column> cols;
  for (const auto& r : model.record) cols.push_back({r.name, r.slot.offset, r.slot.phase});
  return io::Recorder(std::move(cols));
}

RunResult run(const Model& model, State& state, io::Recorder& recorder) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult result;
  world::WorldSim world(*model.world);
  network::NetworkSim net(*model.network);
  world.load_state(state.world);
  net.load_state(state.network);

  std::span<double> sig(state.signals);
  std::vector<MetricAccumulator> acc(model.metrics.size());
  // Event states of stop rules and metrics that use after(...): run-local, reset per run.
  std::vector<std::vector<double>> metric_latches, stop_latches;
  for (const auto& m : model.metrics) metric_latches.emplace_back(m.value.latch_count(), 0.0);
  for (const auto& s : model.stops) stop_latches.emplace_back(s.condition.latch_count(), 0.0);
  auto evaluate = [&](const expr::CompiledExpr& e, std::vector<double>& latches, double t) {
    if (!latches.empty()) {
      expr::Env env;
      env.t = t;
      env.signals = sig.data();
      env.inputs = model.inputs.data();
      env.latches = latches.data();
      e.update_latches(env, latches);
    }
    return eval_scalar(e, t, sig, model.inputs, latches.data());
  };
  const double dt = model.step;

  engine::StepContext ctx;
  ctx.dt = dt;
  ctx.signals = sig;
  ctx.inputs = &model.inputs;
  auto run_stage = [&](const std::vector<GraphNode>& nodes) -> bool {
    for (const auto& g : nodes) {
      ctx.state = std::span<double>(state.nodes).subspan(g.state_offset, g.state_size);
      engine::StepStatus s = g.node->step(ctx);
      if (!s.ok) {
        result.outcome = {Outcome::Kind::Error, ctx.t, g.name + ": " + s.message, g.span};
        return false;
      }
    }
    return true;
  };

  for (;; ++state.step) {
    const double t = state.step * dt;   // no accumulated round-off in t
    state.t = t;
    ctx.t = t;
    if (stop_requested()) {
      result.outcome = {Outcome::Kind::Error, t, "interrupted (stop requested, e.g. SIGTERM)", {}};
      break;
    }
    // 1. sensors read the physics state; the network's outputs at t are already published.
    world.publish_sensors(t, sig);
    // 2. estimators update from sensors and recorded data.
    if (!run_stage(model.estimators)) break;
    // 3. pattern generators and controllers compute references and torques at t.
    if (!run_stage(model.controllers)) break;
    // 4. the recorder samples; metrics accumulate; stop rules are checked.
    if (state.step % model.record_stride == 0) recorder.sample(t, sig);
    for (size_t i = 0; i < model.metrics.size(); ++i) {
      const auto& m = model.metrics[i];
      if (t >= m.from && t <= m.to && state.step < model.steps) acc[i].add(evaluate(m.value, metric_latches[i], t), dt);
    }
    bool stopped = false;
    for (size_t i = 0; i < model.stops.size(); ++i) {
      const auto& s = model.stops[i];
      if (evaluate(s.condition, stop_latches[i], t) != 0.0) {
        result.outcome = {Outcome::Kind::Fell, t, s.label, s.span};
        stopped = true;
        break;
      }
    }
    if (stopped || state.step >= model.steps) break;
    // 5. the network advances with its inputs held over the step; forces are applied and
    //    Bullet steps; divergence is checked where it happens.
    engine::StepStatus ns = net.advance(t, dt, sig, model.inputs);
    if (!ns.ok) {
      result.outcome = {Outcome::Kind::Diverged, t, ns.message, {}};
      break;
    }
    engine::StepStatus ws = world.step(t, dt, sig, model.inputs);
    if (!ws.ok) {
      result.outcome = {Outcome::Kind::Diverged, t + dt, ws.message, {}};
      break;
    }
  }
  world.save_state(state.world);
  net.save_state(state.network);
  for (size_t i = 0; i < model.metrics.size(); ++i)
    result.metrics.push_back({model.metrics[i].name, acc[i].n ? acc[i].value(model.metrics[i].reducer) : 0.0, acc[i].n > 0});
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace sp::run
