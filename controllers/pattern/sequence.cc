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
  std::vector<std::string> keep = opt.columns;
  if (!keep.empty() && !opt.event_column.empty()) keep.push_back(opt.event_column);
  if (!read_csv(path, keep, &t, error)) return false;
  if (t.names.size() < 2) {
    *error = path + ": needs a time column and at least one joint column";
    return false;
  }
  const int L = t.rows();
  if (L < 8) {
    *error = path + ": only " + std::to_string(L) + " rows; too short for two periods";
    return false;
  }
  // Time column: uniform and increasing. Each step is compared with the median step, so a
  // gap is reported at its own line.
  const auto& time = t.columns[0];
  std::vector<double> steps(L - 1);
  for (int i = 1; i < L; ++i) steps[i - 1] = time[i] - time[i - 1];
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double median_step = steps[steps.size() / 2];
  std::vector<double>().swap(steps);
  const double dt = (time[L - 1] - time[0]) / (L - 1);
  if (!(median_step > 0.0) || !std::isfinite(median_step) || !(dt > 0.0) || !std::isfinite(dt)) {
    *error = path + ": column '" + t.names[0] + "' (time) does not increase";
    return false;
  }
  for (int i = 1; i < L; ++i) {
    double step = time[i] - time[i - 1];
    if (!std::isfinite(step) || std::abs(step - median_step) > 0.01 * median_step + 1e-9) {
      *error = path + ":" + std::to_string(t.lines[i]) + ": column '" + t.names[0] +
               "' (time) is not uniformly sampled (step " + std::to_string(step) +
               " s after the previous row, the usual step is " + std::to_string(median_step) + " s)";
      return false;
    }
  }
  Sequence s;
  s.source = path_in;
  s.dt = dt;
  if (dt >= 0.1)
    s.warnings.push_back(path + ": column '" + t.names[0] + "' (time) steps by " + std::to_string(dt) +
                         " per row: if it holds frame numbers or milliseconds, convert it to seconds "
                         "(a motion recording samples at 10 Hz or faster)");
  // Channels.
  std::vector<int> idx;
  const bool picked = opt.columns.empty();
  if (!picked) {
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
  s.y.resize(L, static_cast<int>(idx.size()));
  std::vector<double> range_deg(idx.size(), 0.0);
  std::vector<bool> in_deg(idx.size(), false);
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
    double lo = INFINITY, hi = -INFINITY;
    int worst = 0;
    for (int r = 0; r < L; ++r) {
      double v = t.columns[i][r];
      if (!std::isfinite(v)) {
        *error = path + ":" + std::to_string(t.lines[r]) + ": column '" + name + "' is NaN";
        return false;
      }
      const double a = v * scale;
      if (r == 0 || std::abs(a) > std::abs(s.y(worst, static_cast<int>(k)))) worst = r;
      s.y(r, static_cast<int>(k)) = a;
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    const double peak = std::abs(s.y(worst, static_cast<int>(k)));
    if (peak > 2 * std::numbers::pi) {
      std::string what = path + ":" + std::to_string(t.lines[worst]) + ": column '" + name + "' reaches " +
                         std::to_string(t.columns[i][worst]) + " " + unit + ", more than a full turn: not a joint angle";
      if (picked) {
        *error = what + " (a force or a position?); choose the angle columns with --columns" +
                 (unit == "rad" ? ", or check the units (deg read as rad?)" : "");
        return false;
      }
      s.warnings.push_back(what + (unit == "rad" ? " (is it in deg, read as rad?)" : ""));
    }
    range_deg[k] = (hi - lo) * 180.0 / std::numbers::pi;
    in_deg[k] = unit == "deg";
    if (!t.columns[i].empty()) std::vector<double>().swap(t.columns[i]);  // free as we go
    s.columns.push_back(name);
  }
  // A joint held still in a demonstration (an arm in a walking style, say) is data, not an
  // error: the pattern holds it too. Only a demonstration in which nothing moves is refused.
  const std::vector<bool> held = constant_channels(s);
  if (std::all_of(held.begin(), held.end(), [](bool c) { return c; })) {
    *error = path + ": every column is constant (nothing moves in this demonstration)";
    return false;
  }
  // Units: a column in rad read as deg moves 57 times less than it should.
  double widest = 0.0;
  for (size_t k = 0; k < idx.size(); ++k) widest = std::max(widest, range_deg[k]);
  if (widest < 2.0 && std::all_of(in_deg.begin(), in_deg.end(), [](bool d) { return d; })) {
    s.warnings.push_back(path + ": every column moves less than 2 deg peak to peak (widest: '" +
                         s.columns[std::max_element(range_deg.begin(), range_deg.end()) - range_deg.begin()] +
                         "', " + std::to_string(widest) + " deg): is the file in rad, read as deg?");
  } else if (widest > 10.0) {
    for (size_t k = 0; k < idx.size(); ++k)
      if (in_deg[k] && !held[k] && range_deg[k] < 2.5)
        s.warnings.push_back(path + ": column '" + s.columns[k] + "' moves only " + std::to_string(range_deg[k]) +
                             " deg peak to peak while others move up to " + std::to_string(widest) +
                             " deg: is it in rad, read as deg?");
  }
  if (!opt.event_column.empty()) {
    int e = t.find(opt.event_column);
    if (e < 0) {
      *error = path + ": no event column '" + opt.event_column + "'";
      return false;
    }
    for (int r = 0; r < L; ++r)
      if (t.columns[e][r] != 0.0 && std::isfinite(t.columns[e][r])) {
        if (!s.events.empty() && s.events.back() == r - 1) {
          *error = path + ":" + std::to_string(t.lines[r]) + ": event column '" + opt.event_column +
                   "' is nonzero on adjacent rows (lines " + std::to_string(t.lines[r - 1]) + " and " +
                   std::to_string(t.lines[r]) + "): an event marks one sample; is it a contact flag?";
          return false;
        }
        s.events.push_back(r);
      }
    if (s.events.empty()) {
      *error = path + ": event column '" + opt.event_column + "' has no events";
      return false;
    }
  }
  s.lines = std::move(t.lines);
  const double med = median_event_interval(s);
  int odd = 0;
  for (size_t k = 1; k < s.events.size(); ++k) {
    const double gap = s.events[k] - s.events[k - 1];
    if (std::abs(gap - med) <= 0.4 * med) continue;
    if (++odd <= 3)
      s.warnings.push_back(path + ":" + std::to_string(s.lines[s.events[k]]) + ": event column '" +
                           opt.event_column + "': " + std::to_string(static_cast<int>(gap)) +
                           " samples since the previous event (line " + std::to_string(s.lines[s.events[k - 1]]) +
                           "), the median is " + std::to_string(med) + (gap > med ? ": a missed event?" : ": an extra event?"));
  }
  if (odd > 3)
    s.warnings.push_back(path + ": event column '" + opt.event_column + "': " + std::to_string(odd) +
                         " intervals off the median by more than 40 % in all");
  *out = std::move(s);
  return true;
}

double median_event_interval(const Sequence& s) {
  if (s.events.size() < 2) return 0.0;
  std::vector<double> gaps;
  for (size_t k = 1; k < s.events.size(); ++k) gaps.push_back(s.events[k] - s.events[k - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2];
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
