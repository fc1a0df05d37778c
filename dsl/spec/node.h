// Sensors, estimators, controllers and pattern models: named nodes of a kind whose
// parameters the checker validates against a registered schema (dsl/spec/schema.h).
#pragma once

#include "dsl/spec/value.h"

namespace sp::spec {

struct Node {
  enum class Category { Model, Sensor, Estimator, Controller };
  Category category = Category::Controller;
  std::string kind;   ///< schema name, e.g. "pd", "cop_phase", "style_phase_em", "pattern_model"
  std::string name;   ///< unique in the scene; outputs are "name.output"
  std::map<std::string, Value> params;
  Span span;

  const Value* param(const std::string& key) const {
    auto it = params.find(key);
    return it == params.end() ? nullptr : &it->second;
  }
};

}  // namespace sp::spec
