#include "controllers/pattern/sequence.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "controllers/pattern/csv.h"

namespace sp::pattern {
namespace {

bool is_flag_column(const std::vector<double>& c) {
  for (double v : c)
    if (v != 0.0 && v != 1.0) return false;
  return true;
}

// Scale from the stated unit to radians; false for units that are not angles.
bool angle_scale(const std::string& unit, double* scale) {
  if (unit == "rad") *scale = 1.0;
  else if (unit == "deg") *scale = std::numbers::pi / 180.0;
  else return false;
  return true;
}

}  // namespace

bool load_sequence(const std::string& path_in, const SequenceOptions& opt, Sequence* out,
                   std::string* error) {
  namespace fs = std::filesystem;
  std::string path = path_in;
  bool run_dir = false;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    path = (fs::path(path) / "signals.csv").string();
    run_dir = true;
  }
  CsvTable t;
  if (!read_csv(path, &t, error)) return false;
  if (t.names.size() < 2) {
    *error = path + ": needs a time column and at least one joint column";
    return false;
  }
  const int L = t.rows();
  if (L < 8) {
    *error = path + ": only " + std::to_string(L) + " rows; too short for two periods";
    return false;
  }
  // Time column: uniform and increasing.
  const auto& time = t.columns[0];
  const double dt = (time[L - 1] - time[0]) / (L - 1);
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    *error = path + ": column '" + t.names[0] + "' (time) does not increase";
    return false;
  }
  for (int i = 1; i < L; ++i) {
    double step = time[i] - time[i - 1];
    if (!std::isfinite(step) || std::abs(step - dt) > 0.01 * dt + 1e-9) {
      *error = path + ":" + std::to_string(t.lines[i]) + ": column '" + t.names[0] +
               "' (time) is not uniformly sampled (step " + std::to_string(step) +
               " s, mean " + std::to_string(dt) + " s)";
      return false;
    }
  }
  // Channels.
  std::vector<int> idx;
  if (!opt.columns.empty()) {
    for (const auto& c : opt.columns) {
      int i = t.find(c);
      if (i < 0) {
        *error = path + ": no column '" + c + "'";
        return false;
      }
      idx.push_back(i);
    }
  } else {
    for (int i = 1; i < static_cast<int>(t.names.size()); ++i)
      if (t.names[i] != opt.event_column && !is_flag_column(t.columns[i])) idx.push_back(i);
    if (idx.empty()) {
      *error = path + ": no joint columns (every column after time is a 0/1 flag)";
      return false;
    }
  }
  Sequence s;
  s.source = path_in;
  s.dt = dt;
  s.y.resize(L, static_cast<int>(idx.size()));
  for (size_t k = 0; k < idx.size(); ++k) {
    const int i = idx[k];
    const std::string& name = t.names[i];
    std::string file_unit = t.unit_of(i);
    if (file_unit.empty() && run_dir) file_unit = "rad";  // run directories are SI
    std::string unit = file_unit.empty() ? opt.units : file_unit;
    if (!opt.units.empty() && !file_unit.empty() && opt.units != file_unit) {
      *error = path + ": column '" + name + "' is in " + file_unit + " but --units says " + opt.units;
      return false;
    }
    double scale = 1.0;
    if (unit.empty()) {
      *error = path + ": column '" + name + "': units unknown (state them: --units deg|rad, "
               "a header like '" + name + "[deg]', or a '# units: deg' line)";
      return false;
    }
    if (!angle_scale(unit, &scale)) {
      *error = path + ": column '" + name + "': unit '" + unit + "' is not an angle (deg or rad)";
      return false;
    }
    for (int r = 0; r < L; ++r) {
      double v = t.columns[i][r];
      if (!std::isfinite(v)) {
        *error = path + ":" + std::to_string(t.lines[r]) + ": column '" + name + "' is NaN";
        return false;
      }
      s.y(r, static_cast<int>(k)) = v * scale;
    }
    s.columns.push_back(name);
  }
  // A joint held still in a demonstration (an arm in a walking style, say) is data, not an
  // error: the pattern holds it too. Only a demonstration in which nothing moves is refused.
  const std::vector<bool> held = constant_channels(s);
  if (std::all_of(held.begin(), held.end(), [](bool c) { return c; })) {
    *error = path + ": every column is constant (nothing moves in this demonstration)";
    return false;
  }
  if (!opt.event_column.empty()) {
    int e = t.find(opt.event_column);
    if (e < 0) {
      *error = path + ": no event column '" + opt.event_column + "'";
      return false;
    }
    for (int r = 0; r < L; ++r)
      if (t.columns[e][r] != 0.0 && std::isfinite(t.columns[e][r])) s.events.push_back(r);
    if (s.events.empty()) {
      *error = path + ": event column '" + opt.event_column + "' has no events";
      return false;
    }
  }
  *out = std::move(s);
  return true;
}

std::vector<bool> constant_channels(const Sequence& s) {
  std::vector<bool> held(static_cast<size_t>(s.y.cols()), true);
  for (int k = 0; k < s.y.cols(); ++k) {
    if (s.y.rows() == 0) continue;
    const double lo = s.y.col(k).minCoeff(), hi = s.y.col(k).maxCoeff();
    held[k] = hi - lo <= 1e-12 * std::max(1.0, std::abs(hi));
  }
  return held;
}

bool check_same_columns(const std::vector<Sequence>& data, std::string* error) {
  for (size_t s = 1; s < data.size(); ++s) {
    if (data[s].columns == data[0].columns) continue;
    std::string diff;
    for (size_t i = 0; i < std::max(data[s].columns.size(), data[0].columns.size()); ++i) {
      std::string a = i < data[0].columns.size() ? data[0].columns[i] : "(none)";
      std::string b = i < data[s].columns.size() ? data[s].columns[i] : "(none)";
      if (a != b) {
        diff = "column " + std::to_string(i + 1) + " is '" + b + "' where " + data[0].source +
               " has '" + a + "'";
        break;
      }
    }
    *error = data[s].source + ": columns do not match the first sequence: " + diff;
    return false;
  }
  return true;
}

}  // namespace sp::pattern
