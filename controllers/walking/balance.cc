#include "controllers/walking/balance.h"

#include <cmath>

namespace sp::walking {

void add_ankle_balance(const BalanceGains& g, const WalkerJoints& joints, double gate,
                       std::span<const double> rpy, std::span<const double> angvel, std::span<double> y) {
  const double roll = rpy.size() >= 2 ? rpy[0] : 0.0, pitch = rpy.size() >= 2 ? rpy[1] : 0.0;
  const double roll_rate = angvel.size() >= 2 ? angvel[0] : 0.0, pitch_rate = angvel.size() >= 2 ? angvel[1] : 0.0;
  const double d_roll = gate * (g.roll * roll + g.roll_rate * roll_rate);
  const double d_pitch = gate * (g.pitch * pitch + g.pitch_rate * pitch_rate);
  if (!std::isfinite(d_roll) || !std::isfinite(d_pitch)) return;
  using W = WalkerJoints;
  for (W::Id id : {W::AnkleRollL, W::AnkleRollR})
    if (joints.index[id] >= 0) y[joints.index[id]] += d_roll;
  for (W::Id id : {W::AnklePitchL, W::AnklePitchR})
    if (joints.index[id] >= 0) y[joints.index[id]] += d_pitch;
}

}  // namespace sp::walking
