#include "engine/io/report_info.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace sp::io {
namespace {

using json = nlohmann::ordered_json;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_event_param(const std::string& name) {
  return name == "t_on" || name == "start" || ends_with(name, "_at") || ends_with(name, "_start");
}

void add_events(json& events, const std::string& entity, const std::map<std::string, spec::Value>& params,
                double duration) {
  for (const auto& [name, v] : params) {
    if (!is_event_param(name) || v.dim != spec::dims::time) continue;
    std::vector<double> times;
    if (v.kind == spec::Value::Kind::Vector) times = v.numbers;
    else if (v.kind == spec::Value::Kind::Expr && v.expr.is_const()) times.push_back(v.expr.value);
    for (size_t i = 0; i < times.size(); ++i) {
      if (!std::isfinite(times[i]) || times[i] <= 0.0 || times[i] >= duration) continue;
      std::string label = entity + "." + name + (times.size() > 1 ? "[" + std::to_string(i) + "]" : "");
      events.push_back({{"t", times[i]}, {"label", label}});
    }
  }
}

json vec3(const spec::Vec3& v) { return json::array({v[0], v[1], v[2]}); }

// The unit of an expression over recorded signals, from the signals' units: "" when it cannot
// be told (a product of two signals, a sum of different units, a signal of unknown unit).
std::string expr_unit(const spec::Expr& e) {
  using Op = spec::Expr::Op;
  auto constant = [](const spec::Expr& x) {
    std::function<bool(const spec::Expr&)> c = [&](const spec::Expr& y) {
      if (y.op == Op::Const) return true;
      if (y.op == Op::Signal || y.op == Op::Time || y.op == Op::Local) return false;
      for (const auto& a : y.args)
        if (!c(a)) return false;
      return y.op != Op::Piecewise && y.op != Op::Steps && y.op != Op::Latch;
    };
    return c(x);
  };
  switch (e.op) {
    case Op::Const: return "1";
    case Op::Time: return "s";
    case Op::Signal: return signal_unit(e.name);
    case Op::Neg: return e.args.empty() ? "" : expr_unit(e.args[0]);
    case Op::Add:
    case Op::Sub: {
      if (e.args.size() != 2) return "";
      // a constant added to a quantity takes its unit (the checker made the units agree)
      if (constant(e.args[0])) return expr_unit(e.args[1]);
      if (constant(e.args[1])) return expr_unit(e.args[0]);
      const std::string a = expr_unit(e.args[0]), b = expr_unit(e.args[1]);
      return a == b ? a : "";
    }
    case Op::Mul:
    case Op::Div: {
      if (e.args.size() != 2) return "";
      if (constant(e.args[1])) return expr_unit(e.args[0]);
      if (e.op == Op::Mul && constant(e.args[0])) return expr_unit(e.args[1]);
      const std::string a = expr_unit(e.args[0]), b = expr_unit(e.args[1]);
      if (a == "1") return e.op == Op::Mul ? b : "";
      if (b == "1") return a;
      return "";
    }
    case Op::Call: {
      if (e.name == "abs" || e.name == "wrap" || e.name == "min" || e.name == "max" || e.name == "clamp")
        return e.args.empty() ? "" : expr_unit(e.args[0]);
      if (e.name == "sign" || e.name == "sin" || e.name == "cos" || e.name == "tanh") return "1";
      if (constant(e)) return "1";
      return "";
    }
    case Op::Lt: case Op::Le: case Op::Gt: case Op::Ge: case Op::Eq: case Op::Ne:
    case Op::And: case Op::Or: case Op::Not: case Op::Latch:
      return "1";
    default: return "";
  }
}

// The unit of a metric: its quantity's, times s for an integral.
std::string metric_unit(const spec::Metric& m) {
  const std::string u = expr_unit(m.expr);
  if (m.reducer != "integral" || u.empty()) return u;
  return u == "1" ? "s" : u + " s";
}

}  // namespace

std::string signal_unit(const std::string& column) {
  std::string n = column.substr(0, column.find('['));
  auto has = [&](const std::string& suffix) { return n == suffix || ends_with(n, "." + suffix); };
  // Body signals (engine/sensors/body_signals.cc) and the network's oscillators and styles.
  if (has("phase") || has("phase_pred") || has("angle") || has("rpy") || has("joints.angle")) return "rad";
  if (has("omega") || has("angvel")) return "rad/s";
  if (has("linvel")) return "m/s";
  if (has("velocity")) return "rad/s";   // joint velocities (revolute joints)
  if (has("torque") || has("torque_total")) return "N m";
  if (has("force") || has("fz") || has("contact_force")) return "N";
  if (has("support.area")) return "m^2";
  if (has("pos") || has("height") || has("com") || has("cop") || has("cop_heading") || has("support.polygon") ||
      has("support.margin"))
    return "m";
  if (has("mass")) return "kg";
  if (has("quat") || has("support.count") || has("style") || has("w") || has("error")) return "1";
  return "";
}

json report_info(const spec::Scene& sc, const std::vector<Recorder::Column>& columns) {
  json info;
  json figures = json::array();
  for (const auto& f : sc.experiment.figures)
    figures.push_back({{"name", f.name},
                       {"title", f.title.empty() ? f.name : f.title},
                       {"signals", f.signals},
                       {"differences", f.differences}});
  info["figures"] = figures;
  json metrics = json::array();
  for (const auto& m : sc.experiment.metrics)
    metrics.push_back({{"name", m.name},
                       {"reducer", m.reducer},
                       {"from", m.from},
                       {"to", std::isfinite(m.to) ? json(m.to) : json(nullptr)},   // null: to the end
                       {"unit", metric_unit(m)}});
  info["metrics"] = metrics;
  json events = json::array();
  for (const auto& n : sc.nodes) add_events(events, n.name, n.params, sc.experiment.duration);
  for (const auto& o : sc.network.oscillators) add_events(events, o.name, o.params, sc.experiment.duration);
  std::vector<json> sorted(events.begin(), events.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const json& a, const json& b) { return a["t"] < b["t"]; });
  info["events"] = sorted;
  json units = json::object();
  units["t"] = "s";
  for (const auto& c : columns) units[c.name] = signal_unit(c.name);
  info["units"] = units;
  json bodies = json::array();
  for (const auto& b : sc.bodies) {
    json contacts = json::array();
    for (const auto& l : b.links)
      for (const auto& p : l.points)
        if (p.contact) contacts.push_back({{"link", l.name}, {"pos", vec3(p.pos)}});
    // Each link's origin in the zero pose, in the base frame (link frames are parallel to it
    // there): the replay places a coupling's point on a link without a recorded orientation
    // by the rotation that takes this pose's limb segment to the recorded one.
    json rest = json::object();
    for (size_t i = 0; i < b.links.size(); ++i) {
      spec::Vec3 at{0, 0, 0};
      for (int j = int(i), hops = 0; j >= 0 && b.links[j].parent >= 0 && hops <= int(b.links.size());
           j = b.links[j].parent, ++hops)
        for (int k = 0; k < 3; ++k) at[k] += b.links[j].origin[k];
      rest[b.links[i].name] = vec3(at);
    }
    // The links' collision shapes (link frame; capsules and cylinders along z): the replay's volumes.
    json shapes = json::array();
    for (const auto& l : b.links) {
      using K = spec::Shape::Kind;
      const K k = l.shape.kind;
      if (k == K::None) continue;
      shapes.push_back({{"link", l.name},
                        {"kind", k == K::Box ? "box" : k == K::Capsule ? "capsule" : k == K::Sphere ? "sphere" : "cylinder"},
                        {"size", vec3(l.shape.size)},
                        {"radius", l.shape.radius},
                        {"length", l.shape.length},
                        {"offset", vec3(l.shape_offset)}});
    }
    bodies.push_back({{"name", b.name}, {"contacts", contacts}, {"rest", rest}, {"shapes", shapes}});
  }
  info["bodies"] = bodies;
  json couplings = json::array();
  for (const auto& c : sc.couplings)
    couplings.push_back({{"name", c.name},
                         {"a", {{"body", c.body_a}, {"link", c.link_a}, {"point", vec3(c.point_a)}}},
                         {"b", {{"body", c.body_b}, {"link", c.link_b}, {"point", vec3(c.point_b)}}}});
  info["couplings"] = couplings;
  // PD servos' references: element i of `target` is the reference of the servo's i-th joint.
  json refs = json::array();
  for (const auto& n : sc.nodes) {
    const spec::Value* target = n.param("target");
    const spec::Value* body = n.param("body");
    if (n.kind != "pd" || !target || !body || target->str.empty()) continue;
    const spec::Body* b = sc.find_body(body->str);
    if (!b) continue;
    std::vector<std::string> all;   // the body's 1-DOF joints in link order (B.joints.angle)
    for (const auto& l : b->links)
      if (l.parent >= 0 && (l.joint.type == spec::Joint::Type::Revolute || l.joint.type == spec::Joint::Type::Prismatic))
        all.push_back(l.joint.name.empty() ? l.name : l.joint.name);
    const spec::Value* jv = n.param("joints");
    std::vector<std::string> joints;
    if (jv) joints = jv->kind == spec::Value::Kind::SignalList ? jv->list : std::vector<std::string>{jv->str};
    if (joints.empty() || (joints.size() == 1 && (joints[0] == "all" || joints[0].empty()))) joints = all;
    json js = json::array();
    for (const auto& j : joints) {
      auto it = std::find(all.begin(), all.end(), j);
      js.push_back({{"name", j}, {"index", it == all.end() ? json(nullptr) : json(it - all.begin())}});
    }
    refs.push_back({{"node", n.name}, {"body", b->name}, {"target", target->str}, {"joints", js}});
  }
  info["references"] = refs;
  info["ground_z"] = sc.ground.height;
  return info;
}

}  // namespace sp::io
