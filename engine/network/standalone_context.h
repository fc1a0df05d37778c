// A BuildContext backed by an engine::SignalTable, for running a network on its own
// (tests, benchmarks, tools) without the run loop's compiler.
#pragma once

#include <string>
#include <vector>

#include "engine/plugin/node.h"

namespace sp::network {

class StandaloneContext : public engine::BuildContext {
 public:
  explicit StandaloneContext(const spec::Scene& s) : scene_(s) {}
  engine::SignalSlot output(const std::string& node, const std::string& out, int size, bool phase,
                            const spec::Span& span) override;
  engine::InputId input(const std::string& signal, int size, const spec::Span& span) override;
  void error(const spec::Span& span, const std::string& message) override;
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& p, const spec::Span&) const override { return p; }
  /// Resolves every requested input (after all outputs are declared); errors for unknown
  /// names and wrong sizes.
  std::vector<engine::SignalSlot> resolve();

  engine::SignalTable table;
  std::vector<std::string> errors;   ///< "file:line:col: message"

 private:
  struct Request { std::string signal; int size; spec::Span span; };
  const spec::Scene& scene_;
  std::vector<Request> requests_;
};

}  // namespace sp::network
