// Names and references: unique entity names, deferred checks of signal references and of
// coupling ends (once every body and node is known), unused overrides and sweep values.
#include <map>

#include "dsl/check/checker_impl.h"
#include "dsl/source/source_registry.h"
#include "dsl/source/suggest.h"
#include "dsl/units/units.h"

namespace sp::dsl {

namespace {
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == '.') out.emplace_back();
    else out.back() += c;
  }
  return out;
}
// Body-level signal names the physics publishes (engine/sensors/body_signals.cc, docs/physics.md).
const std::vector<std::string> kLinkSignals = {"angle", "velocity", "torque", "pos", "quat",
                                               "linvel", "angvel", "force", "cop", "fz"};
const std::vector<std::string> kBaseSignals = {"height", "pos", "rpy", "quat", "linvel", "angvel"};
const std::vector<std::string> kJointsSignals = {"angle", "velocity", "torque"};
const std::vector<std::string> kBodySignals = {"cop", "cop_heading", "torque_total", "com", "mass", "contact_force"};
const std::vector<std::string> kSupportSignals = {"count", "polygon", "area", "margin"};
bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }
}  // namespace

bool Checker::claim(const std::string& n, const spec::Span& at, const std::string& what) {
  auto [it, fresh] = entities_.emplace(n, at);
  if (fresh) return true;
  diags_.error(at, "duplicate name '" + n + "' (" + what + ")", {"first defined at " + at_text(it->second, at)});
  return false;
}

void Checker::want_signal(const std::string& n, const spec::Span& at, bool entity_ok) {
  refs_.push_back({n, at, entity_ok, false});
}

void Checker::want_link(const std::string& n, const spec::Span& at) { refs_.push_back({n, at, false, true}); }

std::string Checker::span_text(const spec::Span& s) const {
  auto src = find_source(s.file);
  if (!src || !s.valid()) return {};
  std::string out;
  for (int l = s.line; l <= s.end_line && l <= static_cast<int>(src->line_starts.size()); ++l) {
    std::string line = src->line(l);
    size_t b = l == s.line ? static_cast<size_t>(s.col - 1) : 0;
    size_t e = l == s.end_line ? static_cast<size_t>(s.end_col) : line.size();
    if (b > line.size()) b = line.size();
    if (e > line.size()) e = line.size();
    if (!out.empty()) out += " ";
    if (e > b) out += line.substr(b, e - b);
  }
  return out;
}

// The contact signals exist only where the run computes contact forces: with the spring-damper
// ground, on bodies (and links) with contact points (engine/sensors/body_signals.cc).
void Checker::contact_signal(const spec::Body& body, const std::string& member, const std::string& signal,
                             const spec::Span& at) {
  static const std::vector<std::string> body_level = {"cop", "cop_heading", "contact_force"};
  static const std::vector<std::string> link_level = {"force", "fz", "cop"};
  const int li = body.find_link(member);
  const bool on_link = li >= 0 && has(link_level, signal);
  const spec::Point* point = nullptr;
  for (const auto& l : body.links)
    for (const auto& p : l.points)
      if (p.name == member && li < 0) point = &p;
  if (!(member == "support" || (signal.empty() && has(body_level, member)) || on_link || point)) return;
  const std::string name = body.name + "." + member + (signal.empty() ? "" : "." + signal);
  if (point && !point->contact) {
    diags_.error(at, "'" + member + "' is a `point`, not a `contact` point: only contact points publish '" + name + "'",
                 {"declare it as `contact " + member + " = [x, y, z] m` to get its ground-contact force"});
    return;
  }
  bool any = false;
  for (const auto& l : body.links)
    for (const auto& p : l.points) any = any || p.contact;
  if (scene_.ground.model != spec::Ground::Model::SpringDamper) {
    diags_.error(at, "'" + name + "' is published only with the spring-damper ground, and this scene's ground is " +
                         (scene_.ground.model == spec::Ground::Model::None ? "none" : "bullet"),
                 {scene_.ground.model == spec::Ground::Model::None ? "a scene without a `ground` block has no ground; add `ground { model = spring_damper; ... }`"
                                                                   : "Bullet's own collision reports no contact forces; use `model = spring_damper`"});
  } else if (on_link) {
    bool mine = false;
    for (const auto& p : body.links[li].points) mine = mine || p.contact;
    if (!mine)
      diags_.error(at, "link '" + member + "' of body '" + body.name + "' has no contact points, so it publishes no '" + signal + "'",
                   {"add `contact name = [x, y, z] m` to the link"});
  } else if (!any) {
    diags_.error(at, "body '" + body.name + "' has no contact points, so it publishes no '" + name + "'",
                 {"add `contact name = [x, y, z] m` to a link"});
  }
}

void Checker::check_signals() {
  std::vector<std::string> entity_names;
  for (const auto& b : scene_.bodies) entity_names.push_back(b.name);
  for (const auto& [k, _] : outputs_) entity_names.push_back(k);
  for (const auto& r : refs_) {
    if (diags_.full()) return;
    std::string n = r.name;
    size_t br = n.find('[');
    if (br != std::string::npos) n = n.substr(0, br);
    auto parts = split(n);
    if (failed_bodies_.count(parts[0])) continue;   // its URDF's errors are reported
    const spec::Body* body = scene_.find_body(parts[0]);
    if (body) {
      if (parts.size() == 1) {
        if (!r.entity_ok) diags_.error(r.span, "'" + parts[0] + "' is a body; name one of its signals, e.g. " + parts[0] + ".base.height");
        continue;
      }
      const std::string& p1 = parts[1];
      std::vector<std::string> members = {"base", "joints", "support", "*"};
      members.insert(members.end(), kBodySignals.begin(), kBodySignals.end());
      std::vector<std::string> points;
      for (const auto& l : body->links) {
        members.push_back(l.name);
        for (const auto& p : l.points) {
          members.push_back(p.name);
          points.push_back(p.name);
        }
      }
      const std::vector<std::string>* allowed = nullptr;
      if (p1 == "*") continue;
      if (p1 == "base") allowed = &kBaseSignals;
      else if (p1 == "joints") allowed = &kJointsSignals;
      else if (p1 == "support") allowed = &kSupportSignals;
      else if (has(kBodySignals, p1)) {
        if (parts.size() > 2) diags_.error(r.span, "'" + parts[0] + "." + p1 + "' has no member '" + parts[2] + "'");
        else contact_signal(*body, p1, "", r.span);
        continue;
      } else if (body->find_link(p1) >= 0) allowed = &kLinkSignals;
      else if (has(points, p1)) {
        static const std::vector<std::string> force = {"force"};
        allowed = &force;
      } else {
        diags_.error(r.span, "body '" + parts[0] + "' has no link, joint or point '" + p1 + "'", did_you_mean(p1, members));
        continue;
      }
      if (parts.size() != 3) {
        diags_.error(r.span, "'" + parts[0] + "." + p1 + "' needs one of: " +
                                 [&] {
                                   std::string s;
                                   for (const auto& a : *allowed) s += (s.empty() ? "" : ", ") + a;
                                   return s;
                                 }());
        continue;
      }
      if (parts[2] != "*" && !has(*allowed, parts[2])) {
        diags_.error(r.span, "unknown signal '" + parts[2] + "' of '" + parts[0] + "." + p1 + "'", did_you_mean(parts[2], *allowed));
        continue;
      }
      if (parts[2] != "*") contact_signal(*body, p1, parts[2], r.span);
      continue;
    }
    auto it = outputs_.find(parts[0]);
    if (it != outputs_.end()) {
      if (parts.size() == 1) {
        if (!r.entity_ok) diags_.error(r.span, "'" + parts[0] + "' has outputs; name one, e.g. " + parts[0] + "." +
                                                   (it->second.empty() ? std::string("phase") : it->second[0]));
        continue;
      }
      if (parts.size() > 2) {
        diags_.error(r.span, "'" + parts[0] + "." + parts[1] + "' has no member '" + parts[2] + "'");
        continue;
      }
      if (parts[1] != "*" && !it->second.empty() && !has(it->second, parts[1]))
        diags_.error(r.span, "'" + parts[0] + "' has no output '" + parts[1] + "'", did_you_mean(parts[1], it->second));
      continue;
    }
    diags_.error(r.span, "unknown name '" + parts[0] + "'" + (parts.size() > 1 ? " in '" + r.name + "'" : ""),
                 did_you_mean(parts[0], entity_names));
  }
  for (const auto& lr : link_refs_) {
    if (diags_.full()) return;
    auto parts = split(lr.name);
    auto& c = scene_.couplings[lr.coupling];
    if (failed_bodies_.count(parts[0])) continue;
    const spec::Body* body = scene_.find_body(parts[0]);
    if (!body) {
      std::vector<std::string> names;
      for (const auto& b : scene_.bodies) names.push_back(b.name);
      diags_.error(lr.span, "unknown body '" + parts[0] + "'", did_you_mean(parts[0], names));
      continue;
    }
    if (parts.size() > 3) {
      diags_.error(lr.span, "expected body.link or body.link.point, not '" + lr.name + "'");
      continue;
    }
    int li = body->find_link(parts[1]);
    if (li < 0) {
      std::vector<std::string> names;
      for (const auto& l : body->links) names.push_back(l.name);
      diags_.error(lr.span, "body '" + parts[0] + "' has no link '" + parts[1] + "'", did_you_mean(parts[1], names));
      continue;
    }
    const auto& link = body->links[li];
    (lr.side_a ? c.body_a : c.body_b) = parts[0];
    (lr.side_a ? c.link_a : c.link_b) = parts[1];
    if (parts.size() == 3) {
      bool found = false;
      std::vector<std::string> names;
      for (const auto& p : link.points) {
        names.push_back(p.name);
        if (p.name == parts[2]) {
          (lr.side_a ? c.point_a : c.point_b) = p.pos;
          found = true;
        }
      }
      if (!found)
        diags_.error(lr.span, "link '" + parts[1] + "' of body '" + parts[0] + "' has no point '" + parts[2] + "'",
                     did_you_mean(parts[2], names));
    }
  }
}

void Checker::check_overrides_and_sweeps() {
  std::vector<std::string> names;
  for (const auto& [k, _] : settables_) names.push_back(k);
  for (const auto& [k, o] : overrides_) {
    if (o.used) continue;
    diags_.error(o.span, "--set: unknown parameter '" + k + "'", did_you_mean(k, names));
  }
  for (const auto& sw : sweeps_) {
    auto it = settables_.find(sw.path);
    if (it == settables_.end()) {
      diags_.error(sw.span, "cannot sweep '" + sw.path + "': not a parameter", did_you_mean(sw.path, names));
      continue;
    }
    if (!it->second.dim) continue;
    // One error per sweep and unit: `[1 m, 2 m, 3 m]` for a gain is one mistake, not three.
    std::map<std::string, std::vector<const QVal*>> wrong;   // unit -> values
    std::vector<std::string> order;
    for (const auto& v : sw.values) {
      if (v.zero || v.any_dim || v.dim == *it->second.dim) continue;
      auto& list = wrong[dim_text(v.dim)];
      if (list.empty()) order.push_back(dim_text(v.dim));
      list.push_back(&v);
    }
    for (const auto& unit : order) {
      const auto& list = wrong[unit];
      std::vector<std::string> notes;
      if (list.size() == 2) notes.push_back("so is the other value in " + unit);
      if (list.size() > 2) notes.push_back("so are the other " + std::to_string(list.size() - 1) + " values in " + unit);
      diags_.error(list[0]->span, "sweep value for '" + sw.path + "': expected " + dim_text(*it->second.dim) + ", got " + unit,
                   notes);
    }
  }
}

}  // namespace sp::dsl
