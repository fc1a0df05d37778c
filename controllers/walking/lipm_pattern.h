// A walking pattern that steps forward: footprints, a ZMP reference through them and the
// periodic centre-of-mass motion of the linear inverted pendulum (LIPM, Kajita et al. 2003)
// over that ZMP, turned into joint targets by the legs' closed-form inverse kinematics. Every
// quantity is a function of one controller phase phi (a gait cycle is 2 pi), so the pattern
// is a periodic joint pattern like the sinusoidal one (sine_pattern.h) and can be entrained
// to the CoP phase, recorded, learned and replayed the same way.
//
// Frames: the pattern is computed in a frame that moves forward at the mean walking speed
// (x forward, y left, z up, origin on the ground under the midpoint of the feet). A cycle
// (s = phi / 2 pi in [0, 1)): the right foot touches down at s = 0, double support [0, d],
// the left foot swings over [d, 1/2], touches down at 1/2, double support [1/2, 1/2 + d], the
// right foot swings over [1/2 + d, 1]. A stance foot moves back in the moving frame at the
// walking speed; a swing foot moves forward with a minimum-jerk profile in the world.
// The ZMP stays under the stance foot (moving from heel to toe by zmp_shift) and crosses
// linearly to the leading foot in double support. The CoM is the periodic LIPM solution over
// that ZMP: each Fourier harmonic k of the ZMP is passed with gain w0^2 / (w0^2 + (k W)^2)
// (w0^2 = g / com_height, W the cycle frequency). The pelvis is put at the CoM minus
// com_offset, upright; the feet flat (or pitched by toe_off / heel_strike).
// docs/walking.md ("The stepping walker") gives the parameters and their defaults.
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "controllers/walking/sine_pattern.h"

namespace sp::walking {

/// The leg geometry the inverse kinematics needs (read off the body).
struct LegGeometry {
  double thigh = 0.0;        ///< hip joint to knee joint [m]
  double shank = 0.0;        ///< knee joint to ankle joint [m]
  double hip_y = 0.0;        ///< lateral offset of each hip joint from the pelvis frame [m]
  double ankle_height = 0.0; ///< ankle joint above the sole [m]
  double foot_center = 0.0;  ///< sole centre ahead of the ankle joint [m]
  double toe = 0.0;          ///< toe edge ahead of the ankle joint [m]
};

struct LipmGaitParams {
  double omega = 4.2;            ///< cycle frequency the LIPM solution is computed for [rad/s]
  double step_length = 0.3;      ///< distance between successive footprints [m]
  double step_width = 0.17;      ///< lateral distance between the feet [m]
  double pelvis_height = 0.78;   ///< hip joints above the ground [m] (at most: see max_extension)
  double max_extension = 0.98;   ///< hip-ankle distance at most this share of the straight leg
  double com_height = 0.85;      ///< LIPM height [m]
  double double_support = 0.1;   ///< fraction of the cycle in each double support, [0, 0.4]
  double foot_lift = 0.05;       ///< swing foot apex [m]
  double swing_end = 0.8;        ///< share of the swing after which the foot moves only down
  double zmp_shift = 0.04;       ///< ZMP travel from heel to toe under a stance foot [m]
  double zmp_inset = 0.0;        ///< lateral ZMP inset from the foot centre [m]
  double sway_scale = 1.0;       ///< lateral CoM motion multiplied by this
  double com_offset = 0.0;       ///< pelvis = CoM - com_offset (x) [m]
  double pelvis_pitch = 0.0;     ///< pelvis pitch (forward positive) [rad]
  double torso_pitch = 0.0;      ///< waist pitch joint target [rad]
  double toe_off = 0.0;          ///< trailing foot plantarflexion at lift-off [rad]
  double heel_strike = 0.0;      ///< leading foot dorsiflexion at touch-down [rad]
  double arm_swing = 0.0;        ///< shoulder pitch swing amplitude [rad]
  double elbow_bias = 0.0;
  double shoulder_roll_bias = 0.0;
  Ramp posture{0.0, 1.0};        ///< initial pose -> standing crouch
  Ramp sway{5.0, 3.0};           ///< lateral ZMP alternation
  Ramp step{10.0, 3.0};          ///< foot lift (stepping in place)
  Ramp walk{20.0, 3.0};          ///< step length
};

/// Per-foot landing offsets added to the pattern's footprints (foot placement feedback).
struct FootOffsets {
  std::array<double, 2> left{0, 0}, right{0, 0};  ///< (x, y) [m]
  bool operator==(const FootOffsets&) const = default;
};

/// What one evaluation produces besides the joint targets (moving frame).
struct LipmPose {
  std::array<double, 3> pelvis{}, left_ankle{}, right_ankle{};
  std::array<double, 2> com{}, com_rate{};  ///< CoM (x, y) and its rate per rad of phase
  double left_swing = -1, right_swing = -1;  ///< swing progress in [0, 1], -1 in stance
  bool reachable = true;                     ///< false: a leg was clamped short of straight
};

class LipmPattern {
 public:
  LipmPattern() = default;
  LipmPattern(const LipmGaitParams& p, const LegGeometry& g, double gravity);

  /// Joint targets at phase phi and time t into y (one entry per 1-DOF joint, `joints` maps
  /// the driven ones); joints the pattern does not drive ramp from `initial` to 0 with the
  /// posture. `offsets` move the footprints (blended in over each swing, held in stance);
  /// pelvis_dz moves the pelvis target up (feedback).
  void eval(const WalkerJoints& joints, double phi, double t, std::span<const double> initial,
            const FootOffsets& offsets_held, const FootOffsets& offsets_live, std::span<double> y,
            LipmPose* pose = nullptr, double pelvis_dz = 0.0) const;

  /// Mean forward speed at phase rate omega [m/s] (2 step lengths per cycle).
  double speed(double omega) const { return p_.step_length * omega / M_PI; }
  const LipmGaitParams& params() const { return p_; }

  /// Swing progress of a foot in [0, 1] at cycle fraction u of that foot (touch-down at 0),
  /// -1 in stance.
  double swing_progress(double u) const;

 private:
  struct Table {
    std::vector<double> v, dv;  ///< value and d/dphi at N samples over a cycle
    double at(double s, bool rate) const;
  };
  double foot_x_unit(double u) const;  ///< foot ankle x per metre of step length
  void leg_ik(const std::array<double, 3>& hip, const std::array<double, 3>& ankle, double foot_pitch,
              double out[5], bool* reachable) const;

  LipmGaitParams p_;
  LegGeometry g_;
  Table com_x_len_, com_x_shift_, com_y_;  ///< CoM per m of step length, per m of zmp_shift, per m of lateral ZMP amplitude
};

}  // namespace sp::walking
