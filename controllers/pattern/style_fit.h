// Fitting a style to observed data: the phase of every sample (from events, or from the
// period and an offset against the model) and the least-squares style w minimising
// sum_n |y_n - F(phi_n) w|^2. Used for held-out evaluation and by tools.
#pragma once

#include <vector>

#include "controllers/pattern/observation_model.h"
#include "controllers/pattern/sequence.h"

namespace sp::pattern {

/// Phases of the samples between the first and last event: 0 at an event, rising linearly
/// to 2 pi at the next (the usual ground-truth gait phase). False if fewer than two events.
bool event_phases(const Sequence& s, std::vector<int>* rows, Eigen::VectorXd* phases);

/// Phases of all samples from the sequence's period and the offset that best matches the
/// model's mean-style cycle. False + *error when no period is found.
bool model_phases(const Sequence& s, const ObservationModel& m, std::vector<int>* rows,
                  Eigen::VectorXd* phases, std::string* error);

/// Least-squares style of samples y.row(rows[n]) at phases[n]; *rmse (if not null) is the RMS
/// residual over samples and channels, in y's units.
Eigen::VectorXd fit_style(const ObservationModel& m, const Sequence& s, const std::vector<int>& rows,
                          const Eigen::VectorXd& phases, double* rmse);

}  // namespace sp::pattern
