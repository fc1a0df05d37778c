// The `recorded_pattern` controller node: y = the joint pattern of a recorded walk at the
// phase it reads (controllers/walking/recorded_pattern.h). With a phase oscillator of the
// scene's network (its speed omega_h, coupled to the user's CoP phase) and signal_blend
// nodes switching between recordings, it is the simulated user's intended motion of
// Sec. 4.4, taken from recorded walks and not from the learned model.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "controllers/common/node_params.h"
#include "controllers/pattern/csv.h"
#include "controllers/walking/recorded_pattern.h"
#include "controllers/walking/sine_walker_node.h"

namespace sp::walking {
namespace {

class RecordedPatternNode : public engine::Node {
 public:
  RecordedPatternNode(std::shared_ptr<const CyclePattern> c, engine::InputId phase, double offset,
                      engine::SignalSlot y, engine::SignalSlot phase_out)
      : cycle_(std::move(c)), phase_(phase), offset_(offset), y_(y), phase_out_(phase_out) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    const double phi = ctx.in1(phase_) + offset_;
    if (!std::isfinite(phi)) return engine::StepStatus::fail("the phase it reads is not finite");
    ctx.signals[phase_out_.offset] = phi;
    cycle_->eval(phi, ctx.out(y_).data());
    return engine::StepStatus::fine();
  }

 private:
  std::shared_ptr<const CyclePattern> cycle_;
  engine::InputId phase_;
  double offset_;
  engine::SignalSlot y_, phase_out_;
};

}  // namespace

std::unique_ptr<engine::Node> make_recorded_pattern(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  const std::string file = r.required_text("file");
  const std::string phase = r.signal("phase");
  RecordingSelection sel;
  sel.time_column = r.text("time_column", sel.time_column);
  sel.phase_column = r.text("phase_column", sel.phase_column);
  sel.prefix = r.text("columns", sel.prefix);
  sel.from = r.number("from", sel.from);
  sel.to = r.number("to", sel.to);
  const double bins = r.number("bins", sel.bins);
  const double offset = r.number("phase_offset", 0.0);
  if (!r.ok()) return nullptr;
  if (!(bins >= 8 && bins <= 100000 && bins == std::floor(bins))) {
    r.error("bins", "'bins' must be a whole number from 8 to 100000");
    return nullptr;
  }
  sel.bins = static_cast<int>(bins);
  std::error_code ec;
  const std::string path = std::filesystem::exists(file, ec) ? file : ctx.resolve_path(file, r.span("file"));
  pattern::CsvTable table;
  std::string err;
  auto cycle = std::make_shared<CyclePattern>();
  if (!pattern::read_csv(path, &table, &err) || !CyclePattern::from_recording(table, sel, cycle.get(), &err)) {
    r.error("file", err);
    return nullptr;
  }
  engine::InputId ip = ctx.input(phase, 1, r.span("phase"));
  engine::SignalSlot y = ctx.output(n.name, "y", cycle->size(), false, n.span);
  engine::SignalSlot ph = ctx.output(n.name, "phase", 1, true, n.span);
  if (!y.valid() || !ph.valid()) return nullptr;
  return std::make_unique<RecordedPatternNode>(std::move(cycle), ip, offset, y, ph);
}

}  // namespace sp::walking
