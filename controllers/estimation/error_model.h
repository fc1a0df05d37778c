// The time structure of the model error: how long the misfit of a learned pattern against a
// user it was not learned on lasts. Identified from demonstrations with known phase (events):
// each sequence is fitted with its best constant style at the true phase, and the pooled
// autocorrelation of the residual gives the correlation time of an AR(1) error model
// (EmConfig::error_time) and its variance.
#pragma once

#include <vector>

#include "controllers/pattern/observation_model.h"
#include "controllers/pattern/sequence.h"

namespace sp::estimation {

struct ErrorModelFit {
  double variance = 0.0;        ///< mean squared residual per channel [y^2]
  double correlation_time = 0.0;  ///< lag at which the autocorrelation falls to 1/e [s]
  std::vector<double> acf;      ///< pooled autocorrelation at lags 0, 1, ... samples (acf[0] = 1)
  int samples = 0;              ///< residual samples used (per channel)
};

/// Fits the error model on sequences whose events mark phase 0 (at least two each; the
/// stretch between the first and the last event is used). The sequences' channels must be the
/// model's and their sampling intervals equal. False + *error otherwise, or when the
/// autocorrelation never falls to 1/e within max_lag_s.
bool fit_error_model(const pattern::ObservationModel& model,
                     const std::vector<const pattern::Sequence*>& sequences, ErrorModelFit* out,
                     std::string* error, double max_lag_s = 1.0);

}  // namespace sp::estimation
