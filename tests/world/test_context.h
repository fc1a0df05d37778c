// A minimal engine::BuildContext for world tests: outputs go into a SignalTable, inputs
// are resolved against it on demand, errors are collected as text.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/plugin/node.h"
#include "engine/world/world_model.h"

namespace sp::world::testing {

class TestContext : public engine::BuildContext {
 public:
  explicit TestContext(const spec::Scene& scene) : scene_(scene) {}
  engine::SignalSlot output(const std::string& node, const std::string& output, int size, bool phase,
                            const spec::Span& span) override;
  engine::InputId input(const std::string& signal, int size, const spec::Span& span) override;
  void error(const spec::Span& span, const std::string& message) override { errors.push_back(message); }
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& path, const spec::Span&) const override { return path; }
  /// Resolves requested inputs; unknown names or wrong sizes become errors.
  std::vector<engine::SignalSlot> resolve_inputs();

  engine::SignalTable table;
  std::vector<std::string> errors;

 private:
  const spec::Scene& scene_;
  std::vector<std::pair<std::string, int>> pending_;
};

/// A compiled world with its signal vector, stepped like the run loop does (sensors, then step).
struct Harness {
  explicit Harness(spec::Scene s);
  /// Compiles; false (with ctx.errors) on errors. `extra` signals are added before inputs resolve.
  bool compile(const std::vector<std::pair<std::string, int>>& extra = {});
  /// Publishes sensors at the current time (done automatically after compile and each step).
  void publish();
  /// One step of dt; returns the world's status.
  engine::StepStatus step();
  /// Value of a signal ("robot.r_knee.angle", "box.base.position[2]"); NaN if unknown.
  double get(const std::string& name) const;
  void set(const std::string& name, double v);

  spec::Scene scene;
  Stepping stepping = Stepping::Auto;   ///< set before compile()
  TestContext ctx{scene};
  std::unique_ptr<const WorldModel> model;
  std::unique_ptr<WorldSim> sim;
  std::vector<double> signals;
  std::vector<engine::SignalSlot> inputs;
  double t = 0.0;
  long steps = 0;
};

}  // namespace sp::world::testing
