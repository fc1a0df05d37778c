#include "controllers/pattern/model_file.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/io/atomic_file.h"

namespace sp::pattern {
namespace {

using json = nlohmann::ordered_json;  // keeps key order, so files round-trip byte for byte

std::vector<double> to_vec(const Eigen::MatrixXd& m) {  // column-major
  return std::vector<double>(m.data(), m.data() + m.size());
}

// Largest magnitude accepted in a model's arrays: the values are angles in rad and styles
// of order one; anything near this is a damaged or foreign file, and would overflow the
// estimators' sums of squares into infinities.
constexpr double kMaxModelValue = 1e6;

// Reads a numeric array of exactly n finite values, |v| <= kMaxModelValue, from j[key];
// throws a message.
std::vector<double> numbers(const json& j, const char* key, size_t n) {
  if (!j.contains(key) || !j[key].is_array()) throw std::runtime_error(std::string("missing array '") + key + "'");
  const json& a = j[key];
  if (a.size() != n)
    throw std::runtime_error(std::string("array '") + key + "' has " + std::to_string(a.size()) +
                             " values, expected " + std::to_string(n));
  std::vector<double> v;
  v.reserve(n);
  for (const auto& x : a) {
    if (!x.is_number()) throw std::runtime_error(std::string("array '") + key + "' holds a non-number");
    double d = x.get<double>();
    if (!std::isfinite(d)) throw std::runtime_error(std::string("array '") + key + "' holds a non-finite value");
    if (std::abs(d) > kMaxModelValue)
      throw std::runtime_error(std::string("array '") + key + "' holds " + std::to_string(d) +
                               " (magnitude above 1e6: not a model of angles in rad)");
    v.push_back(d);
  }
  return v;
}

// A positive integer of at most `max` (read as 64 bits, so 2^32 + 6 does not wrap to 6).
int positive_int(const json& j, const char* key, int64_t max = 1 << 24) {
  if (!j.contains(key) || !j[key].is_number_integer())
    throw std::runtime_error(std::string("missing or non-integer '") + key + "'");
  if (j[key].is_number_unsigned() ? (j[key].get<uint64_t>() == 0 || j[key].get<uint64_t>() > static_cast<uint64_t>(max))
                                  : (j[key].get<int64_t>() <= 0 || j[key].get<int64_t>() > max))
    throw std::runtime_error(std::string("'") + key + "' = " + j[key].dump() + " is out of range (1 to " +
                             std::to_string(max) + ")");
  return static_cast<int>(j[key].get<int64_t>());
}

std::shared_ptr<const LearnedModel> from_json(const json& j) {
  ModelInfo info;
  if (!j.contains("columns") || !j["columns"].is_array()) throw std::runtime_error("missing 'columns'");
  for (const auto& c : j["columns"]) info.columns.push_back(c.get<std::string>());
  const int D = positive_int(j, "channels"), J = positive_int(j, "styles");
  const int C = positive_int(j, "samples"), S = positive_int(j, "sequences");
  if (static_cast<int>(info.columns.size()) != D)
    throw std::runtime_error("'columns' has " + std::to_string(info.columns.size()) + " names but 'channels' is " + std::to_string(D));
  info.units = j.value("units", "");
  if (info.units != "rad") throw std::runtime_error("units '" + info.units + "' (expected rad)");
  info.samples = C;
  info.mean_removed = j.value("mean_removed", false);
  info.phase_origin = j.value("phase_origin", "");
  info.energy_kept = j.value("energy_kept", 0.0);
  std::vector<double> e = numbers(j, "energy", j.contains("energy") ? j["energy"].size() : 0);
  info.energy = Eigen::Map<Eigen::VectorXd>(e.data(), e.size());
  std::vector<double> sv = numbers(j, "singular_values", e.size());
  info.singular_values = Eigen::Map<Eigen::VectorXd>(sv.data(), sv.size());
  info.provenance_json = j.contains("provenance") ? j["provenance"].dump() : "{}";
  std::vector<double> ph = numbers(j, "phases", C);
  Eigen::VectorXd phases = Eigen::Map<Eigen::VectorXd>(ph.data(), C);
  for (int c = 0; c < C; ++c)
    if (ph[c] < 0 || ph[c] >= 2 * std::numbers::pi || (c > 0 && !(ph[c] > ph[c - 1])))
      throw std::runtime_error("'phases' must increase strictly within [0, 2 pi); value " + std::to_string(c + 1) +
                               " is " + std::to_string(ph[c]));
  if (!j.contains("bases") || !j["bases"].is_array() || static_cast<int>(j["bases"].size()) != J)
    throw std::runtime_error("'bases' must hold " + std::to_string(J) + " entries");
  std::vector<GpBasis> bases;
  for (int k = 0; k < J; ++k) {
    const json& b = j["bases"][k];
    GpHyper h{b.value("b1", -1.0), b.value("b2", -1.0), b.value("b3", -1.0)};
    if (!(h.b1 > 0 && h.b2 > 0 && h.b3 > 0 && std::isfinite(h.b1 + h.b2 + h.b3)))
      throw std::runtime_error("basis " + std::to_string(k + 1) + ": hyperparameters must be positive");
    std::vector<double> v = numbers(b, "values", static_cast<size_t>(C) * D);
    GpBasis g;
    if (!g.fit(phases, Eigen::Map<Eigen::MatrixXd>(v.data(), C, D), h))
      throw std::runtime_error("basis " + std::to_string(k + 1) + ": Gram matrix not positive definite");
    info.log_ml.push_back(b.value("log_ml", 0.0));
    bases.push_back(std::move(g));
  }
  std::vector<double> w = numbers(j, "training_styles", static_cast<size_t>(S) * J);
  Eigen::MatrixXd styles = Eigen::Map<Eigen::MatrixXd>(w.data(), S, J);
  int table = j.value("table_points", 1024);
  if (table < 4 || table > (1 << 20)) throw std::runtime_error("'table_points' out of range");
  return std::make_shared<const LearnedModel>(std::move(info), std::move(bases), std::move(styles), table);
}

}  // namespace

uint64_t fnv1a64(std::string_view bytes) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string serialize_model(const LearnedModel& m) {
  const ModelInfo& info = m.info();
  json j;  // metadata first, arrays last, in this order
  j["format"] = kModelMagic;
  j["version"] = kModelFormatVersion;
  j["columns"] = info.columns;
  j["units"] = info.units;
  j["channels"] = m.channels();
  j["styles"] = m.styles();
  j["samples"] = info.samples;
  j["sequences"] = m.training_styles().rows();
  j["mean_removed"] = info.mean_removed;
  j["phase_origin"] = info.phase_origin;
  j["energy_kept"] = info.energy_kept;
  j["energy"] = std::vector<double>(info.energy.data(), info.energy.data() + info.energy.size());
  j["singular_values"] = std::vector<double>(info.singular_values.data(),
                                             info.singular_values.data() + info.singular_values.size());
  j["kernel"] = "k(z_p, z_q) = b1 exp(-b2/2 |z_p - z_q|^2) + delta_pq / b3, z = (cos phi, sin phi)";
  j["table_points"] = m.table_points();
  j["provenance"] = json::parse(info.provenance_json.empty() ? "{}" : info.provenance_json,
                                                  nullptr, false);
  const auto& bases = m.gp_bases();
  j["phases"] = to_vec(bases.at(0).phases());
  j["layout"] = "values: C x D column-major (row c = phase c); training_styles: S x J column-major";
  json jb = json::array();
  for (size_t k = 0; k < bases.size(); ++k) {
    const GpHyper& h = bases[k].hyper();
    jb.push_back({{"b1", h.b1}, {"b2", h.b2}, {"b3", h.b3},
                  {"log_ml", k < info.log_ml.size() ? info.log_ml[k] : 0.0},
                  {"values", to_vec(bases[k].values())}});
  }
  j["bases"] = jb;
  j["training_styles"] = to_vec(m.training_styles());
  // One top-level key per line, each value compact: readable metadata, compact arrays.
  std::string payload = "{\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    payload += (first ? " " : ",\n ") + json(it.key()).dump() + ": " + it.value().dump();
    first = false;
  }
  payload += "\n}\n";
  char head[128];
  std::snprintf(head, sizeof head, "%s %d\npayload %zu fnv1a64 %016" PRIx64 "\n", kModelMagic,
                kModelFormatVersion, payload.size(), fnv1a64(payload));
  return head + payload;
}

std::shared_ptr<const LearnedModel> parse_model(const std::string& text, const std::string& path,
                                                std::string* error) {
  auto fail = [&](const std::string& m) -> std::shared_ptr<const LearnedModel> {
    *error = path + ": " + m;
    return nullptr;
  };
  size_t nl1 = text.find('\n');
  std::string line1 = text.substr(0, nl1);
  std::istringstream l1(line1);
  std::string magic;
  int version = 0;
  l1 >> magic >> version;
  if (magic != kModelMagic)
    return fail("not a stylephase pattern model (the first line should start with '" +
                std::string(kModelMagic) + "')");
  if (version != kModelFormatVersion)
    return fail("model format version " + std::to_string(version) + " is not supported (this build reads version " +
                std::to_string(kModelFormatVersion) + "); re-learn it with `stylephase learn`");
  if (nl1 == std::string::npos) return fail("truncated after the first line");
  size_t nl2 = text.find('\n', nl1 + 1);
  if (nl2 == std::string::npos) return fail("truncated in the checksum line");
  std::istringstream l2(text.substr(nl1 + 1, nl2 - nl1 - 1));
  std::string kw, algo, hex;
  size_t length = 0;
  if (!(l2 >> kw >> length >> algo >> hex) || kw != "payload" || algo != "fnv1a64")
    return fail("line 2 should read 'payload <bytes> fnv1a64 <checksum>'");
  std::string payload = text.substr(nl2 + 1);
  if (payload.size() < length)
    return fail("truncated: " + std::to_string(payload.size()) + " of " + std::to_string(length) + " payload bytes");
  if (payload.size() > length)
    return fail(std::to_string(payload.size() - length) + " bytes of unexpected data after the payload");
  char want[32];
  std::snprintf(want, sizeof want, "%016" PRIx64, fnv1a64(payload));
  if (hex != want) return fail("corrupt: checksum " + std::string(want) + " does not match the stored " + hex);
  json j = json::parse(payload, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("corrupt: the payload is not valid JSON");
  try {
    return from_json(j);
  } catch (const std::exception& e) {
    return fail(std::string("invalid model: ") + e.what());
  }
}

bool save_model(const LearnedModel& m, const std::string& path, std::string* error) {
  std::string why;
  if (io::write_file_atomic(path, serialize_model(m), &why)) return true;
  *error = path + ": cannot write the model file: " + why;
  return false;
}

std::shared_ptr<const LearnedModel> load_model(const std::string& path, std::string* error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *error = path + ": cannot open the model file";
    return nullptr;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_model(ss.str(), path, error);
}

std::shared_ptr<const LearnedModel> load_model_cached(const std::string& path, std::string* error) {
  namespace fs = std::filesystem;
  struct Entry {
    fs::file_time_type mtime;
    uintmax_t size = 0;
    std::shared_ptr<const LearnedModel> model;
  };
  static std::mutex mu;
  static std::map<std::string, Entry> cache;
  std::error_code ec;
  fs::path canon = fs::canonical(path, ec);
  if (ec) {
    *error = path + ": cannot open the model file (" + ec.message() + ")";
    return nullptr;
  }
  auto mtime = fs::last_write_time(canon, ec);
  auto size = fs::file_size(canon, ec);
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(canon.string());
  if (it != cache.end() && it->second.mtime == mtime && it->second.size == size) return it->second.model;
  auto m = load_model(path, error);
  if (m) cache[canon.string()] = {mtime, size, m};
  return m;
}

bool check_model_columns(const ObservationModel& m, const std::vector<std::string>& expected,
                         const std::string& model_path, std::string* error) {
  const auto& have = m.channel_names();
  if (have == expected) return true;
  if (have.size() != expected.size()) {
    *error = model_path + ": the model has " + std::to_string(have.size()) + " channels, the scene expects " +
             std::to_string(expected.size());
    return false;
  }
  for (size_t i = 0; i < have.size(); ++i)
    if (have[i] != expected[i]) {
      *error = model_path + ": channel " + std::to_string(i + 1) + " of the model is '" + have[i] +
               "', the scene expects '" + expected[i] + "'";
      return false;
    }
  return true;
}

}  // namespace sp::pattern
