// Reading a node's checked parameters inside a node factory: constants, strings, signal
// names, vectors, each with a default, reporting scene errors at the parameter's span.
#pragma once

#include <string>
#include <vector>

#include "engine/plugin/node.h"

namespace sp::walking {

/// Reads parameters of one node; every error names the node and goes to ctx at a span.
class NodeParams {
 public:
  NodeParams(const spec::Node& node, engine::BuildContext& ctx) : node_(node), ctx_(ctx) {}
  /// A constant number (SI); `fallback` when absent; an error if it varies in time.
  double number(const std::string& key, double fallback);
  /// A string or signal name; `fallback` when absent.
  std::string text(const std::string& key, const std::string& fallback = "");
  /// A required string or signal name; an error when absent.
  std::string required_text(const std::string& key);
  /// A vector of numbers (a single number is a vector of one); `fallback` when absent.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback = {});
  /// The span of a parameter (the node's span when absent).
  const spec::Span& span(const std::string& key) const;
  /// Reports an error at the parameter's span, prefixed with the node's kind and name.
  void error(const std::string& key, const std::string& message);
  /// False once any error was reported through this reader.
  bool ok() const { return ok_; }
  const spec::Node& node() const { return node_; }
  engine::BuildContext& ctx() { return ctx_; }

 private:
  const spec::Node& node_;
  engine::BuildContext& ctx_;
  bool ok_ = true;
};

/// Names and initial positions of a body's 1-DOF joints, in the order of its joint
/// signals (spec link order; a joint without a name takes its link's name).
struct BodyJoints {
  std::vector<std::string> names;
  std::vector<double> initial;
};

/// The joints of body `name`; false (and an error at the parameter) when there is no such body.
bool body_joints(NodeParams& p, const std::string& key, BodyJoints* out);

}  // namespace sp::walking
