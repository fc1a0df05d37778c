// The sinusoidal walking pattern of Morimoto, Endo, Nakanishi and Cheng (IEEE T-RO 2008),
// NOTES.md item 9: joint targets as sinusoids of one controller phase phi.
//   lateral sway: hip roll +A_roll sin(phi), ankle roll -A_roll sin(phi) (both legs);
//   stepping:     a leg lifts during its half-wave, h = max(0, +-sin(phi + lift_offset)):
//                 hip pitch -A_lift h, knee +2 A_lift h, ankle pitch -A_lift h (foot stays flat);
//   walking:      hip pitch +-A_step cos(phi + lift_offset), ankle pitch the opposite;
//   arms:         shoulder pitch swings against the leg on its side.
// Sign conventions (docs/walking.md): pitch axes +y (positive moves a hanging limb backward,
// so hip flexion is negative, knee flexion positive, ankle plantarflexion positive), roll
// axes +x (positive moves a hanging limb to the left). Every amplitude switches on with a
// smooth ramp so that the robot goes from standing to swaying to stepping to walking.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace sp::walking {

/// One smooth switch-on: 0 before `start`, 1 after start + duration, a half cosine between.
struct Ramp {
  double start = 0.0;      ///< [s]
  double duration = 1.0;   ///< [s]; <= 0 is a step
  /// The ramp's value at time t, in [0, 1].
  double at(double t) const;
};

/// Every free parameter of the pattern (angles in rad, times in s). The training data of
/// Sec. 4.2 varies the amplitudes and biases.
struct SinePatternParams {
  double roll_amplitude = 0.0;       ///< A_roll: lateral sway
  double lift_amplitude = 0.0;       ///< A_lift: foot clearance
  double step_amplitude = 0.0;       ///< A_step: hip pitch swing (stride)
  double arm_swing = 0.0;            ///< shoulder pitch swing amplitude
  double lift_offset = 0.0;          ///< phase of the stepping relative to the sway
  double stride_offset = 0.0;        ///< phase of the hip swing relative to the lift
  double hip_pitch_bias = 0.0;       ///< stance posture (hip flexion is negative)
  double knee_bias = 0.0;
  double ankle_pitch_bias = 0.0;
  double lean = 0.0;                 ///< forward shift of the body over the feet (ankle -, hip +)
  double hip_roll_bias = 0.0;        ///< leg spread (abduction positive on both sides)
  double torso_pitch_bias = 0.0;
  double shoulder_pitch_bias = 0.0;
  double shoulder_roll_bias = 0.0;   ///< arm abduction (positive on both sides)
  double elbow_bias = 0.0;           ///< elbow angle in joint coordinates
  /// Lift profile: a leg lifts while s = +-sin(phi + lift_offset) exceeds this threshold c,
  /// h = max(0, (s - c) / (1 - c)); 0 is the plain half-wave, larger values give a double-
  /// support phase and a shorter single support (slow gaits).
  double lift_threshold = 0.0;
  Ramp posture{0.0, 1.0};            ///< from the initial pose to the biased stance
  Ramp sway{5.0, 3.0};
  Ramp step{10.0, 3.0};
  Ramp walk{20.0, 3.0};
};

/// The joints the pattern drives, as indices into the output vector (-1: not present).
struct WalkerJoints {
  enum Id {
    HipRollL, HipRollR, HipPitchL, HipPitchR, KneeL, KneeR, AnklePitchL, AnklePitchR,
    AnkleRollL, AnkleRollR, ShoulderPitchL, ShoulderPitchR, ShoulderRollL, ShoulderRollR,
    ElbowL, ElbowR, TorsoPitch, HipYawL, HipYawR, Count
  };
  int index[Count];
  WalkerJoints() { for (int& i : index) i = -1; }
  /// Joint names the pattern looks for in a body, by Id (docs/walking.md).
  static const char* name(Id id);
  /// Which Ids must be present for walking (legs); the rest are optional.
  static bool required(Id id);
};

/// Finds the pattern's joints among `joint_names` (a body's 1-DOF joints in order). Returns
/// false and the first missing required name in *missing.
bool find_walker_joints(const std::vector<std::string>& joint_names, WalkerJoints* out,
                        std::string* missing);

/// Writes the targets at controller phase phi and time t into y (one entry per joint of
/// the body). Joints the pattern does not drive ramp from `initial` to 0 with the posture.
void sine_pattern(const SinePatternParams& p, const WalkerJoints& joints, double phi, double t,
                  std::span<const double> initial, std::span<double> y);

}  // namespace sp::walking
