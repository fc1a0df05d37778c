#include "controllers/pattern/learn.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <nlohmann/json.hpp>
#include <numbers>

#include "controllers/pattern/alignment.h"
#include "controllers/pattern/style_svd.h"

namespace sp::pattern {
namespace {

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

bool load_sequences(const std::vector<std::string>& paths, const LearnOptions& opt,
                    std::vector<Sequence>* out, std::string* error) {
  SequenceOptions so{opt.columns, opt.units, opt.event_column};
  out->clear();
  for (const auto& p : paths) {
    Sequence s;
    if (!load_sequence(p, so, &s, error)) return false;
    out->push_back(std::move(s));
  }
  return check_same_columns(*out, error);
}

std::optional<LearnedModel> learn(const std::vector<Sequence>& data, const LearnOptions& opt,
                                  LearnReport* report, std::string* error) {
  if (data.empty()) {
    *error = "no demonstrations given";
    return std::nullopt;
  }
  if (!check_same_columns(data, error)) return std::nullopt;
  if (!(opt.energy > 0.0 && opt.energy <= 1.0)) {
    *error = "energy share must be in (0, 1], got " + std::to_string(opt.energy);
    return std::nullopt;
  }
  const bool use_events = !opt.event_column.empty();
  if (use_events)
    for (const auto& s : data)
      if (s.events.empty()) {
        *error = s.source + ": no events in column '" + opt.event_column + "'";
        return std::nullopt;
      }
  if (opt.styles > static_cast<int>(data.size())) {
    *error = "--styles " + std::to_string(opt.styles) + " asks for more styles than the " +
             std::to_string(data.size()) + " demonstrations can give (at most one per demonstration)";
    return std::nullopt;
  }
  if (opt.samples < 0 || opt.samples > LearnOptions::kMaxSamples) {
    *error = "--samples " + std::to_string(opt.samples) + " is out of range (1 to " +
             std::to_string(LearnOptions::kMaxSamples) + ")";
    return std::nullopt;
  }
  AlignedData a;
  if (!align(data, opt.samples, use_events, &a, error, opt.average_cycles)) return std::nullopt;
  StyleFactorization f = factorize(a.cycles, opt.energy, opt.styles);
  const int C = a.samples, J = f.styles;
  Eigen::VectorXd phases(C);
  for (int c = 0; c < C; ++c) phases[c] = 2.0 * std::numbers::pi * c / C;

  LearnReport rep;
  rep.samples = C;
  rep.reference = a.reference;
  rep.styles = J;
  rep.energy = f.energy;
  rep.energy_kept = f.energy_kept;
  rep.warnings = a.warnings;
  std::vector<GpBasis> bases;
  ModelInfo info;
  for (int j = 0; j < J; ++j) {
    GpFitOptions go;
    go.restarts = opt.restarts;
    go.seed = opt.seed + j;
    GpFitResult r = fit_hyperparameters(phases, f.bases[j], go);
    GpBasis g;
    if (!g.fit(phases, f.bases[j], r.hyper)) {
      *error = "basis " + std::to_string(j + 1) + ": no positive-definite Gram matrix found";
      return std::nullopt;
    }
    rep.hyper.push_back(r);
    info.log_ml.push_back(r.log_ml);
    bases.push_back(std::move(g));
  }
  info.columns = data[0].columns;
  info.samples = C;
  info.mean_removed = false;
  info.phase_origin = use_events ? "event:" + opt.event_column : "cross-correlation";
  info.singular_values = f.singular_values;
  info.energy = f.energy;
  info.energy_kept = f.energy_kept;

  nlohmann::ordered_json prov;
  prov["created_utc"] = utc_now();
  prov["tool"] = "stylephase learn";
  prov["options"] = {{"energy", opt.energy}, {"styles", opt.styles}, {"event_column", opt.event_column},
                     {"units", opt.units}, {"restarts", opt.restarts}, {"samples", opt.samples},
                     {"seed", opt.seed}, {"average_cycles", opt.average_cycles}};
  prov["reference_sequence"] = data[a.reference].source;
  nlohmann::ordered_json seqs = nlohmann::ordered_json::array();
  LearnedModel model(info, bases, f.w, opt.table_points);
  Eigen::MatrixXd F(static_cast<int>(info.columns.size()), J);
  for (size_t s = 0; s < data.size(); ++s) {
    SequenceReport sr;
    sr.source = data[s].source;
    sr.period_samples = a.periods[s];
    sr.period_s = a.periods[s] * data[s].dt;
    sr.offset_samples = a.offsets[s];
    sr.style = f.w.row(s).transpose();
    double sq = 0.0;
    for (int c = 0; c < C; ++c) {
      model.bases_exact(phases[c], F, nullptr);
      sq += (a.cycles[s].row(c).transpose() - F * sr.style).squaredNorm();
    }
    sr.rmse = std::sqrt(sq / (C * F.rows()));
    seqs.push_back({{"source", sr.source}, {"period_samples", sr.period_samples}, {"period_s", sr.period_s},
                    {"offset_samples", sr.offset_samples}, {"dt", data[s].dt}, {"rows", data[s].y.rows()},
                    {"rmse_rad", sr.rmse}});
    rep.sequences.push_back(std::move(sr));
  }
  prov["sequences"] = seqs;
  info.provenance_json = prov.dump();
  if (report) *report = std::move(rep);
  return LearnedModel(std::move(info), std::move(bases), f.w, opt.table_points);
}

}  // namespace sp::pattern
