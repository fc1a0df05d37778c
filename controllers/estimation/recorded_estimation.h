// Running the estimators over a recorded sequence (`stylephase estimate`, the real-data
// table): one call per method on a pattern::Sequence, and its accuracy against the phase
// interpolated between the sequence's events.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "controllers/estimation/adaptive_oscillator.h"
#include "controllers/estimation/model_frequency.h"
#include "controllers/estimation/style_phase_em.h"
#include "controllers/pattern/sequence.h"

namespace sp::estimation {

enum class Method { Em, Afo, Time };

/// Parses "em" | "afo" | "time".
std::optional<Method> parse_method(const std::string& s);
const char* method_name(Method m);

struct RecordedOptions {
  Method method = Method::Em;
  EmConfig em;                 ///< predict_horizon is taken from `predict`
  AfoConfig afo;
  std::string afo_channel = "r_hip_flex";  ///< the channel the AFO follows (a model channel)
  double predict = 0.0;        ///< prediction horizon [s]
  /// The AFO starts at the middle of the model's training frequencies as the EM estimator
  /// does (EmConfig::omega0_from_model), not at afo.omega0, unless this is false.
  bool afo_omega0_from_model = true;
};

/// Estimates at every sample: phases unwrapped [rad], omega [rad/s], style (L x J; EM only).
struct RecordedEstimate {
  std::vector<double> t, phase, omega, phase_pred;
  Eigen::MatrixXd style;
  int omega_at_guard = 0;      ///< samples with omega on the guard band (frequency out of range)
  std::vector<int> rejected;   ///< EM: rows rejected by the outlier gate (EmConfig::gate_sigma)
  std::vector<int> reacquired; ///< EM: rows where it re-acquired after a run of rejected rows
  double max_nis = 0.0;        ///< EM: largest normalised innovation squared of an accepted row
  double gate = 0.0;           ///< EM: the gate's threshold on it (0: no gate)
};

/// Runs the chosen method; the time-based one uses the sequence's events (heel strikes).
/// False + *error for a channel mismatch or bad options (message names the channel), and
/// when any estimate is not finite (naming the row): a result is never NaN.
bool estimate_recorded(const pattern::ObservationModel& model, const pattern::Sequence& seq,
                       const RecordedOptions& opt, RecordedEstimate* out, std::string* error);

struct RecordedAccuracy {
  double rmse_percent = 0.0, max_percent = 0.0;
  double mean_percent = 0.0;        ///< mean signed error (estimate ahead: > 0)
  double pred_rmse_percent = 0.0;   ///< phase_pred(t) against the truth at t + predict
  double from = 0.0;                ///< start of the compared stretch [s]
  int samples = 0;
  std::optional<double> converge_time;   ///< |error| < 10 % from then on [s]
  int skipped_cycles = 0;           ///< event intervals left out as irregular
};

/// Checks the truth events of a sequence before anything is written: at least two.
bool check_truth_events(const pattern::Sequence& seq, std::string* error);

/// Accuracy against the events of `seq` from `from` on (< 0: the third event, i.e. after
/// the first two cycles). Cycles whose length is off the median event interval by more than
/// 40 % (a missed or an extra event) have no true phase and are left out (counted in
/// `skipped_cycles`). False + *error when there are fewer than 2 events, or fewer than
/// one median cycle of compared samples after `from`.
bool recorded_accuracy(const pattern::Sequence& seq, const RecordedEstimate& est, double predict,
                       double from, RecordedAccuracy* out, std::string* error);

/// Median of the estimated omega after `from` seconds [rad/s] (NaN if no samples).
double median_omega(const RecordedEstimate& est, double from);

}  // namespace sp::estimation
