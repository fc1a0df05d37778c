// A fixed schema registry for front-end tests, so they do not change when the other areas
// add parameters to the built-in kinds.
#pragma once

#include "dsl/spec/schema.h"

namespace sp::dsl::testing {

/// pd (controller), cop_phase (estimator), pattern_model (model), phase (oscillator).
inline const spec::SchemaRegistry& test_schemas() {
  static const spec::SchemaRegistry reg = [] {
    using spec::NodeSchema;
    using spec::ParamSchema;
    using VK = spec::Value::Kind;
    namespace d = spec::dims;
    spec::SchemaRegistry r;
    NodeSchema pd{"pd", spec::Node::Category::Controller, false, {}, {{"tau", -1, "joint torques"}}, "PD control"};
    pd.params.push_back(ParamSchema{"kp", VK::Expr, d::stiffness_rot, true, std::nullopt, 0.0, std::nullopt, false, "stiffness"});
    pd.params.push_back(ParamSchema{"kd", VK::Expr, d::damping_rot, false, std::nullopt, 0.0, std::nullopt, true, "damping"});
    pd.params.push_back(ParamSchema{"body", VK::String, {}, false, std::nullopt, std::nullopt, std::nullopt, false, "body"});
    pd.params.push_back(ParamSchema{"joints", VK::SignalList, {}, false, std::nullopt, std::nullopt, std::nullopt, false, ""});
    pd.params.push_back(ParamSchema{"target", VK::Signal, {}, false, std::nullopt, std::nullopt, std::nullopt, false, ""});
    r.add(pd);
    NodeSchema cop{"cop_phase", spec::Node::Category::Estimator, false, {}, {{"phase", 1, ""}, {"amplitude", 1, ""}}, ""};
    cop.params.push_back(ParamSchema{"signal", VK::Signal, {}, true, std::nullopt, std::nullopt, std::nullopt, false, ""});
    spec::Value two_pi;
    two_pi.expr = spec::Expr::constant(6.283185307179586);
    two_pi.dim = d::frequency;
    cop.params.push_back(ParamSchema{"omega", VK::Expr, d::frequency, false, two_pi, 0.0, std::nullopt, false, ""});
    cop.params.push_back(ParamSchema{"cutoff", VK::Expr, d::frequency, false, std::nullopt, 0.0, 1000.0, false, ""});
    cop.params.push_back(ParamSchema{"bands", VK::Vector, d::frequency, false, std::nullopt, std::nullopt, std::nullopt, false, ""});
    r.add(cop);
    NodeSchema model{"pattern_model", spec::Node::Category::Model, false, {}, {}, ""};
    model.params.push_back(ParamSchema{"file", VK::String, {}, true, std::nullopt, std::nullopt, std::nullopt, false, ""});
    model.params.push_back(ParamSchema{"Q", VK::Matrix, {}, false, std::nullopt, std::nullopt, std::nullopt, false, ""});
    r.add(model);
    NodeSchema phase{"phase", spec::Node::Category::Controller, true, {}, {}, "phase oscillator"};
    phase.params.push_back(ParamSchema{"omega", VK::Expr, d::frequency, true, std::nullopt, std::nullopt, std::nullopt, true, ""});
    phase.params.push_back(ParamSchema{"initial", VK::Expr, {}, false, std::nullopt, std::nullopt, std::nullopt, false, ""});
    r.add(phase);
    return r;
  }();
  return reg;
}

}  // namespace sp::dsl::testing
