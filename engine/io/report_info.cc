#include "engine/io/report_info.h"

#include <algorithm>
#include <cmath>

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
                       {"to", std::isfinite(m.to) ? json(m.to) : json(nullptr)}});   // null: to the end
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
    bodies.push_back({{"name", b.name}, {"contacts", contacts}});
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
