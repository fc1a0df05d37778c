// The BuildContext the run compiler hands to the world, the network and node factories:
// outputs go straight into the signal table, inputs are collected and resolved (and
// checked) once everything is declared.
#pragma once

#include <set>

#include "engine/plugin/node.h"
#include "engine/run/model.h"

namespace sp::run {

class RunBuildContext : public engine::BuildContext {
 public:
  RunBuildContext(const spec::Scene& scene, engine::SignalTable& table) : scene_(scene), table_(table) {}

  engine::SignalSlot output(const std::string& node, const std::string& output, int size, bool phase,
                            const spec::Span& span) override;
  engine::InputId input(const std::string& signal, int size, const spec::Span& span) override;
  void error(const spec::Span& span, const std::string& message) override;
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& path, const spec::Span& span) const override;

  /// Resolves every requested input; unknown names and size mismatches become errors.
  std::vector<engine::SignalSlot> resolve_inputs();
  std::vector<SceneError>& errors() { return errors_; }
  /// Input ids requested since `mark` (to find what a node reads).
  size_t mark() const { return pending_.size(); }
  std::set<std::string> entities_read_since(size_t mark) const;

 private:
  struct Pending {
    std::string signal;
    int size;
    spec::Span span;
  };
  const spec::Scene& scene_;
  engine::SignalTable& table_;
  std::vector<Pending> pending_;
  std::vector<SceneError> errors_;
};

}  // namespace sp::run
