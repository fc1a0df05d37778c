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
/// With `hint` > 0 (a period known roughly, e.g. the median interval between heel strikes),
/// the chosen lag is the highest peak within [0.7, 1.4] x hint instead; if there is none,
/// the unbounded choice is made (the caller compares it with the hint).
/// Sequences up to 4096 samples are correlated directly, longer ones through an FFT at full
/// resolution (O(L log L)); no block averaging, which lost the period of long recordings
/// (60000 rows of a 97.3-sample gait gave 194.6).
/// False + *error when no period fits twice into the sequence.
bool estimate_period(const Eigen::MatrixXd& y, double* period, std::string* error, double hint = 0.0);

/// The normalised autocorrelation r(j), j = 0..max_lag, of the mean-removed channels
/// (direct sums up to 4096 rows, an FFT above).
Eigen::VectorXd autocorrelation(const Eigen::MatrixXd& y, int max_lag);

}  // namespace sp::pattern
