#include "engine/run/run_loop.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "engine/network/network.h"
#include "engine/world/world.h"

#include "engine/run/scalar_expr.h"

namespace sp::run {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "request_stop() is called from signal handlers");

// Online reducer of one metric over its time window [from, to]. The run's samples are the
// states at t_k = k * step, k = 0 .. the last step (the final state, or the state at a fall).
// Point reducers (max, min, final) take every sample with from <= t_k <= to; the integrating
// reducers (mean, rms, mean_abs, integral) the rectangles [t_k, t_k + step) that lie inside
// the window (from <= t_k, t_k + step <= to), so that a window [0, duration] integrates
// exactly duration and a step at t = to does not leak into a window ending there.
struct MetricAccumulator {
  double sum = 0, sum_sq = 0, sum_abs = 0, max = -std::numeric_limits<double>::infinity(),
         min = std::numeric_limits<double>::infinity(), last = 0, time = 0, last_t = 0;
  long points = 0;
  void add_point(double v, double t) {
    max = std::max(max, v);
    min = std::min(min, v);
    last = v;
    last_t = t;
    ++points;
  }
  void add_interval(double v, double dt) {
    sum += v * dt;
    sum_sq += v * v * dt;
    sum_abs += std::abs(v) * dt;
    time += dt;
  }
  void save(double* out) const {
    const double v[RunProgress::kAccumulatorSize] = {sum, sum_sq, sum_abs, max, min, last, time, last_t, double(points)};
    std::copy(v, v + RunProgress::kAccumulatorSize, out);
  }
  void load(const double* in) {
    sum = in[0], sum_sq = in[1], sum_abs = in[2], max = in[3], min = in[4], last = in[5], time = in[6], last_t = in[7];
    points = long(in[8]);
  }
  static bool integrates(const std::string& reducer) {
    return reducer == "mean" || reducer == "rms" || reducer == "mean_abs" || reducer == "integral";
  }
  bool defined(const std::string& reducer) const { return integrates(reducer) ? time > 0 : points > 0; }
  double value(const std::string& reducer) const {
    if (!defined(reducer)) return std::numeric_limits<double>::quiet_NaN();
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

void request_stop(int signal) {
  if (signal) g_stop_signal.store(signal, std::memory_order_relaxed);
  g_stop.store(true, std::memory_order_relaxed);
}
bool stop_requested() { return g_stop.load(std::memory_order_relaxed); }
int stop_signal() { return g_stop_signal.load(std::memory_order_relaxed); }
void clear_stop_request() {
  g_stop.store(false, std::memory_order_relaxed);
  g_stop_signal.store(0, std::memory_order_relaxed);
}

std::string Outcome::describe() const {
  switch (kind) {
    case Kind::Completed: return "completed";
    case Kind::Fell: return "fell at " + format_time(t) + (message.empty() ? "" : " (" + message + ")");
    // Messages of the world and the network name the time themselves ("at t = 0.001 s: ...").
    case Kind::Diverged:
      return message.rfind("at t = ", 0) == 0 ? "diverged " + message : "diverged at " + format_time(t) + ": " + message;
    case Kind::Error: return "error at " + format_time(t) + ": " + message;
    case Kind::Interrupted:
      return "interrupted at " + format_time(t) + (signal ? " by signal " + std::to_string(signal) : " (stop requested)");
  }
  return "error";
}

io::Recorder make_recorder(const Model& model) {
  std::vector<io::Recorder::Column> cols;
  for (const auto& r : model.record) cols.push_back({r.name, r.slot.offset, r.slot.phase});
  return io::Recorder(std::move(cols));
}

// One run in progress: what run() held as locals, so that it can be advanced step by step.
struct Stepper::Impl {
  const Model& model;
  State& state;
  io::Recorder& recorder;
  const RunHooks* hooks;
  std::chrono::steady_clock::time_point wall0;
  RunResult result;
  world::WorldSim world;
  network::NetworkSim net;
  std::span<double> sig;
  std::vector<MetricAccumulator> acc;
  // Event states of stop rules and metrics that use after(...): run-local, reset per run.
  std::vector<std::vector<double>> metric_latches, stop_latches;
  long first_step = 0;
  double dt = 0, eps = 0;
  engine::StepContext ctx;
  bool ended = false, finished = false;

  Impl(const Model& m, State& st, io::Recorder& rec, const RunHooks* h, std::chrono::steady_clock::time_point w0)
      : model(m), state(st), recorder(rec), hooks(h), wall0(w0), world(*m.world), net(*m.network) {
    world.load_state(state.world);
    net.load_state(state.network);
    sig = std::span<double>(state.signals);
    acc.resize(model.metrics.size());
    for (const auto& x : model.metrics) metric_latches.emplace_back(x.value.latch_count(), 0.0);
    for (const auto& x : model.stops) stop_latches.emplace_back(x.condition.latch_count(), 0.0);
    if (hooks && hooks->resume) {   // a checkpoint's progress (same model: same sizes)
      const RunProgress& p = *hooks->resume;
      for (size_t i = 0; i < acc.size() && (i + 1) * RunProgress::kAccumulatorSize <= p.accumulators.size(); ++i)
        acc[i].load(p.accumulators.data() + i * RunProgress::kAccumulatorSize);
      for (size_t i = 0; i < metric_latches.size() && i < p.metric_latches.size(); ++i)
        if (p.metric_latches[i].size() == metric_latches[i].size()) metric_latches[i] = p.metric_latches[i];
      for (size_t i = 0; i < stop_latches.size() && i < p.stop_latches.size(); ++i)
        if (p.stop_latches[i].size() == stop_latches[i].size()) stop_latches[i] = p.stop_latches[i];
    }
    first_step = state.step;
    dt = model.step;
    eps = 1e-9 * dt;   // window edges on the step grid are met exactly despite round-off
    ctx.dt = dt;
    ctx.signals = sig;
    ctx.inputs = &model.inputs;
  }

  // A checkpoint at the start of a step: the world and network saved into the state; what the
  // loop holds besides (accumulators, latches) as the progress.
  bool checkpoint() {
    world.save_state(state.world);
    net.save_state(state.network);
    RunProgress p;
    p.accumulators.resize(acc.size() * RunProgress::kAccumulatorSize);
    for (size_t i = 0; i < acc.size(); ++i) acc[i].save(p.accumulators.data() + i * RunProgress::kAccumulatorSize);
    p.metric_latches = metric_latches;
    p.stop_latches = stop_latches;
    std::string err;
    if (hooks->checkpoint(state, p, &err)) return true;
    result.outcome = {Outcome::Kind::Error, state.t, "checkpoint: " + err, {}};
    return false;
  }
  double evaluate(const expr::CompiledExpr& e, std::vector<double>& latches, double t) {
    if (!latches.empty()) {
      expr::Env env;
      env.t = t;
      env.signals = sig.data();
      env.inputs = model.inputs.data();
      env.latches = latches.data();
      e.update_latches(env, latches);
    }
    return eval_scalar(e, t, sig, model.inputs, latches.data());
  }
  bool run_stage(const std::vector<GraphNode>& nodes) {
    for (const auto& g : nodes) {
      ctx.state = std::span<double>(state.nodes).subspan(g.state_offset, g.state_size);
      engine::StepStatus s = g.node->step(ctx);
      if (!s.ok) {
        result.outcome = {Outcome::Kind::Error, ctx.t, g.name + ": " + s.message, g.span};
        return false;
      }
    }
    return true;
  }

  // Stages 1-4 at step state.step; false when the run ends here.
  bool observe() {
    const double t = state.step * dt;   // no accumulated round-off in t
    state.t = t;
    ctx.t = t;
    if (stop_requested()) {
      if (hooks && hooks->checkpoint && state.step > first_step && !checkpoint()) return false;
      Outcome o;   // (not an aggregate temporary: GCC 12 warns of its empty span as maybe uninitialized)
      o.kind = Outcome::Kind::Interrupted;
      o.t = t;
      o.signal = stop_signal();
      result.outcome = std::move(o);
      return false;
    }
    if (hooks && hooks->checkpoint && hooks->checkpoint_every > 0 && state.step > first_step &&
        state.step % hooks->checkpoint_every == 0 && !checkpoint())
      return false;
    // 1. sensors read the physics state; the network's outputs at t are already published.
    world.publish_sensors(t, sig);
    // 2. estimators update from sensors and recorded data.
    if (!run_stage(model.estimators)) return false;
    // 3. pattern generators and controllers compute references and torques at t.
    if (!run_stage(model.controllers)) return false;
    // 4. the recorder samples; metrics accumulate; stop rules are checked.
    if (state.step % model.record_stride == 0) {
      recorder.sample(t, sig);
      if (recorder.failed()) {   // a streamed chunk could not be written (a full disk, say)
        result.outcome = {Outcome::Kind::Error, t, recorder.error(), {}};
        return false;
      }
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
    // The step's rectangle [t, t + dt) counts only if the run goes on past this state.
    const bool last = stopped || state.step >= model.steps;
    for (size_t i = 0; i < model.metrics.size(); ++i) {
      const auto& m = model.metrics[i];
      if (t < m.from - eps || t > m.to + eps) continue;
      const double v = evaluate(m.value, metric_latches[i], t);
      acc[i].add_point(v, t);
      if (!last && t + dt <= m.to + eps) acc[i].add_interval(v, dt);
    }
    return !last;
  }

  // Stage 5 from state.t; false when it diverged.
  bool advance() {
    const double t = state.t;
    // 5. the network advances with its inputs held over the step; forces are applied and
    //    Bullet steps; divergence is checked where it happens.
    engine::StepStatus ns = net.advance(t, dt, sig, model.inputs);
    if (!ns.ok) {
      result.outcome = {Outcome::Kind::Diverged, t, ns.message, {}};
      return false;
    }
    engine::StepStatus ws = world.step(t, dt, sig, model.inputs);
    if (!ws.ok) {
      result.outcome = {Outcome::Kind::Diverged, t + dt, ws.message, {}};
      return false;
    }
    ++state.step;
    return true;
  }

  RunResult finish() {
    world.save_state(state.world);
    net.save_state(state.network);
    // A window is reached when the run got to its start, complete when it got to its end (or to
    // the end of the experiment, for a window reaching past it).
    const double end = static_cast<double>(model.steps) * dt;
    for (size_t i = 0; i < model.metrics.size(); ++i) {
      const auto& m = model.metrics[i];
      const MetricAccumulator& a = acc[i];
      MetricValue v{m.name, a.value(m.reducer), a.defined(m.reducer)};
      v.samples = a.points;
      v.window = a.points == 0 ? MetricValue::Window::NotReached
                 : a.last_t + eps >= std::min(m.to, end) ? MetricValue::Window::Complete
                                                         : MetricValue::Window::Partial;
      result.metrics.push_back(std::move(v));
    }
    result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return std::move(result);
  }
};

Stepper::Stepper(const Model& model, State& state, io::Recorder& recorder, const RunHooks* hooks) {
  const auto wall0 = std::chrono::steady_clock::now();
  impl_ = std::make_unique<Impl>(model, state, recorder, hooks, wall0);
}
Stepper::~Stepper() = default;

bool Stepper::observe() {
  if (impl_->ended) return false;
  if (!impl_->observe()) impl_->ended = true;
  return !impl_->ended;
}

bool Stepper::advance() {
  if (impl_->ended) return false;
  if (!impl_->advance()) impl_->ended = true;
  return !impl_->ended;
}

bool Stepper::ended() const { return impl_->ended; }

RunResult Stepper::finish() {
  if (impl_->finished) return {};
  impl_->finished = true;
  if (!impl_->ended) {   // stopped from outside before the end
    impl_->result.outcome = {Outcome::Kind::Interrupted, impl_->state.t, "", {}, 0};
    impl_->ended = true;
  }
  return impl_->finish();
}

RunResult run(const Model& model, State& state, io::Recorder& recorder, const RunHooks* hooks) {
  Stepper s(model, state, recorder, hooks);
  while (s.observe() && s.advance()) {
  }
  return s.finish();
}

}  // namespace sp::run
