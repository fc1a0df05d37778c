#include "engine/io/report.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdio>
#include <memory>
#include <string_view>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/stat.h>
#include <zlib.h>

#include "engine/io/atomic_file.h"
#include "engine/io/report_assets.h"
#include "engine/io/report_info.h"

namespace sp::io {
namespace {

using json = nlohmann::ordered_json;

// The replay is resampled to this many frames per simulated second (it interpolates between).
constexpr double kReplayRate = 25.0;

struct Table {
  std::vector<std::string> names;
  std::vector<double> t;                 // column 0
  std::vector<std::vector<float>> cols;  // columns 1.. (cols[0] unused): chart data is float32
};

// Reads signals.csv (header row, then numbers) in chunks, into columns. A last row cut short
// (no newline after it: a file that was being written, or was cut) is dropped and *cut_row
// set; any other malformed row is an error. *exists is false when the file cannot be opened.
bool parse_csv_file(const std::string& path, Table* out, bool* cut_row, bool* exists, std::string* error) {
  *cut_row = false;
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  *exists = f != nullptr;
  if (!f) {
    *error = "cannot open " + path;
    return false;
  }
  bool header = false;
  size_t row = 0, ncols = 0;
  auto parse_header = [&](std::string_view h) {
    for (size_t a = 0;;) {
      const size_t b = h.find(',', a);
      out->names.emplace_back(h.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a));
      if (b == std::string_view::npos) break;
      a = b + 1;
    }
    header = true;
    ncols = out->names.size();
    out->cols.assign(ncols, {});
  };
  auto parse_row = [&](const char* p, const char* e) {
    size_t i = 0;   // values parsed
    while (i < ncols && p < e) {
      double v;
      const char* q = p;
      if (*q == '+') ++q;
      auto [end, ec] = std::from_chars(q, e, v);
      if (ec != std::errc() || end == q) break;
      if (i == 0) out->t.push_back(v);
      else out->cols[i].push_back(static_cast<float>(v));
      ++i;
      p = end;
      if (p < e && *p == ',' && i < ncols) ++p;
      else break;
    }
    if (i != ncols || p != e) {
      *error = "signals.csv: row " + std::to_string(row + 2) + " is not " + std::to_string(ncols) +
               " numbers separated by commas";
      return false;
    }
    ++row;
    return true;
  };
  std::string buf;
  std::vector<char> chunk(1 << 20);
  size_t n;
  while ((n = std::fread(chunk.data(), 1, chunk.size(), f.get())) > 0) {
    buf.append(chunk.data(), n);
    size_t start = 0, nl;
    while ((nl = buf.find('\n', start)) != std::string::npos) {
      const char* p = buf.data() + start;
      const char* e = buf.data() + nl;
      if (e > p && e[-1] == '\r') --e;
      start = nl + 1;
      if (!header) {
        parse_header(std::string_view(p, e - p));
        continue;
      }
      if (e == p) continue;
      if (!parse_row(p, e)) return false;
    }
    buf.erase(0, start);
  }
  if (!header) {
    if (buf.empty()) {
      *error = "signals.csv is empty";
      return false;
    }
    parse_header(buf);   // a header without a newline: no rows
    buf.clear();
  }
  if (out->names.empty() || out->names[0] != "t") {
    *error = "signals.csv: the first column is not t";
    return false;
  }
  if (!buf.empty()) *cut_row = true;
  return true;
}

// The alphabet of the page's base-85 text: printable ASCII without " \\ ' ` < > & $ %, so
// that the text needs no escaping in a JSON string or a script element (no "</").
constexpr char kB85[] = "!#()*+,-./0123456789:;=?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[]^_abcdefghijklmnopqrstuvwxyz{|}~";
static_assert(sizeof(kB85) == 86);

// Base 85: each 4 bytes (big-endian) as 5 digits; a last group of k < 4 bytes as k + 1 digits
// (zero-padded, as Ascii85 does). 25 % longer than the bytes (base64: 33 %).
std::string base85(const std::string& bytes) {
  std::string out;
  out.reserve(bytes.size() / 4 * 5 + 5);
  for (size_t i = 0; i < bytes.size(); i += 4) {
    const size_t k = std::min<size_t>(4, bytes.size() - i);
    uint32_t v = 0;
    for (size_t j = 0; j < 4; ++j) v = (v << 8) | (j < k ? uint8_t(bytes[i + j]) : 0u);
    char d[5];
    for (int j = 4; j >= 0; --j) d[j] = kB85[v % 85], v /= 85;
    out.append(d, k + 1);
  }
  return out;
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

// The page's numbers: one buffer of columns, each stored as little-endian words of width W
// (8: float64, 4: float32, 2: int16) and split into byte planes (every word's byte 0, then
// every byte 1, ...), so that deflate finds the runs that smooth signals have in their high
// bytes. Before that, float64 words are delta-coded (each minus the previous, modulo 2^64);
// float32 and int16 words are replaced by the zigzag-coded difference from the linear
// prediction 2 w[i-1] - w[i-2] (modulo 2^(8W)). Lossless: the page undoes it (common.js,
// unpack). The whole buffer is deflated (zlib) and base-85-encoded (base85).
class Packer {
 public:
  json add_f64(const std::vector<double>& v) {
    std::vector<uint64_t> w(v.size());
    for (size_t i = 0; i < v.size(); ++i) w[i] = std::bit_cast<uint64_t>(v[i]);
    return add(w, 8);
  }
  json add_f32(const std::vector<double>& v) {
    std::vector<uint64_t> w(v.size());
    for (size_t i = 0; i < v.size(); ++i) w[i] = std::bit_cast<uint32_t>(static_cast<float>(v[i]));
    return add(w, 4);
  }
  json add_f32(const std::vector<float>& v) {
    std::vector<uint64_t> w(v.size());
    for (size_t i = 0; i < v.size(); ++i) w[i] = std::bit_cast<uint32_t>(v[i]);
    return add(w, 4);
  }
  json add_i16(const std::vector<int16_t>& v) {
    std::vector<uint64_t> w(v.size());
    for (size_t i = 0; i < v.size(); ++i) w[i] = static_cast<uint16_t>(v[i]);
    return add(w, 2);
  }
  const std::string& bytes() const { return buf_; }

 private:
  json add(const std::vector<uint64_t>& w, int width) {
    const int bits = 8 * width;
    const uint64_t mask = width == 8 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;
    const size_t off = buf_.size(), n = w.size();
    buf_.resize(off + n * width);
    uint64_t p1 = 0, p2 = 0;
    for (size_t i = 0; i < n; ++i) {
      uint64_t d;
      if (width == 8) {
        d = w[i] - p1;
      } else {   // zigzag of the signed residual of the linear prediction, in `bits` bits
        uint64_t r = (w[i] - 2 * p1 + p2) & mask;
        const int64_t sr = (r >> (bits - 1)) ? int64_t(r) - int64_t(mask) - 1 : int64_t(r);
        d = ((uint64_t(sr) << 1) ^ uint64_t(sr >> 63)) & mask;
      }
      p2 = p1;
      p1 = w[i];
      for (int b = 0; b < width; ++b) buf_[off + b * n + i] = static_cast<char>((d >> (8 * b)) & 0xff);
    }
    return {{"off", off}, {"n", n}, {"w", width}};
  }
  std::string buf_;
};

std::string deflate_bytes(const std::string& in) {
  uLongf len = compressBound(in.size());
  std::string out(len, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &len, reinterpret_cast<const Bytef*>(in.data()), in.size(), 9) !=
      Z_OK)
    return {};
  out.resize(len);
  return out;
}

// int16 quantised over the column's range: value = lo + (q + 32767) * scale; q = -32768 is
// a missing value. Resolution (range / 65534) is 0.05 mm for a 3.5 m walk.
json q16(Packer& pk, const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!std::isfinite(lo)) lo = hi = 0.0;
  const double scale = hi > lo ? (hi - lo) / 65534.0 : 1.0;
  std::vector<int16_t> q(v.size(), -32768);
  for (size_t r = 0; r < v.size(); ++r)
    if (std::isfinite(v[r])) q[r] = static_cast<int16_t>(std::lround((v[r] - lo) / scale) - 32767);
  json j = pk.add_i16(q);
  j["lo"] = lo;
  j["scale"] = scale;
  return j;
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

// Columns the replay draws: link positions and orientations, CoP and support polygon, and
// each contact link's ground force and its centre of pressure (the force arrows).
bool replay_wants(const std::string& col, const json& bodies) {
  if (replay_only(col, bodies)) return true;
  const std::string base = col.substr(0, col.find('['));
  for (const auto& b : bodies) {
    const std::string bn = b.value("name", "");
    if (b.contains("links"))
      for (const auto& l : b["links"]) {
        const std::string ln = bn + "." + l.value("name", "");
        if (base == ln + ".force" || base == ln + ".cop") return true;
      }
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

// three.js, deflated and base-85-encoded once per process (a sweep writes many pages).
const std::string& three_packed() {
  static const std::string packed = base85(deflate_bytes(assets::kThreeJs));
  return packed;
}

// Fills the template's markers, in the order they appear, each searched after the previous
// insertion (so that text inside an inserted library is never taken for a marker). three.js
// and the replay's script only on a run page with something to replay.
std::string page(const std::string& kind, const std::string& title, const json& data, bool replay = false) {
  const bool run = kind == "run";
  const std::vector<std::pair<std::string, std::string>> parts = {
      {"__TITLE__", title},
      {"__UPLOT_CSS__", assets::kUplotCss},
      {"__PAGE_CSS__", assets::kPageCss},
      {"__THREE_JS__", replay ? three_packed() : ""},
      {"__DATA__", escape_script(data.dump())},
      {"__UPLOT_JS__", assets::kUplotJs},
      {"__COMMON_JS__", assets::kCommonJs},
      {"__REPLAY_JS__", replay ? assets::kReplayJs : ""},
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

namespace {

// A column the replay interpolates between rows (positions, orientations); the others (CoP,
// support polygon and count) are taken from the last row at or before the frame's time.
bool interpolated(const std::string& col) {
  const std::string base = col.substr(0, col.find('['));
  return ends_with(base, ".pos") || ends_with(base, ".quat");
}

// The replay's frames: kReplayRate per simulated second from the first row to the last (the
// last row is always a frame); all rows when they are sparser than that.
json replay_data(Packer& pk, const Table& tab, const json& bodies) {
  const std::vector<double>& t = tab.t;
  std::vector<double> ft;
  const double span = t.empty() ? 0.0 : t.back() - t.front();
  if (t.size() < 2 || span <= 0 || double(t.size() - 1) / span <= kReplayRate) {
    ft = t;
  } else {
    const size_t n = size_t(std::floor(span * kReplayRate));
    for (size_t k = 0; k <= n; ++k) ft.push_back(t.front() + double(k) / kReplayRate);
    if (ft.back() < t.back()) ft.push_back(t.back());
  }
  // For each frame: row r with t[r] <= ft < t[r+1], and the weight of row r+1.
  std::vector<size_t> row(ft.size());
  std::vector<double> w(ft.size(), 0.0);
  for (size_t k = 0, r = 0; k < ft.size(); ++k) {
    while (r + 1 < t.size() && t[r + 1] <= ft[k]) ++r;
    row[k] = r;
    if (r + 1 < t.size() && t[r + 1] > t[r]) w[k] = (ft[k] - t[r]) / (t[r + 1] - t[r]);
  }
  json cols = json::object();
  for (size_t c = 1; c < tab.names.size(); ++c) {
    if (!replay_wants(tab.names[c], bodies)) continue;
    const std::vector<float>& v = tab.cols[c];
    const bool lerp = interpolated(tab.names[c]);
    std::vector<double> fv(ft.size());
    for (size_t k = 0; k < ft.size(); ++k) {
      const size_t r = row[k];
      fv[k] = lerp && w[k] > 0 ? double(v[r]) + w[k] * (double(v[r + 1]) - double(v[r])) : double(v[r]);
    }
    cols[tab.names[c]] = q16(pk, fv);
  }
  return {{"t", pk.add_f64(ft)}, {"rows", ft.size()}, {"rate", kReplayRate}, {"cols", cols}};
}

// True when the manifest's bodies have a recorded link position: the page has a replay.
bool has_link_positions(const Table& tab, const json& bodies) {
  for (const auto& b : bodies) {
    const std::string bn = b.value("name", "");
    if (!b.contains("links")) continue;
    for (const auto& l : b["links"]) {
      const std::string col = bn + "." + l.value("name", "") + ".pos[0]";
      if (std::find(tab.names.begin(), tab.names.end(), col) != tab.names.end()) return true;
    }
  }
  return false;
}

}  // namespace

// The DATA object of a run's page (docs/report.md, "Size and storage").
static bool make_run_data(const std::string& run_dir, json* out, bool* replay, std::string* error,
                          bool with_replay = true) {
  if (!have_libraries(error)) return false;
  json manifest, metrics;
  json notes = json::array();   // what the page must say about missing or cut files
  if (!read_json(run_dir + "/manifest.json", &manifest, error, true)) return false;
  const bool have_manifest = manifest.is_object();
  if (!have_manifest) manifest = json::object();
  if (!read_json(run_dir + "/metrics.json", &metrics, error, true)) return false;
  Table tab;
  bool cut_row = false, have_csv = false;
  std::string csv_error;
  const bool csv_ok = parse_csv_file(run_dir + "/signals.csv", &tab, &cut_row, &have_csv, &csv_error);
  if (have_csv && !csv_ok) {
    *error = run_dir + "/" + csv_error;
    return false;
  }
  if (!have_manifest && !have_csv) {
    *error = run_dir + " has neither manifest.json nor signals.csv (is it a run directory?)";
    return false;
  }
  if (!have_manifest)
    notes.push_back("manifest.json is missing: the outcome, the experiment's figures, events, units and bodies are "
                    "not known (default figures, units from the signals' names, no replay)");
  if (!have_csv) {
    tab = Table{};
    tab.names = {"t"};
    tab.cols = {{}};
    notes.push_back("signals.csv is missing: no figures and no replay");
  }
  const size_t rows = tab.t.size();
  json state = {{"manifest", have_manifest}, {"signals", have_csv}, {"cut_row", cut_row}, {"truncated", false}};
  if (cut_row) notes.push_back("the last row of signals.csv is cut short (the file was cut or is still being written); it is not shown");
  if (have_csv && manifest.contains("recorded_rows") && manifest["recorded_rows"].is_number()) {
    const auto recorded = manifest["recorded_rows"].get<long long>();
    state["recorded_rows"] = recorded;
    if (static_cast<long long>(rows) < recorded) {
      state["truncated"] = true;
      notes.push_back("signals.csv holds " + std::to_string(rows) + " of the " + std::to_string(recorded) +
                      " rows the run recorded: the file is truncated");
    }
  }
  if (have_csv && (cut_row || state["truncated"].get<bool>())) state["truncated"] = true;
  const json bodies = manifest.contains("bodies") ? manifest["bodies"] : json::array();
  json report = manifest.contains("report") ? manifest["report"] : json::object();
  if (!report.contains("units")) {   // a run directory written before the manifest had "report"
    json units = json::object();
    for (const auto& n : tab.names) units[n] = n == "t" ? "s" : signal_unit(n);
    report["units"] = units;
  }
  Packer pk;
  json data;
  json shown = manifest;
  shown.erase("report");   // it is DATA.report (the page shows the two together)
  data["manifest"] = shown;
  data["metrics"] = metrics;
  data["report"] = report;
  data["rows"] = rows;
  data["state"] = state;
  data["notes"] = notes;
  data["t"] = pk.add_f64(tab.t);
  json series = json::object();
  for (size_t c = 1; c < tab.names.size(); ++c)
    if (!replay_only(tab.names[c], bodies)) series[tab.names[c]] = pk.add_f32(tab.cols[c]);
  data["series"] = series;
  *replay = with_replay && rows > 0 && has_link_positions(tab, bodies);
  data["replay"] = *replay ? replay_data(pk, tab, bodies) : json(nullptr);
  const std::string packed = deflate_bytes(pk.bytes());
  if (packed.empty() && !pk.bytes().empty()) {
    *error = "could not compress the data of " + run_dir;
    return false;
  }
  data["blob"] = base85(packed);
  data["blob_len"] = packed.size();
  data["blob_bytes"] = pk.bytes().size();
  data["dir"] = run_dir;
  *out = std::move(data);
  return true;
}

bool make_html_report(const std::string& run_dir, std::string* html, std::string* error) {
  json data;
  bool replay = false;
  if (!make_run_data(run_dir, &data, &replay, error)) return false;
  const json& m = data["manifest"];
  const std::string title = m.contains("experiment") ? m["experiment"].value("name", "run") : "run";
  *html = page("run", "stylephase: " + title, data, replay);
  return true;
}

bool make_overlay_report(const std::vector<std::string>& run_dirs, std::string* html, std::string* error) {
  json runs = json::array();
  for (const auto& d : run_dirs) {
    json data;
    bool replay = false;
    // the overlay compares figures; each run's own page has its replay
    if (!make_run_data(d, &data, &replay, error, false)) return false;
    runs.push_back(std::move(data));
  }
  json data = {{"overlay", true}, {"runs", runs}};
  *html = page("run", "stylephase: " + std::to_string(run_dirs.size()) + " runs compared", data, false);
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
      const bool have_manifest = read_json(dir + "/" + sub + "/manifest.json", &m, &e2, true) && m.is_object();
      struct stat st;
      if (!have_manifest && ::stat((dir + "/" + sub + "/signals.csv").c_str(), &st) == 0) {
        row["manifest_missing"] = true;   // a partial page: signals without a manifest
        point_dirs->push_back(dir + "/" + sub);
        row["report"] = sub + "/report.html";
      }
      if (have_manifest) {
        if (!row.contains("outcome")) row["outcome"] = m.value("outcome", "");
        if (!row.contains("complete")) row["complete"] = m.value("complete", false);
        row["outcome_text"] = m.value("outcome_text", "");
        if (m.contains("stop_reason")) row["stop_reason"] = m["stop_reason"];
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
               {"points", rows},
               {"dir", dir},
               {"compare", point_dirs->size() >= 2 && point_dirs->size() <= kMaxOverlaidPoints ? json("compare.html")
                                                                                                 : json(nullptr)}};
  *html = page("sweep", "stylephase sweep: " + dir, data);
  return true;
}

}  // namespace sp::io
