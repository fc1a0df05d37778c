// Built-in schemas of the physics area: the node kinds the world implements itself
// (engine/world/actuator_compile.cc). Owned by that area; see dsl/spec/schema.h.
#include "dsl/spec/schema.h"

namespace sp::spec {
namespace {

ParamSchema param(std::string name, Value::Kind kind, Dim dim, bool required, std::string doc) {
  return make_param(std::move(name), kind, dim, required, std::move(doc));
}

ParamSchema number(std::string name, Dim dim, std::optional<double> fallback, std::string doc) {
  ParamSchema p = param(std::move(name), Value::Kind::Expr, dim, !fallback, std::move(doc));
  if (fallback) {
    Value v;
    v.expr = Expr::constant(*fallback);
    v.dim = dim;
    p.fallback = v;
  }
  p.min = 0.0;
  return p;
}

ParamSchema joints_param() {
  ParamSchema p = param("joints", Value::Kind::SignalList, dims::none, false,
                        "joint names of the body, or `all` (every revolute and prismatic joint, in body order)");
  Value all;
  all.kind = Value::Kind::SignalList;
  all.list = {"all"};
  p.fallback = all;
  return p;
}

}  // namespace

void register_physics_schemas(SchemaRegistry& reg) {
  NodeSchema pd;
  pd.kind = "pd";
  pd.category = Node::Category::Controller;
  pd.doc = "PD servo u = kp (target - q) - kd qdot on a group of joints (paper Eq. 15), with stabilised damping; "
           "the torques are published as <body>.joints.torque";
  pd.params = {
      param("body", Value::Kind::String, dims::none, true, "the body whose joints are driven"),
      joints_param(),
      param("target", Value::Kind::Signal, dims::none, false,
            "reference joint positions, one per joint [rad or m]; absent: hold the initial positions"),
      number("kp", dims::stiffness_rot, std::nullopt, "stiffness [N m/rad]"),
      number("kd", dims::damping_rot, std::nullopt, "damping [N m s/rad]"),
      number("effort_limit", dims::torque, 0.0, "max |torque| of this servo per joint [N m]; 0 = unlimited"),
  };
  reg.add(pd);

  NodeSchema jt;
  jt.kind = "joint_torque";
  jt.category = Node::Category::Controller;
  jt.doc = "joint torques taken directly from a signal (one per joint), limited by the joints' effort_limit";
  jt.params = {
      param("body", Value::Kind::String, dims::none, true, "the body whose joints are driven"),
      joints_param(),
      param("torque", Value::Kind::Signal, dims::none, true, "torques, one per joint [N m or N]"),
  };
  reg.add(jt);
}

}  // namespace sp::spec
