// Estimators over recorded sequences; see recorded_estimation.h.
#include "controllers/estimation/recorded_estimation.h"

#include <algorithm>
#include <cmath>

#include "controllers/estimation/heel_strike_timer.h"
#include "controllers/estimation/phase_metrics.h"

namespace sp::estimation {

std::optional<Method> parse_method(const std::string& s) {
  if (s == "em") return Method::Em;
  if (s == "afo") return Method::Afo;
  if (s == "time") return Method::Time;
  return std::nullopt;
}

const char* method_name(Method m) {
  switch (m) {
    case Method::Em: return "em";
    case Method::Afo: return "afo";
    case Method::Time: return "time";
  }
  return "?";
}

namespace {

void run_em(const pattern::ObservationModel& model, const pattern::Sequence& seq,
            const RecordedOptions& opt, RecordedEstimate* out) {
  EmConfig cfg = opt.em;
  cfg.predict_horizon = opt.predict;
  StylePhaseEm em(model, cfg);
  std::vector<double> s(em.state_size());
  em.init(s);
  EmWorkspace ws;
  const int L = static_cast<int>(seq.y.rows());
  out->style.resize(L, model.styles());
  Eigen::VectorXd y(model.channels());
  out->gate = cfg.gate_sigma > 0 ? em.gate_threshold() : 0.0;
  for (int i = 0; i < L; ++i) {
    y = seq.y.row(i).transpose();
    EmOutput o;
    if (!em.update(s, y, seq.dt, ws, &o)) o = em.output(s);
    if (o.rejected) out->rejected.push_back(i);
    else out->max_nis = std::max(out->max_nis, o.nis);
    if (o.reacquired) out->reacquired.push_back(i);
    out->phase.push_back(o.phase);
    out->omega.push_back(o.omega);
    out->phase_pred.push_back(o.phase_pred);
    out->style.row(i) = em.style(s).transpose();
    if (o.omega <= cfg.omega_min * (1 + 1e-9) || o.omega >= cfg.omega_max * (1 - 1e-9))
      ++out->omega_at_guard;
  }
}

void run_afo(const pattern::ObservationModel& model, const pattern::Sequence& seq, int channel,
             const RecordedOptions& opt, RecordedEstimate* out) {
  AfoConfig cfg = opt.afo;
  if (opt.afo_omega0_from_model) cfg.omega0 = initial_frequency(model, cfg.omega0, cfg.omega_min, cfg.omega_max);
  AdaptiveOscillator afo(cfg);
  std::vector<double> s(afo.state_size());
  afo.init(s);
  const double delta_m = model_fundamental_phase(model, channel);
  for (int i = 0; i < seq.y.rows(); ++i) {
    AfoOutput o;
    afo.update(s, seq.y(i, channel), seq.dt, &o);
    double phase = aligned_phase(o, delta_m);
    out->phase.push_back(phase);
    out->omega.push_back(o.omega);
    out->phase_pred.push_back(phase + o.omega * opt.predict);
    if (o.omega <= opt.afo.omega_min * (1 + 1e-9) || o.omega >= opt.afo.omega_max * (1 - 1e-9))
      ++out->omega_at_guard;
  }
}

void run_time(const pattern::Sequence& seq, const RecordedOptions& opt, RecordedEstimate* out) {
  HeelStrikeTimer timer(opt.em.omega0);
  std::vector<double> s(HeelStrikeTimer::state_size());
  timer.init(s);
  size_t next = 0;
  for (int i = 0; i < seq.y.rows(); ++i) {
    bool event = next < seq.events.size() && seq.events[next] == i;
    if (event) ++next;
    double phase = timer.update(s, i * seq.dt, event);
    out->phase.push_back(phase);
    out->omega.push_back(timer.omega(s));
    out->phase_pred.push_back(phase + timer.omega(s) * opt.predict);
  }
}

}  // namespace

bool estimate_recorded(const pattern::ObservationModel& model, const pattern::Sequence& seq,
                       const RecordedOptions& opt, RecordedEstimate* out, std::string* error) {
  const auto& names = model.channel_names();
  if (seq.columns != names) {
    for (size_t i = 0; i < names.size(); ++i)
      if (i >= seq.columns.size() || seq.columns[i] != names[i]) {
        *error = seq.source + ": the model's channel " + std::to_string(i + 1) + " '" + names[i] +
                 "' is not column " + std::to_string(i + 1) + " of the data";
        return false;
      }
    *error = seq.source + ": the data has more channels than the model";
    return false;
  }
  if (!(seq.dt > 0)) {
    *error = seq.source + ": sample interval must be > 0";
    return false;
  }
  RecordedEstimate r;
  const size_t L = static_cast<size_t>(seq.y.rows());
  for (auto* v : {&r.t, &r.phase, &r.omega, &r.phase_pred}) v->reserve(L);
  for (size_t i = 0; i < L; ++i) r.t.push_back(static_cast<double>(i) * seq.dt);
  try {
    switch (opt.method) {
      case Method::Em: run_em(model, seq, opt, &r); break;
      case Method::Afo: {
        auto it = std::find(names.begin(), names.end(), opt.afo_channel);
        if (it == names.end()) {
          *error = "afo: channel '" + opt.afo_channel + "' is not a channel of the model";
          return false;
        }
        run_afo(model, seq, static_cast<int>(it - names.begin()), opt, &r);
        break;
      }
      case Method::Time:
        if (seq.events.size() < 2) {
          *error = seq.source + ": the time-based estimator needs at least two events";
          return false;
        }
        run_time(seq, opt, &r);
        break;
    }
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    return false;
  }
  // Never a NaN or an infinity in a result: name the first row that has one.
  const long J = r.style.cols();
  for (size_t i = 0; i < r.t.size(); ++i) {
    bool ok = std::isfinite(r.phase[i]) && std::isfinite(r.omega[i]) && std::isfinite(r.phase_pred[i]);
    for (long j = 0; ok && j < J && static_cast<long>(i) < r.style.rows(); ++j)
      ok = std::isfinite(r.style(static_cast<long>(i), j));
    if (!ok) {
      *error = seq.source + (i < seq.lines.size() ? ":" + std::to_string(seq.lines[i]) : std::string()) +
               ": the " + method_name(opt.method) + " estimate is not finite at row " + std::to_string(i + 1) +
               " (t = " + std::to_string(r.t[i]) + " s): the data or the options overflow the estimator "
               "(values far outside the model's range?)";
      return false;
    }
  }
  *out = std::move(r);
  return true;
}

bool check_truth_events(const pattern::Sequence& seq, std::string* error) {
  if (seq.events.size() >= 2) return true;
  *error = seq.source + ": need at least two events for a true phase (found " +
           std::to_string(seq.events.size()) + ")";
  return false;
}

bool recorded_accuracy(const pattern::Sequence& seq, const RecordedEstimate& est, double predict,
                       double from, RecordedAccuracy* out, std::string* error) {
  if (!check_truth_events(seq, error)) return false;
  std::vector<double> flags(est.t.size(), 0.0);
  for (int e : seq.events)
    if (e >= 0 && e < static_cast<int>(flags.size())) flags[e] = 1.0;
  std::vector<double> truth = phase_from_events(est.t, flags);
  // A missed heel strike makes one "cycle" twice as long and its interpolated phase wrong
  // everywhere in it: leave such cycles out rather than score the estimator against them.
  const double med = pattern::median_event_interval(seq);
  int skipped = 0;
  for (size_t k = 1; k < seq.events.size(); ++k) {
    const int a = seq.events[k - 1], b = seq.events[k];
    if (std::abs((b - a) - med) <= 0.4 * med) continue;
    ++skipped;
    for (int i = a; i < b && i < static_cast<int>(truth.size()); ++i) truth[i] = NAN;
  }
  if (from < 0) from = seq.events.size() > 2 ? est.t[seq.events[2]] : est.t[seq.events.back()];
  PhaseAccuracy a = phase_accuracy(est.t, est.phase, truth, from);
  if (a.samples < std::max(2.0, med)) {
    *error = seq.source + ": only " + std::to_string(a.samples) + " samples with a true phase after " +
             std::to_string(from) + " s (the recording has " + std::to_string(est.t.size()) +
             " samples up to " + std::to_string(est.t.empty() ? 0.0 : est.t.back()) +
             " s): too few for an accuracy figure (need one cycle; check --from and the events)";
    return false;
  }
  RecordedAccuracy r;
  r.rmse_percent = a.rmse_percent;
  r.max_percent = a.max_percent;
  r.mean_percent = a.mean_percent;
  r.samples = a.samples;
  r.converge_time = a.converge_time;
  r.from = from;
  r.skipped_cycles = skipped;
  // Prediction: phase_pred at sample i against the truth at sample i + shift.
  const int shift = static_cast<int>(std::lround(predict / seq.dt));
  std::vector<double> t2, pred2, truth2;
  for (size_t i = 0; i + shift < est.t.size(); ++i) {
    t2.push_back(est.t[i]);
    pred2.push_back(est.phase_pred[i]);
    truth2.push_back(truth[i + shift]);
  }
  r.pred_rmse_percent = phase_accuracy(t2, pred2, truth2, from).rmse_percent;
  *out = r;
  return true;
}

double median_omega(const RecordedEstimate& est, double from) {
  std::vector<double> w;
  for (size_t i = 0; i < est.t.size(); ++i)
    if (est.t[i] >= from) w.push_back(est.omega[i]);
  if (w.empty()) return NAN;
  std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
  return w[w.size() / 2];
}

}  // namespace sp::estimation
