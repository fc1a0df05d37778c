#include "engine/io/report.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>

#include "engine/io/atomic_file.h"
#include "engine/io/report_assets.h"
#include "engine/io/report_info.h"

namespace sp::io {
namespace {

using json = nlohmann::ordered_json;

// The replay draws at most this many frames per simulated second (interpolating between).
constexpr double kReplayRate = 50.0;

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
};

// Parses signals.csv (header row, then numbers) into columns.
bool parse_csv(const std::string& text, Table* out, std::string* error) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.empty()) {
    *error = "signals.csv is empty";
    return false;
  }
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) out->names.push_back(c);
  }
  if (out->names.empty() || out->names[0] != "t") {
    *error = "signals.csv: the first column is not t";
    return false;
  }
  out->cols.assign(out->names.size(), {});
  size_t row = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    size_t i = 0;
    for (; i < out->cols.size(); ++i) {
      char* end = nullptr;
      double v = std::strtod(p, &end);
      if (end == p) break;
      out->cols[i].push_back(v);
      p = end;
      if (*p == ',') ++p;
      else break;
    }
    if (i + 1 != out->cols.size() || *p != '\0') {
      *error = "signals.csv: row " + std::to_string(row + 2) + " is not " + std::to_string(out->cols.size()) +
               " numbers separated by commas";
      return false;
    }
    ++row;
  }
  return true;
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= uint8_t(bytes[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

template <typename T>
void put_le(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

std::string f64_b64(const std::vector<double>& v) {
  std::string s;
  for (double x : v) put_le(s, x);
  return base64(s);
}

std::string f32_b64(const std::vector<double>& v) {
  std::string s;
  for (double x : v) put_le(s, static_cast<float>(x));
  return base64(s);
}

// int16 quantised over the column's range: value = lo + (q + 32767) * scale; q = -32768 is
// a missing value. Resolution (range / 65534) is 0.05 mm for a 3.5 m walk.
json q16(const std::vector<double>& v, size_t stride) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t r = 0; r < v.size(); r += stride)
    if (std::isfinite(v[r])) lo = std::min(lo, v[r]), hi = std::max(hi, v[r]);
  if (!std::isfinite(lo)) lo = hi = 0.0;
  const double scale = hi > lo ? (hi - lo) / 65534.0 : 1.0;
  std::string s;
  for (size_t r = 0; r < v.size(); r += stride) {
    int16_t q = -32768;
    if (std::isfinite(v[r])) q = static_cast<int16_t>(std::lround((v[r] - lo) / scale) - 32767);
    put_le(s, q);
  }
  return {{"lo", lo}, {"scale", scale}, {"q", base64(s)}};
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A column of a body's link position or orientation or of its support polygon: the
// replay's data, not a chart's.
bool replay_only(const std::string& col, const json& bodies) {
  const std::string base = col.substr(0, col.find('['));
  for (const auto& b : bodies) {
    const std::string bn = b.value("name", "");
    if (base.rfind(bn + ".", 0) != 0) continue;
    for (const auto& l : b["links"]) {
      const std::string ln = bn + "." + l.value("name", "");
      if (l.value("name", "") == "base") continue;   // robot.base.pos is a body signal (charted)
      if (base == ln + ".pos" || base == ln + ".quat") return true;
    }
    if (base == bn + ".support.polygon") return true;   // geometry: drawn on the ground, not charted
  }
  return false;
}

// Columns the replay draws: link positions and orientations, CoP and support polygon.
bool replay_wants(const std::string& col, const json& bodies) {
  if (replay_only(col, bodies)) return true;
  const std::string base = col.substr(0, col.find('['));
  for (const auto& b : bodies) {
    const std::string bn = b.value("name", "");
    if (base == bn + ".cop" || base == bn + ".support.polygon" || base == bn + ".support.count" ||
        base == bn + ".base.pos")
      return true;
  }
  return false;
}

std::string escape_script(std::string s) {
  // "</" inside JSON strings would end the script element.
  for (size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

bool have_libraries(std::string* error) {
  if (assets::kHaveLibraries) return true;
  *error = "this build has no report libraries (engine/io/report/node_modules): run tools/setup.sh, which runs "
           "`npm ci` there, and build again";
  return false;
}

// Fills the template's markers, in the order they appear, each searched after the previous
// insertion (so that text inside an inserted library is never taken for a marker).
std::string page(const std::string& kind, const std::string& title, const json& data) {
  const bool run = kind == "run";
  const std::vector<std::pair<std::string, std::string>> parts = {
      {"__TITLE__", title},
      {"__UPLOT_CSS__", assets::kUplotCss},
      {"__PAGE_CSS__", assets::kPageCss},
      {"__THREE_JS__", run ? assets::kThreeJs : ""},
      {"__DATA__", escape_script(data.dump())},
      {"__UPLOT_JS__", assets::kUplotJs},
      {"__COMMON_JS__", assets::kCommonJs},
      {"__REPLAY_JS__", run ? assets::kReplayJs : ""},
      {"__PAGE_JS__", run ? assets::kPageJs : assets::kSweepJs}};
  const std::string tpl = assets::kPageHtml;
  std::string html;
  size_t from = 0;
  for (const auto& [key, value] : parts) {
    const size_t p = tpl.find(key, from);
    if (p == std::string::npos) continue;
    html.append(tpl, from, p - from);
    html += value;
    from = p + key.size();
  }
  html.append(tpl, from, std::string::npos);
  return html;
}

bool read_json(const std::string& path, json* out, std::string* error, bool optional = false) {
  std::string text;
  if (!read_file(path, &text, error)) {
    if (!optional) return false;
    *out = json(nullptr);
    return true;
  }
  *out = json::parse(text, nullptr, false);
  if (out->is_discarded()) {
    *error = path + " is not valid JSON";
    return false;
  }
  return true;
}

}  // namespace

bool make_html_report(const std::string& run_dir, std::string* html, std::string* error) {
  if (!have_libraries(error)) return false;
  json manifest, metrics;
  if (!read_json(run_dir + "/manifest.json", &manifest, error)) return false;
  if (!read_json(run_dir + "/metrics.json", &metrics, error, true)) return false;
  std::string csv;
  if (!read_file(run_dir + "/signals.csv", &csv, error)) return false;
  Table tab;
  if (!parse_csv(csv, &tab, error)) {
    *error = run_dir + "/" + *error;
    return false;
  }
  const json bodies = manifest.contains("bodies") ? manifest["bodies"] : json::array();
  json report = manifest.contains("report") ? manifest["report"] : json::object();
  if (!report.contains("units")) {   // a run directory written before the manifest had "report"
    json units = json::object();
    for (const auto& n : tab.names) units[n] = n == "t" ? "s" : signal_unit(n);
    report["units"] = units;
  }
  const std::vector<double>& t = tab.cols[0];
  json data;
  data["manifest"] = manifest;
  data["metrics"] = metrics;
  data["report"] = report;
  data["rows"] = t.size();
  data["t"] = f64_b64(t);
  json series = json::object();
  for (size_t c = 1; c < tab.names.size(); ++c)
    if (!replay_only(tab.names[c], bodies)) series[tab.names[c]] = f32_b64(tab.cols[c]);
  data["series"] = series;
  // The replay: every stride-th row, so that it holds at most kReplayRate frames per second.
  const double dt = t.size() > 1 ? (t.back() - t.front()) / double(t.size() - 1) : 1.0;
  const size_t stride = dt > 0 && dt < 1.0 / kReplayRate ? size_t(std::floor(1.0 / (kReplayRate * dt))) : 1;
  std::vector<double> rt;
  for (size_t r = 0; r < t.size(); r += stride) rt.push_back(t[r]);
  json replay = {{"t", f64_b64(rt)}, {"rows", rt.size()}, {"cols", json::object()}};
  for (size_t c = 1; c < tab.names.size(); ++c)
    if (replay_wants(tab.names[c], bodies)) replay["cols"][tab.names[c]] = q16(tab.cols[c], stride);
  data["replay"] = replay;
  const std::string title = manifest.contains("experiment") ? manifest["experiment"].value("name", "run") : "run";
  *html = page("run", "stylephase: " + title, data);
  return true;
}

bool is_sweep_dir(const std::string& dir) {
  struct stat st;
  return ::stat((dir + "/sweep.json").c_str(), &st) == 0;
}

bool make_sweep_report(const std::string& dir, std::string* html, std::vector<std::string>* point_dirs,
                       std::string* error) {
  if (!have_libraries(error)) return false;
  json sweep;
  if (!read_json(dir + "/sweep.json", &sweep, error)) return false;
  // Two formats: {"scene", "swept", "points": [...]} and (older) a bare array of points.
  json points = sweep.is_array() ? sweep : sweep.value("points", json::array());
  if (!points.is_array()) {
    *error = dir + "/sweep.json: \"points\" is not a list";
    return false;
  }
  json rows = json::array();
  for (const auto& p : points) {
    json row = p;
    const std::string sub = p.value("dir", "");
    if (!sub.empty()) {
      json m;
      std::string e2;
      if (read_json(dir + "/" + sub + "/manifest.json", &m, &e2, true) && m.is_object()) {
        if (!row.contains("outcome")) row["outcome"] = m.value("outcome", "");
        if (!row.contains("complete")) row["complete"] = m.value("complete", false);
        row["outcome_text"] = m.value("outcome_text", "");
        if (m.contains("stopped_at")) row["stopped_at"] = m["stopped_at"];
        // Where the data ends and the metrics' windows, so that the page can tell a window
        // the run did not reach from a metric without a value.
        row["end"] = m.contains("stopped_at") ? m["stopped_at"] : m["experiment"].value("duration", json(nullptr));
        if (m.contains("report") && m["report"].contains("metrics")) row["windows"] = m["report"]["metrics"];
        point_dirs->push_back(dir + "/" + sub);
        row["report"] = sub + "/report.html";
      }
      if (!row.contains("metrics")) {
        json mj;
        if (read_json(dir + "/" + sub + "/metrics.json", &mj, &e2, true) && mj.is_object()) row["metrics"] = mj;
      }
    }
    rows.push_back(row);
  }
  json data = {{"scene", sweep.is_object() ? sweep.value("scene", "") : ""},
               {"swept", sweep.is_object() ? sweep.value("swept", json::array()) : json::array()},
               {"points", rows}};
  *html = page("sweep", "stylephase sweep: " + dir, data);
  return true;
}

}  // namespace sp::io
