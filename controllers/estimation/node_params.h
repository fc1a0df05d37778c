// Reading a node's checked parameters in an estimator factory: defaults for absent ones,
// errors at the parameter's source span for bad ones (collected, the run does not start).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "controllers/pattern/observation_model.h"
#include "engine/plugin/node.h"

namespace sp::estimation {

class NodeParams {
 public:
  NodeParams(const spec::Node& n, engine::BuildContext& ctx) : n_(n), ctx_(ctx) {}
  /// A constant number (SI) or `fallback` when absent; a time-varying value is an error.
  double number(const std::string& key, double fallback);
  /// A boolean or `fallback` when absent.
  bool flag(const std::string& key, bool fallback);
  /// A required signal name.
  std::string signal(const std::string& key);
  /// A string, empty when absent.
  std::string string(const std::string& key);
  /// The diagonal of a 2 x 2 matrix or a 2-vector, when present.
  std::optional<std::array<double, 2>> diagonal2(const std::string& key);
  /// The pattern model named by parameter `key` (a pattern_model node), loaded once.
  std::shared_ptr<const pattern::ObservationModel> model(const std::string& key);
  /// Reports an error at the parameter (or the node) span.
  void fail(const std::string& key, const std::string& message);
  /// False once any error was reported through this object.
  bool ok() const { return ok_; }

 private:
  const spec::Node& n_;
  engine::BuildContext& ctx_;
  bool ok_ = true;
};

}  // namespace sp::estimation
