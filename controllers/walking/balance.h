// Balance feedback for walking bodies (the "ankle strategy"): both ankles' roll and pitch
// targets move with the base's roll and pitch and their rates, so the CoP moves under the foot
// against a lean. On the paper's spring ground an 8.7 cm wide foot is statically unstable in
// roll under the whole body (4 x 30000 N/m x (0.0435 m)^2 = 227 N m/rad in series with the
// ankle servo, against m g h ~ 500 N m/rad), so a slow gait's long single support needs it
// (docs/walking.md, "Balance feedback"). Used by the sine_walker and ankle_balance nodes.
#pragma once

#include <span>

#include "controllers/walking/sine_pattern.h"

namespace sp::walking {

struct BalanceGains {
  double roll = 0.0, roll_rate = 0.0;     ///< [rad/rad], [rad s/rad]
  double pitch = 0.0, pitch_rate = 0.0;
};

/// y[ankle rolls] += gate (roll gains . (roll, roll rate)), the same for pitch, with roll and
/// pitch from `rpy` (base.rpy; empty: 0) and their rates from `angvel` (base.angvel, world
/// frame, close to the rpy rates near upright; empty: 0). Non-finite feedback is not added.
void add_ankle_balance(const BalanceGains& g, const WalkerJoints& joints, double gate,
                       std::span<const double> rpy, std::span<const double> angvel, std::span<double> y);

}  // namespace sp::walking
