#include "tests/world/test_context.h"

#include <cmath>
#include <limits>

namespace sp::world::testing {

engine::SignalSlot TestContext::output(const std::string& node, const std::string& output, int size, bool phase,
                                       const spec::Span& span) {
  engine::SignalSlot s = table.add(node + "." + output, size, phase, span);
  if (!s.valid()) errors.push_back("duplicate signal " + node + "." + output);
  return s;
}

engine::InputId TestContext::input(const std::string& signal, int size, const spec::Span&) {
  pending_.emplace_back(signal, size);
  return static_cast<engine::InputId>(pending_.size()) - 1;
}

std::vector<engine::SignalSlot> TestContext::resolve_inputs() {
  std::vector<engine::SignalSlot> out;
  for (const auto& [name, size] : pending_) {
    auto s = table.find(name);
    if (!s) errors.push_back("unknown signal " + name);
    else if (size >= 0 && s->size != size) errors.push_back("signal " + name + " has the wrong size");
    out.push_back(s.value_or(engine::SignalSlot{}));
  }
  return out;
}

Harness::Harness(spec::Scene s) : scene(std::move(s)) {}

bool Harness::compile(const std::vector<std::pair<std::string, int>>& extra) {
  model = compile_world(scene, ctx);
  for (const auto& [name, size] : extra) ctx.table.add(name, size);
  inputs = ctx.resolve_inputs();
  if (!model || !ctx.errors.empty()) return false;
  sim = std::make_unique<WorldSim>(*model, stepping);
  signals.assign(ctx.table.total_size(), 0.0);
  std::vector<double> state(sim->state_size());
  sim->initial_state(state);
  sim->load_state(state);
  publish();
  return true;
}

void Harness::publish() { sim->publish_sensors(t, signals); }

engine::StepStatus Harness::step() {
  const double dt = scene.experiment.step;
  engine::StepStatus s = sim->step(t, dt, signals, inputs);
  ++steps;
  t = steps * dt;
  if (s.ok) publish();
  return s;
}

double Harness::get(const std::string& name) const {
  auto s = ctx.table.find(name);
  return s ? signals[s->offset] : std::numeric_limits<double>::quiet_NaN();
}

void Harness::set(const std::string& name, double v) {
  auto s = ctx.table.find(name);
  if (s) signals[s->offset] = v;
}

}  // namespace sp::world::testing
