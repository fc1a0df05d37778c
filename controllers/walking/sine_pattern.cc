#include "controllers/walking/sine_pattern.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace sp::walking {

double Ramp::at(double t) const {
  if (t <= start) return 0.0;
  if (duration <= 0.0 || t >= start + duration) return 1.0;
  return 0.5 - 0.5 * std::cos(M_PI * (t - start) / duration);
}

const char* WalkerJoints::name(Id id) {
  static const char* names[Count] = {
      "l_hip_roll", "r_hip_roll", "l_hip_pitch", "r_hip_pitch", "l_knee", "r_knee",
      "l_ankle_pitch", "r_ankle_pitch", "l_ankle_roll", "r_ankle_roll", "l_shoulder_pitch",
      "r_shoulder_pitch", "l_shoulder_roll", "r_shoulder_roll", "l_elbow", "r_elbow", "waist_pitch",
      "l_hip_yaw", "r_hip_yaw"};
  return names[id];
}

bool WalkerJoints::required(Id id) { return id <= AnkleRollR; }

bool find_walker_joints(const std::vector<std::string>& joint_names, WalkerJoints* out,
                        std::string* missing) {
  *out = WalkerJoints{};
  for (int id = 0; id < WalkerJoints::Count; ++id) {
    auto it = std::find(joint_names.begin(), joint_names.end(), WalkerJoints::name(WalkerJoints::Id(id)));
    if (it != joint_names.end()) {
      out->index[id] = static_cast<int>(it - joint_names.begin());
    } else if (WalkerJoints::required(WalkerJoints::Id(id))) {
      if (missing) *missing = WalkerJoints::name(WalkerJoints::Id(id));
      return false;
    }
  }
  return true;
}

void sine_pattern(const SinePatternParams& p, const WalkerJoints& j, double phi, double t,
                  std::span<const double> initial, std::span<double> y) {
  const double g_pose = p.posture.at(t);
  for (size_t i = 0; i < y.size(); ++i) y[i] = (i < initial.size() ? initial[i] : 0.0) * (1.0 - g_pose);
  auto add = [&](WalkerJoints::Id id, double v) {
    if (j.index[id] >= 0) y[j.index[id]] += v;
  };
  using W = WalkerJoints;
  // Stance posture: a crouch with the foot parallel to the pelvis, a forward lean.
  for (auto [hip, knee, ankle] : {std::tuple{W::HipPitchL, W::KneeL, W::AnklePitchL},
                                  std::tuple{W::HipPitchR, W::KneeR, W::AnklePitchR}}) {
    add(hip, g_pose * (p.hip_pitch_bias + p.lean));
    add(knee, g_pose * p.knee_bias);
    add(ankle, g_pose * (p.ankle_pitch_bias - p.lean));
  }
  add(W::HipRollL, g_pose * p.hip_roll_bias);
  add(W::HipRollR, -g_pose * p.hip_roll_bias);
  add(W::AnkleRollL, -g_pose * p.hip_roll_bias);
  add(W::AnkleRollR, g_pose * p.hip_roll_bias);
  add(W::TorsoPitch, g_pose * p.torso_pitch_bias);
  add(W::ShoulderPitchL, g_pose * p.shoulder_pitch_bias);
  add(W::ShoulderPitchR, g_pose * p.shoulder_pitch_bias);
  add(W::ShoulderRollL, g_pose * p.shoulder_roll_bias);
  add(W::ShoulderRollR, -g_pose * p.shoulder_roll_bias);
  add(W::ElbowL, g_pose * p.elbow_bias);
  add(W::ElbowR, g_pose * p.elbow_bias);

  // Lateral sway: both hips and ankles roll together, the feet stay flat.
  const double sway = p.roll_amplitude * p.sway.at(t) * std::sin(phi);
  add(W::HipRollL, sway);
  add(W::HipRollR, sway);
  add(W::AnkleRollL, -sway);
  add(W::AnkleRollR, -sway);

  // Stepping: the left leg lifts while the body is over the right foot, and vice versa.
  const double step_phase = phi + p.lift_offset;
  const double lift = p.lift_amplitude * p.step.at(t);
  const double c = p.lift_threshold;
  const double h_l = std::max(0.0, (std::sin(step_phase) - c) / (1.0 - c));
  const double h_r = std::max(0.0, (-std::sin(step_phase) - c) / (1.0 - c));
  add(W::HipPitchL, -lift * h_l);
  add(W::KneeL, 2.0 * lift * h_l);
  add(W::AnklePitchL, -lift * h_l);
  add(W::HipPitchR, -lift * h_r);
  add(W::KneeR, 2.0 * lift * h_r);
  add(W::AnklePitchR, -lift * h_r);

  // Walking: a leg swings forward (hip flexes) during its lift; the ankle keeps the foot flat.
  const double g_walk = p.walk.at(t);
  const double swing = p.step_amplitude * g_walk * std::cos(step_phase + p.stride_offset);
  add(W::HipPitchL, swing);
  add(W::AnklePitchL, -swing);
  add(W::HipPitchR, -swing);
  add(W::AnklePitchR, swing);
  // Arms swing against the leg on their side.
  const double arm = p.arm_swing * g_walk * std::cos(step_phase);
  add(W::ShoulderPitchL, -arm);
  add(W::ShoulderPitchR, arm);
}

}  // namespace sp::walking
