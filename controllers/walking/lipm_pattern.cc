#include "controllers/walking/lipm_pattern.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

namespace sp::walking {
namespace {

constexpr int kSamples = 1024;

double frac(double x) { return x - std::floor(x); }

/// Minimum-jerk profile on [0, 1]: 0 -> 1 with zero rate and acceleration at both ends.
double min_jerk(double w) {
  w = std::clamp(w, 0.0, 1.0);
  return w * w * w * (10.0 + w * (-15.0 + 6.0 * w));
}

/// Half-cosine 0 -> 1 over [a, b] (0 before, 1 after): the walkers' Ramp.
double smooth(double x, double a, double b) { return Ramp{a, b - a}.at(x); }

Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

}  // namespace

double LipmPattern::Table::at(double s, bool rate) const {
  const std::vector<double>& t = rate ? dv : v;
  const double x = frac(s) * kSamples;
  const int i = std::min(static_cast<int>(x), kSamples - 1);
  const double f = x - i;
  return t[i] * (1.0 - f) + t[(i + 1) % kSamples] * f;
}

double LipmPattern::swing_progress(double u) const {
  const double lo = 0.5 + p_.double_support;
  u = frac(u);
  if (u < lo) return -1.0;
  return (u - lo) / (1.0 - lo);
}

double LipmPattern::foot_x_unit(double u) const {
  const double a = 0.5 + p_.double_support;  // stance from +a to -a, 2 per unit of cycle
  u = frac(u);
  if (u < a) return a - 2.0 * u;
  const double w = (u - a) / (1.0 - a);
  // in the world the foot comes to rest at swing_end and then only comes down
  return -a + 2.0 * min_jerk(w / p_.swing_end) - 2.0 * (u - a);
}

LipmPattern::LipmPattern(const LipmGaitParams& p, const LegGeometry& g, double gravity) : p_(p), g_(g) {
  const double d = p_.double_support;
  // The three ZMP references over a cycle (right foot u = s, left foot u = s + 1/2): per metre
  // of step length (feet positions), per metre of heel-to-toe shift, per metre of lateral
  // amplitude (+1 on the left foot).
  // The three at cycle fraction s:
  auto zmp = [&](double s, double* zl, double* zs, double* zy) {
    const double xr = foot_x_unit(s), xl = foot_x_unit(s + 0.5);
    auto cross = [&](double q, double trail_x, double lead_x, double trail_y, double lead_y) {
      *zl = (1 - q) * trail_x + q * lead_x;
      *zs = (1 - q) * 0.5 - q * 0.5;
      *zy = (1 - q) * trail_y + q * lead_y;
    };
    auto single = [&](double q, double x, double y) {
      *zl = x;
      *zs = q - 0.5;
      *zy = y;
    };
    if (s < d) cross(s / d, xl, xr, 1.0, -1.0);
    else if (s < 0.5) single((s - d) / (0.5 - d), xr, -1.0);
    else if (s < 0.5 + d) cross((s - 0.5) / d, xr, xl, -1.0, 1.0);
    else single((s - 0.5 - d) / (0.5 - d), xl, 1.0);
  };
  // Sample n (at s = n / N) is the mean of the references a quarter sample either side of it,
  // so that a switch that falls on a sample is seen there and not half a sample early.
  std::vector<double> zl(kSamples), zs(kSamples), zy(kSamples);
  for (int n = 0; n < kSamples; ++n) {
    double l0, s0, y0, l1, s1, y1;
    zmp(frac((n - 0.25) / kSamples), &l0, &s0, &y0);
    zmp(frac((n + 0.25) / kSamples), &l1, &s1, &y1);
    zl[n] = 0.5 * (l0 + l1);
    zs[n] = 0.5 * (s0 + s1);
    zy[n] = 0.5 * (y0 + y1);
  }
  // Periodic LIPM solution x'' = w0^2 (x - p): harmonic k of p (frequency k omega) passed with
  // w0^2 / (w0^2 + (k omega)^2); the rate per rad of phase is i k times the harmonic.
  const double w02 = gravity / std::max(p_.com_height, 1e-3);
  std::vector<std::complex<double>> twiddle(kSamples);  // e^(2 pi i m / N)
  for (int m = 0; m < kSamples; ++m) twiddle[m] = std::polar(1.0, 2.0 * M_PI * m / kSamples);
  auto solve = [&](const std::vector<double>& z, Table* out) {
    std::vector<std::complex<double>> c(kSamples / 2 + 1);
    for (int k = 0; k <= kSamples / 2; ++k) {
      std::complex<double> sum = 0.0;
      for (int n = 0; n < kSamples; ++n) sum += z[n] * std::conj(twiddle[(k * n) % kSamples]);
      const double gain = w02 / (w02 + std::pow(k * p_.omega, 2));
      c[k] = sum / double(kSamples) * gain * ((k == 0 || k == kSamples / 2) ? 1.0 : 2.0);
    }
    out->v.assign(kSamples, 0.0);
    out->dv.assign(kSamples, 0.0);
    for (int n = 0; n < kSamples; ++n) {
      for (int k = 0; k <= kSamples / 2; ++k) {
        const std::complex<double> e = c[k] * twiddle[(k * n) % kSamples];
        out->v[n] += e.real();
        out->dv[n] += (std::complex<double>(0.0, k) * e).real();
      }
    }
  };
  solve(zl, &com_x_len_);
  solve(zs, &com_x_shift_);
  solve(zy, &com_y_);
}

void LipmPattern::leg_ik(const std::array<double, 3>& hip, const std::array<double, 3>& ankle, double foot_pitch,
                         double out[5], bool* reachable) const {
  const double A = g_.thigh, B = g_.shank;
  Eigen::Vector3d d = rot_y(p_.pelvis_pitch).transpose() *
                      Eigen::Vector3d(ankle[0] - hip[0], ankle[1] - hip[1], ankle[2] - hip[2]);
  double C = d.norm();
  const double c_max = 0.9995 * (A + B), c_min = std::abs(A - B) + 1e-3 * (A + B);
  if (C > c_max || C < c_min) {
    if (C > c_max) *reachable = false;
    const double target = std::clamp(C, c_min, c_max);
    d = C > 0 ? Eigen::Vector3d(d * (target / C)) : Eigen::Vector3d(0, 0, -target);
    C = target;
  }
  const double knee = std::acos(std::clamp((C * C - A * A - B * B) / (2 * A * B), -1.0, 1.0));
  const double vx = -B * std::sin(knee), vz = -A - B * std::cos(knee);
  const double hip_roll = std::atan2(d.y(), -d.z());
  const double uz = -std::hypot(d.y(), d.z());
  const double hip_pitch = std::remainder(std::atan2(d.x(), uz) - std::atan2(vx, vz), 2 * M_PI);
  const Eigen::Matrix3d M = rot_x(-hip_roll) * rot_y(foot_pitch - p_.pelvis_pitch);
  const double total_pitch = std::atan2(-M(2, 0), M(0, 0));
  const double ankle_roll = std::atan2(-M(1, 2), M(1, 1));
  out[0] = hip_roll;
  out[1] = hip_pitch;
  out[2] = knee;
  out[3] = total_pitch - hip_pitch - knee;
  out[4] = ankle_roll;
}

void LipmPattern::eval(const WalkerJoints& j, double phi, double t, std::span<const double> initial,
                       const FootOffsets& held, const FootOffsets& live, std::span<double> y,
                       LipmPose* pose, double pelvis_dz) const {
  const double g_pose = p_.posture.at(t), g_sway = p_.sway.at(t), g_step = p_.step.at(t), g_walk = p_.walk.at(t);
  const double s = frac(phi / (2 * M_PI));
  const double L = g_walk * p_.step_length, shift = g_walk * p_.zmp_shift;
  const double ay = g_sway * p_.sway_scale * (0.5 * p_.step_width - p_.zmp_inset);
  LipmPose P;
  P.com = {g_.foot_center + L * com_x_len_.at(s, false) + shift * com_x_shift_.at(s, false), ay * com_y_.at(s, false)};
  P.com_rate = {L * com_x_len_.at(s, true) + shift * com_x_shift_.at(s, true), ay * com_y_.at(s, true)};
  P.pelvis = {P.com[0] - p_.com_offset, P.com[1], p_.pelvis_height + pelvis_dz};

  const double d = p_.double_support;
  const double lo = 0.5 + d;  // lift-off in the foot's own cycle
  // One foot: ankle position and foot pitch at its cycle fraction u.
  auto foot = [&](double u, double side, const std::array<double, 2>& off_held, const std::array<double, 2>& off_live,
                  std::array<double, 3>* ankle, double* pitch) {
    u = frac(u);
    const double w = swing_progress(u);
    // Toe-off: the heel rises from 1/2 - d to lift-off, pivoting on the toe; heel strike: the
    // toes are up at touch-down and come down over the first double support, on the heel.
    const double toe = g_walk * p_.toe_off, heel = g_walk * p_.heel_strike;
    auto pivot = [&](double theta, double px) {  // ankle displacement when the foot pitches by theta about px
      return std::array<double, 2>{px - px * std::cos(theta) + g_.ankle_height * std::sin(theta),
                                   px * std::sin(theta) + g_.ankle_height * (std::cos(theta) - 1.0)};
    };
    const double heel_x = -(g_.toe - 2 * g_.foot_center);  // heel edge relative to the ankle (symmetric sole)
    std::array<double, 2> off{off_held[0], off_held[1]};
    std::array<double, 2> dp{0, 0};
    double theta = 0.0, lift = 0.0;
    if (w < 0) {  // stance
      if (u < d) {
        theta = -heel * (1.0 - smooth(u, 0.0, d));
        dp = pivot(theta, heel_x);
      } else {
        theta = toe * smooth(u, 0.5 - d, lo);
        dp = pivot(theta, g_.toe);
      }
    } else {
      const double m = min_jerk(w);
      off = {off_held[0] * (1 - m) + off_live[0] * m, off_held[1] * (1 - m) + off_live[1] * m};
      const auto d_lo = pivot(toe, g_.toe), d_td = pivot(-heel, heel_x);
      dp = {d_lo[0] * (1 - m) + d_td[0] * m, d_lo[1] * (1 - m) + d_td[1] * m};
      theta = toe * (1.0 - smooth(w, 0.0, 0.4)) - heel * smooth(w, 0.6, 1.0);
      lift = g_step * p_.foot_lift * 0.5 * (1.0 - std::cos(2 * M_PI * w));
    }
    *ankle = {L * foot_x_unit(u) + off[0] + dp[0], side * 0.5 * p_.step_width + off[1],
              g_.ankle_height + lift + dp[1]};
    *pitch = theta;
    return w;
  };
  double pitch_l = 0, pitch_r = 0;
  P.right_swing = foot(s, -1.0, held.right, live.right, &P.right_ankle, &pitch_r);
  P.left_swing = foot(s + 0.5, 1.0, held.left, live.left, &P.left_ankle, &pitch_l);

  // The pelvis comes down where a leg could not reach its foot: at most max_extension of the
  // straight leg from each hip to its ankle (both feet, so the height is continuous in phi).
  const double reach = p_.max_extension * (g_.thigh + g_.shank);
  for (const auto& [ankle, side] : {std::pair{P.left_ankle, 1.0}, std::pair{P.right_ankle, -1.0}}) {
    const double dx = ankle[0] - P.pelvis[0], dy = ankle[1] - (P.pelvis[1] + side * g_.hip_y);
    const double h2 = reach * reach - dx * dx - dy * dy;
    P.pelvis[2] = std::min(P.pelvis[2], ankle[2] + (h2 > 0 ? std::sqrt(h2) : 0.0));
  }
  double ql[5], qr[5];
  leg_ik({P.pelvis[0], P.pelvis[1] + g_.hip_y, P.pelvis[2]}, P.left_ankle, pitch_l, ql, &P.reachable);
  leg_ik({P.pelvis[0], P.pelvis[1] - g_.hip_y, P.pelvis[2]}, P.right_ankle, pitch_r, qr, &P.reachable);

  for (size_t i = 0; i < y.size(); ++i) y[i] = (i < initial.size() ? initial[i] : 0.0) * (1.0 - g_pose);
  auto set = [&](WalkerJoints::Id id, double v) {
    if (j.index[id] >= 0) y[j.index[id]] += g_pose * v;
  };
  using W = WalkerJoints;
  set(W::HipRollL, ql[0]); set(W::HipPitchL, ql[1]); set(W::KneeL, ql[2]); set(W::AnklePitchL, ql[3]); set(W::AnkleRollL, ql[4]);
  set(W::HipRollR, qr[0]); set(W::HipPitchR, qr[1]); set(W::KneeR, qr[2]); set(W::AnklePitchR, qr[3]); set(W::AnkleRollR, qr[4]);
  set(W::TorsoPitch, p_.torso_pitch);
  // Arms swing against the leg on their side: back (positive pitch) while that leg is ahead.
  const double a = 0.5 + d;
  set(W::ShoulderPitchL, p_.arm_swing * g_walk * foot_x_unit(s + 0.5) / a);
  set(W::ShoulderPitchR, p_.arm_swing * g_walk * foot_x_unit(s) / a);
  set(W::ShoulderRollL, p_.shoulder_roll_bias);
  set(W::ShoulderRollR, -p_.shoulder_roll_bias);
  set(W::ElbowL, p_.elbow_bias);
  set(W::ElbowR, p_.elbow_bias);
  if (pose) *pose = P;
}

}  // namespace sp::walking
