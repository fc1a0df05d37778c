// Reading an oscillator's scene parameters with errors at their source locations.
#pragma once

#include <string>
#include <vector>

#include "dsl/spec/network.h"
#include "engine/plugin/node.h"

namespace sp::network {

/// Reads parameters of one spec::Oscillator; every problem is reported once to ctx.error.
class ParamReader {
 public:
  ParamReader(const spec::Oscillator& osc, engine::BuildContext& ctx) : osc_(osc), ctx_(ctx) {}

  /// A constant number (an error if it varies in time); `fallback` when absent.
  double number(const std::string& key, double fallback) const;
  /// An expression (constant, schedule, time/signal expression); `fallback` when absent.
  spec::Expr expr(const std::string& key, double fallback) const;
  /// A vector of numbers (a Vector value, or one number repeated `n` times); empty if absent.
  std::vector<double> vector(const std::string& key, int n) const;
  /// A matrix (rows x cols, row-major); empty if absent or of the wrong shape (reported).
  std::vector<double> matrix(const std::string& key, int rows, int cols) const;
  /// A signal name (a Signal or String value); empty if absent.
  std::string signal(const std::string& key) const;
  bool has(const std::string& key) const { return osc_.params.count(key) != 0; }
  /// Reports an error at the parameter's location (or the oscillator's).
  void error(const std::string& key, const std::string& message) const;
  /// Reports parameters not in `known` as errors (typos).
  void reject_unknown(const std::vector<std::string>& known) const;

 private:
  const spec::Oscillator& osc_;
  engine::BuildContext& ctx_;
  const spec::Value* find(const std::string& key) const;
};

}  // namespace sp::network
