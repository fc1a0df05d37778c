// Reading a node's checked parameters inside a node factory (estimators, pattern generators,
// walking controllers): constants, flags, strings and signal names, vectors, each with a
// default, every error reported at the parameter's source span (the node's when the parameter
// is absent) and prefixed with the node's kind and name. Errors are collected by the build
// context; the run does not start.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/plugin/node.h"

namespace sp::controllers {

/// Reads parameters of one node; every error names the node and goes to ctx at a span.
class NodeParams {
 public:
  /// How a message about one parameter is worded after "kind 'name': ". The two are the
  /// scene errors the areas have always given, kept so that no message changes.
  enum class Wording {
    /// The message as given ("'rate' must be a constant number": number, numbers and text
    /// name the key themselves); a one-element vector reads as a number. Walking
    /// controllers and pattern generators.
    Plain,
    /// The key first ("rate: expected a number", "rate: must be a constant number"; flag
    /// and diagonal2 are worded for this); a number must be a scalar. Estimators.
    Keyed,
  };

  NodeParams(const spec::Node& node, engine::BuildContext& ctx, Wording wording = Wording::Plain)
      : node_(node), ctx_(ctx), wording_(wording) {}

  /// The parameter's value, null when absent.
  const spec::Value* value(const std::string& key) const { return node_.param(key); }
  /// The span of a parameter (the node's span when absent or without a location).
  const spec::Span& span(const std::string& key) const;

  /// A constant number (SI); `fallback` when absent; an error if it is not a number or
  /// varies in time.
  double number(const std::string& key, double fallback);
  /// A vector of numbers (a matrix row-major; a single number is a vector of one);
  /// `fallback` when absent.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback = {});
  /// The diagonal of a 2 x 2 matrix or a 2-vector, when present.
  std::optional<std::array<double, 2>> diagonal2(const std::string& key);
  /// A boolean or `fallback` when absent.
  bool flag(const std::string& key, bool fallback);

  /// A string or signal name (a list of one name is that name); `fallback` when absent; an
  /// error for any other kind of value.
  std::string text(const std::string& key, const std::string& fallback = "");
  /// A required string or signal name: an error at the parameter ("parameter 'key' is
  /// required") when it is empty and no error was reported before.
  std::string required_text(const std::string& key);
  /// A required signal (or model) name: absent or empty is an error at the node
  /// ("missing parameter 'key'").
  std::string signal(const std::string& key);
  /// The parameter's string whatever its kind, empty when absent; never an error.
  std::string string(const std::string& key) const;

  /// Reports an error at the parameter's span, worded as the reader's Wording says.
  void error(const std::string& key, const std::string& message);
  /// Marks the reader failed after an error reported elsewhere (e.g. by a model loader).
  void failed() { ok_ = false; }
  /// False once any error was reported through this reader.
  bool ok() const { return ok_; }
  const spec::Node& node() const { return node_; }
  engine::BuildContext& ctx() { return ctx_; }

 private:
  const spec::Node& node_;
  engine::BuildContext& ctx_;
  Wording wording_;
  bool ok_ = true;
};

}  // namespace sp::controllers
