// Period of a multi-channel periodic sequence by autocorrelation (paper Appendix 1,
// A(j) = sum_n y_n^T y_{n+j}), refined below one sample and guarded against harmonics.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace sp::pattern {

/// Period of y (L x D, rows = samples) in samples (fractional). The autocorrelation is taken
/// of the mean-removed channels, normalised by the overlap length. Candidate lags start after
/// its first zero crossing and end at L/2 (two periods needed); the chosen lag is the first
/// local maximum reaching 85 % of the highest one, so neither a harmonic (T/2, lower peak) nor
/// a multiple (2T, similar peak) is taken. The lag is refined by a parabola through the peak
/// and by a least-squares fit through the peaks at k T (k = 1, 2, ...).
/// Sequences longer than 4096 samples are block-averaged to at most 4096 first (cost).
/// False + *error when no period fits twice into the sequence.
bool estimate_period(const Eigen::MatrixXd& y, double* period, std::string* error);

/// The normalised autocorrelation r(j), j = 0..max_lag, of the mean-removed channels.
Eigen::VectorXd autocorrelation(const Eigen::MatrixXd& y, int max_lag);

}  // namespace sp::pattern
