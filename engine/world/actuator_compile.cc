#include "engine/world/actuator_compile.h"

#include <cmath>

namespace sp::world {
namespace {

const spec::Span& span_of(const spec::Node& n, const char* key) {
  const spec::Value* v = n.param(key);
  return v && v->span.valid() ? v->span : n.span;
}

// The body a node acts on; -1 (with an error) when missing or unknown.
int node_body(const spec::Node& n, const WorldModel& m, engine::BuildContext& ctx) {
  const spec::Value* v = n.param("body");
  if (!v || v->str.empty()) {
    ctx.error(n.span, n.kind + " '" + n.name + "': parameter 'body' is required");
    return -1;
  }
  const int b = m.find_body(v->str);
  if (b < 0) ctx.error(span_of(n, "body"), n.kind + " '" + n.name + "': no body named '" + v->str + "'");
  return b;
}

// Joint indices named by `joints` (a list of names, or `all`); false after errors.
bool node_joints(const spec::Node& n, const BodyModel& b, engine::BuildContext& ctx, std::vector<int>& out) {
  const spec::Value* v = n.param("joints");
  std::vector<std::string> names;
  if (v) names = v->kind == spec::Value::Kind::SignalList ? v->list : std::vector<std::string>{v->str};
  if (names.empty() || (names.size() == 1 && (names[0] == "all" || names[0].empty()))) {
    for (size_t i = 0; i < b.joints.size(); ++i) out.push_back(static_cast<int>(i));
    if (out.empty()) ctx.error(n.span, n.kind + " '" + n.name + "': body '" + b.name + "' has no 1-DOF joints");
    return !out.empty();
  }
  bool ok = true;
  for (const std::string& name : names) {
    int found = -1;
    for (size_t i = 0; i < b.joints.size(); ++i)
      if (b.joints[i].name == name) found = static_cast<int>(i);
    if (found < 0) {
      ctx.error(span_of(n, "joints"), n.kind + " '" + n.name + "': body '" + b.name + "' has no revolute or prismatic joint '" + name + "'");
      ok = false;
    }
    out.push_back(found);
  }
  return ok;
}

// A constant, finite, non-negative number parameter; `fallback` when absent.
bool constant_param(const spec::Node& n, const char* key, double fallback, engine::BuildContext& ctx, double& out) {
  const spec::Value* v = n.param(key);
  out = v ? v->number() : fallback;
  if (!std::isfinite(out) || out < 0) {
    ctx.error(span_of(n, key), n.kind + " '" + n.name + "': '" + key + "' must be a constant >= 0");
    return false;
  }
  return true;
}

}  // namespace

bool compile_pd(const spec::Node& n, WorldModel& m, engine::BuildContext& ctx) {
  PdGroup g;
  g.name = n.name;
  g.body = node_body(n, m, ctx);
  if (g.body < 0) return false;
  const BodyModel& b = m.bodies[g.body];
  bool ok = node_joints(n, b, ctx, g.joints);
  ok = constant_param(n, "kp", 0.0, ctx, g.kp) && ok;
  ok = constant_param(n, "kd", 0.0, ctx, g.kd) && ok;
  ok = constant_param(n, "effort_limit", 0.0, ctx, g.effort_limit) && ok;
  if (!ok) return false;
  const spec::Value* t = n.param("target");
  if (t && !t->str.empty()) {
    g.target = ctx.input(t->str, static_cast<int>(g.joints.size()), span_of(n, "target"));
  } else {
    for (int j : g.joints) g.hold.push_back(b.joints[j].initial);
  }
  m.pd.push_back(std::move(g));
  return true;
}

bool compile_joint_torque(const spec::Node& n, WorldModel& m, engine::BuildContext& ctx) {
  TorqueGroup g;
  g.name = n.name;
  g.body = node_body(n, m, ctx);
  if (g.body < 0) return false;
  if (!node_joints(n, m.bodies[g.body], ctx, g.joints)) return false;
  const spec::Value* t = n.param("torque");
  if (!t || t->str.empty()) {
    ctx.error(n.span, "joint_torque '" + n.name + "': parameter 'torque' (a signal) is required");
    return false;
  }
  g.torque = ctx.input(t->str, static_cast<int>(g.joints.size()), span_of(n, "torque"));
  m.torques.push_back(std::move(g));
  return true;
}

}  // namespace sp::world
