// One run of the network: held inputs, event latches, the integrator, and the callbacks
// SUNDIALS calls (which never throw: errors become return codes and a message naming the
// oscillator, its source location and the time).
#include <cmath>
#include <cstdio>

#include "engine/network/block.h"
#include "engine/network/integrator.h"

namespace sp::network {

std::string describe(const Block& b);   // compile_network.cc

static std::string time_text(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.6g s", t);
  return buf;
}

NetworkSim::NetworkSim(const NetworkModel& m)
    : model_(m), y_(m.ode_size_), held_(m.held_size_), latches_(m.latch_size_, 0.0),
      unwrap_(m.unwrap_size_, 0.0) {
  initial_state(y_);
  OdeProblem p{m.ode_size_, this, m.has_jacobian_, m.has_stiff_};
  if (m.ode_size_ > 0) integrator_ = make_integrator(m.integrator_, p, &error_);
}

NetworkSim::~NetworkSim() = default;

int NetworkSim::state_size() const { return model_.ode_size_ + model_.latch_size_ + model_.unwrap_size_; }

void NetworkSim::initial_state(std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
  for (const auto& b : model_.blocks_) b->initial(out.data());
}

void NetworkSim::save_state(std::span<double> out) const {
  auto it = std::copy(y_.begin(), y_.end(), out.begin());
  it = std::copy(latches_.begin(), latches_.end(), it);
  std::copy(unwrap_.begin(), unwrap_.end(), it);
}

void NetworkSim::load_state(std::span<const double> in) {
  auto it = in.begin();
  std::copy(it, it + y_.size(), y_.begin());
  it += y_.size();
  std::copy(it, it + latches_.size(), latches_.begin());
  it += latches_.size();
  std::copy(it, it + unwrap_.size(), unwrap_.begin());
  restart_ = true;
}

RhsEnv NetworkSim::env(double t, const double* y) const {
  return RhsEnv{t, t_step_, y, held_.data(), signals_.data(), inputs_ ? inputs_->data() : nullptr, latches_.data()};
}

void NetworkSim::publish(std::span<double> signals) const {
  RhsEnv e = env(t_, y_.data());
  e.t_step = t_;
  e.signals = signals.data();
  for (const auto& b : model_.blocks_) b->publish(e, signals.data(), unwrap_.data());
}

int NetworkSim::rhs_part(double t, const double* y, double* ydot, bool stiff_part) {
  ++rhs_count_;
  RhsEnv e = env(t, y);
  for (const auto& b : model_.blocks_) {
    const bool mine = stiff_part == b->stiff();
    if (!mine) {
      std::fill(ydot + b->offset, ydot + b->offset + b->size, 0.0);
      continue;
    }
    std::string msg;
    int code = b->rhs(e, ydot, &msg);
    if (code != 0) {
      error_ = describe(*b) + ": " + msg + " at " + time_text(t);
      return code;
    }
    for (int i = b->offset; i < b->offset + b->size; ++i)
      if (!std::isfinite(ydot[i])) {
        error_ = describe(*b) + ": non-finite derivative (state " + std::to_string(i - b->offset) + ") at " +
                 time_text(t);
        return 1;   // recoverable: an adaptive method retries with a smaller step
      }
  }
  return 0;
}

int NetworkSim::rhs(double t, const double* y, double* ydot) {
  ++rhs_count_;
  RhsEnv e = env(t, y);
  for (const auto& b : model_.blocks_) {
    std::string msg;
    int code = b->rhs(e, ydot, &msg);
    if (code != 0) {
      error_ = describe(*b) + ": " + msg + " at " + time_text(t);
      return code;
    }
  }
  for (int i = 0; i < model_.ode_size_; ++i)
    if (!std::isfinite(ydot[i])) {
      for (const auto& b : model_.blocks_)
        if (i >= b->offset && i < b->offset + b->size)
          error_ = describe(*b) + ": non-finite derivative (state " + std::to_string(i - b->offset) + ") at " +
                   time_text(t);
      return 1;
    }
  return 0;
}

int NetworkSim::jacobian(double t, const double* y, double* J, bool stiff_only) {
  RhsEnv e = env(t, y);
  JacobianSink sink{J, model_.ode_size_};
  for (const auto& b : model_.blocks_)
    if (!stiff_only || b->stiff()) b->jacobian(e, sink);
  return 0;
}

engine::StepStatus NetworkSim::advance(double t, double dt, std::span<double> signals,
                                       const std::vector<engine::SignalSlot>& inputs) {
  signals_ = signals;
  inputs_ = &inputs;
  t_step_ = t;
  for (const auto& x : model_.externals_) {
    const engine::SignalSlot& s = inputs[x.input];
    for (int k = 0; k < x.size; ++k) held_[x.held + k] = signals[s.offset + k];
  }
  for (const auto& [e, first] : model_.latch_exprs_)
    e.update_latches(expr::Env{t, signals.data(), inputs.data(), nullptr, latches_.data() + first},
                     {latches_.data() + first, size_t(e.latch_count())});
  if (model_.ode_size_ > 0) {
    if (!integrator_) return engine::StepStatus::fail("oscillator network: integrator not available: " + error_);
    // Held inputs are piecewise constant: a method with history restarts where they jump.
    bool jumped = model_.reads_signals_ || held_ != prev_held_;
    if (jumped) prev_held_ = held_;
    if (restart_ || std::abs(t - t_) > 1e-9 * std::max(1.0, std::abs(t)) ||
        (jumped && integrator_->restarts_on_input_jump())) {
      integrator_->reset(t, y_.data());
      restart_ = false;
    }
    error_.clear();
    std::string msg;
    if (int flag = integrator_->advance(t, dt, y_.data(), &msg); flag != 0) {
      std::string what = !error_.empty() ? error_ : "oscillator network: " + integrator_->name() + " failed at " + time_text(t);
      return engine::StepStatus::fail(what + (msg.empty() ? "" : " [" + msg + "]"));
    }
    for (double v : y_)
      if (!std::isfinite(v))
        return engine::StepStatus::fail("oscillator network: non-finite state at " + time_text(t + dt));
  }
  t_ = t + dt;
  publish(signals);
  return engine::StepStatus::fine();
}

}  // namespace sp::network
