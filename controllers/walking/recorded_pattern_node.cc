// The `recorded_pattern` controller node: y = the joint pattern of recorded walks at the
// phase it reads (controllers/walking/recorded_pattern.h). It holds a list of recordings and
// replays a sequence of them, switched at given times and blended smoothly (half-cosine over
// `blend`). With a phase oscillator of the scene's network (the user's speed omega_h, coupled
// to the user's CoP phase) it is the simulated user's intended motion of Sec. 4.4, taken from
// recorded walks and not from the learned model.
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "controllers/common/node_params.h"
#include "controllers/pattern/csv.h"
#include "controllers/walking/recorded_pattern.h"
#include "controllers/walking/sine_pattern.h"
#include "controllers/walking/sine_walker_node.h"

namespace sp::walking {
namespace {

struct Segment {
  int recording = 0;
  Ramp in;   ///< blends this segment in over the previous one
};

class RecordedPatternNode : public engine::Node {
 public:
  RecordedPatternNode(std::vector<std::shared_ptr<const CyclePattern>> c, std::vector<Segment> seq,
                      engine::InputId phase, double offset, engine::SignalSlot y, engine::SignalSlot phase_out,
                      engine::SignalSlot segment_out)
      : cycles_(std::move(c)), seq_(std::move(seq)), phase_(phase), offset_(offset), y_(y),
        phase_out_(phase_out), segment_out_(segment_out) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    const double phi = ctx.in1(phase_) + offset_;
    if (!std::isfinite(phi)) return engine::StepStatus::fail("the phase it reads is not finite");
    ctx.signals[phase_out_.offset] = phi;
    std::span<double> y = ctx.out(y_);
    // The last segment that has started, blended over the one before it while its ramp runs.
    size_t k = 0;
    while (k + 1 < seq_.size() && ctx.t >= seq_[k + 1].in.start) ++k;
    const double g = k > 0 ? seq_[k].in.at(ctx.t) : 1.0;
    const CyclePattern& now = *cycles_[seq_[k].recording];
    if (g < 1.0) now.eval_blend(phi, *cycles_[seq_[k - 1].recording], g, y.data());
    else now.eval(phi, y.data());
    ctx.signals[segment_out_.offset] = static_cast<double>(k) - 1.0 + g;
    return engine::StepStatus::fine();
  }

 private:
  std::vector<std::shared_ptr<const CyclePattern>> cycles_;
  std::vector<Segment> seq_;
  engine::InputId phase_;
  double offset_;
  engine::SignalSlot y_, phase_out_, segment_out_;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    const size_t a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    out.push_back(a == std::string::npos ? "" : item.substr(a, b - a + 1));
  }
  return out;
}

}  // namespace

std::unique_ptr<engine::Node> make_recorded_pattern(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  const std::vector<std::string> files = split_list(r.required_text("recordings"));
  const std::string phase = r.signal("phase");
  RecordingSelection sel;
  sel.time_column = r.text("time_column", sel.time_column);
  sel.phase_column = r.text("phase_column", sel.phase_column);
  sel.prefix = r.text("columns", sel.prefix);
  sel.from = r.number("from", sel.from);
  sel.to = r.number("to", sel.to);
  const double bins = r.number("bins", sel.bins);
  const double offset = r.number("phase_offset", 0.0);
  const std::vector<double> sequence = r.numbers("sequence", {0.0});
  const std::vector<double> switch_at = r.numbers("switch_at", {});
  const double blend = r.number("blend", 1.0);
  if (!r.ok()) return nullptr;
  if (!(bins >= 8 && bins <= 100000 && bins == std::floor(bins))) {
    r.error("bins", "'bins' must be a whole number from 8 to 100000");
    return nullptr;
  }
  sel.bins = static_cast<int>(bins);
  for (const std::string& f : files) {
    if (f.empty()) {
      r.error("recordings", "an empty file name in 'recordings' (a comma-separated list of CSV files)");
      return nullptr;
    }
  }
  if (sequence.empty() || switch_at.size() + 1 != sequence.size()) {
    r.error(switch_at.size() + 1 != sequence.size() ? "switch_at" : "sequence",
            "'switch_at' needs one time fewer than 'sequence' has entries (" + std::to_string(sequence.size()) +
                " segments, " + std::to_string(switch_at.size()) + " switch times)");
    return nullptr;
  }
  if (!(blend >= 0.0)) {
    r.error("blend", "'blend' must be 0 s or more");
    return nullptr;
  }
  std::vector<Segment> seq;
  for (size_t k = 0; k < sequence.size(); ++k) {
    const double i = sequence[k];
    if (!(i >= 0 && i < static_cast<double>(files.size()) && i == std::floor(i))) {
      r.error("sequence", "sequence entry " + std::to_string(k) + " (" + std::to_string(i) +
                              ") is not the index of one of the " + std::to_string(files.size()) + " recordings (0 to " +
                              std::to_string(files.size() - 1) + ")");
      return nullptr;
    }
    const double start = k == 0 ? 0.0 : switch_at[k - 1];
    if (k > 0 && !(start > (k > 1 ? switch_at[k - 2] : 0.0))) {
      r.error("switch_at", "switch times must be positive and increasing");
      return nullptr;
    }
    seq.push_back({static_cast<int>(i), Ramp{start, blend}});
  }
  std::vector<std::shared_ptr<const CyclePattern>> cycles;
  for (const std::string& f : files) {
    const std::string path =
        std::filesystem::path(f).is_absolute() ? f : ctx.resolve_path(f, r.span("recordings"));
    pattern::CsvTable table;
    std::string err;
    auto cycle = std::make_shared<CyclePattern>();
    if (!pattern::read_csv(path, &table, &err) || !CyclePattern::from_recording(table, sel, cycle.get(), &err)) {
      r.error("recordings", err);
      return nullptr;
    }
    if (!cycles.empty() && cycle->size() != cycles[0]->size()) {
      r.error("recordings", path + ": " + std::to_string(cycle->size()) + " joint columns, the first recording has " +
                                std::to_string(cycles[0]->size()));
      return nullptr;
    }
    cycles.push_back(std::move(cycle));
  }
  engine::InputId ip = ctx.input(phase, 1, r.span("phase"));
  engine::SignalSlot y = ctx.output(n.name, "y", cycles[0]->size(), false, n.span);
  engine::SignalSlot ph = ctx.output(n.name, "phase", 1, true, n.span);
  engine::SignalSlot sg = ctx.output(n.name, "segment", 1, false, n.span);
  if (!y.valid() || !ph.valid() || !sg.valid()) return nullptr;
  return std::make_unique<RecordedPatternNode>(std::move(cycles), std::move(seq), ip, offset, y, ph, sg);
}

}  // namespace sp::walking
