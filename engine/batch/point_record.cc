#include "engine/batch/point_record.h"

#include <nlohmann/json.hpp>

#include "engine/io/atomic_file.h"

namespace sp::batch {
namespace {

using json = nlohmann::ordered_json;

json num_or_null(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json params_json(const PointRecord& r) {
  json p = json::object();
  for (const auto& v : r.params) p[v.name] = {{"value", num_or_null(v.si)}, {"text", v.text}};
  return p;
}

// The metrics in `names` order (a point without a metric lists it as null); with no names,
// the point's own metrics in its order.
json metrics_json(const PointRecord& r, const std::vector<std::string>* names) {
  json m = json::object();
  if (!names) {
    for (const auto& [k, v] : r.metrics) m[k] = num_or_null(v);
    return m;
  }
  for (const auto& n : *names) {
    std::optional<double> v;
    for (const auto& [k, x] : r.metrics)
      if (k == n) v = x;
    m[n] = num_or_null(v);
  }
  return m;
}

json record_json(const PointRecord& r, const std::vector<std::string>* names) {
  return {{"point", r.point},
          {"dir", r.dir},
          {"params", params_json(r)},
          {"outcome", r.outcome},
          {"complete", r.complete},
          {"error", r.error ? json(*r.error) : json(nullptr)},
          {"metrics", metrics_json(r, names)}};
}

// A number as JSON writes it (shortest text that reads back to the same double).
std::string num_text(const std::optional<double>& v) { return v ? json(*v).dump() : std::string(); }

}  // namespace

std::string point_json(const PointRecord& r) {
  json j = record_json(r, nullptr);
  j["inputs_sha256"] = r.inputs_sha256;
  j["wall_s"] = r.wall_s;
  j["max_rss_mb"] = r.max_rss_mb;
  return j.dump(2) + "\n";
}

bool read_point_json(const std::string& path, PointRecord* r, std::string* error) {
  std::string text;
  if (!io::read_file(path, &text, error)) return false;
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    *error = path + ": not a point record";
    return false;
  }
  try {
    r->point = j.at("point").get<long>();
    r->dir = j.at("dir").get<std::string>();
    r->params.clear();
    for (const auto& [k, v] : j.at("params").items()) {
      SweptValue s;
      s.name = k;
      s.text = v.at("text").get<std::string>();
      if (v.at("value").is_number()) s.si = v.at("value").get<double>();
      r->params.push_back(std::move(s));
    }
    r->outcome = j.at("outcome").get<std::string>();
    r->complete = j.at("complete").get<bool>();
    r->error.reset();
    if (j.at("error").is_string()) r->error = j.at("error").get<std::string>();
    r->metrics.clear();
    for (const auto& [k, v] : j.at("metrics").items())
      r->metrics.emplace_back(k, v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt);
    r->inputs_sha256 = j.at("inputs_sha256").get<std::string>();
    r->wall_s = j.value("wall_s", 0.0);
    r->max_rss_mb = j.value("max_rss_mb", 0.0);
  } catch (const json::exception& e) {
    *error = path + ": not a point record (" + e.what() + ")";
    return false;
  }
  return true;
}

std::string sweep_json(const SweepHeader& h, const std::vector<PointRecord>& points) {
  json pts = json::array();
  for (const auto& p : points) pts.push_back(record_json(p, &h.metrics));
  json j = {{"scene", h.scene}, {"scene_sha256", h.scene_sha256}, {"swept", h.swept}, {"points", pts}};
  return j.dump(2) + "\n";
}

std::string sweep_csv(const SweepHeader& h, const std::vector<PointRecord>& points) {
  std::string out = "point";
  for (size_t i = 0; i < h.swept.size(); ++i) {
    out += "," + h.swept[i];
    if (i < h.units.size() && !h.units[i].empty()) out += " [" + h.units[i] + "]";
  }
  out += ",outcome,complete";
  for (const auto& m : h.metrics) out += "," + m;
  out += "\n";
  for (const auto& p : points) {
    out += std::to_string(p.point);
    for (const auto& name : h.swept) {
      std::optional<double> v;
      for (const auto& s : p.params)
        if (s.name == name) v = s.si;
      out += "," + num_text(v);
    }
    out += "," + p.outcome + (p.complete ? ",true" : ",false");
    for (const auto& m : h.metrics) {
      std::optional<double> v;
      for (const auto& [k, x] : p.metrics)
        if (k == m) v = x;
      out += "," + num_text(v);
    }
    out += "\n";
  }
  return out;
}

}  // namespace sp::batch
