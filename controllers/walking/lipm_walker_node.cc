// The `lipm_walker` controller node: the stepping pattern of lipm_pattern.h at the phase of
// its own CoP-coupled oscillator (walker_phase.h), with two feedbacks on the body's state:
// the ankle strategy of balance.h (base roll and pitch on the ankles) and foot placement
// (each swing foot's landing point moves by k (v - v_ref) with the pelvis velocity error,
// low-passed, blended in over the swing and held through the stance that follows).
#include <algorithm>
#include <cmath>

#include "controllers/walking/balance.h"
#include "controllers/walking/body_joints.h"
#include "controllers/walking/lipm_pattern.h"
#include "controllers/walking/sine_walker_node.h"
#include "controllers/walking/walker_phase.h"

namespace sp::walking {
namespace {

struct Feedback {
  engine::InputId rpy = -1, angvel = -1, linvel = -1, pos = -1, quat_l = -1, quat_r = -1;
  double yaw = 0.0;                ///< heading feedback gain on the hip yaws (0: off)
  double hip_roll = 0.0, hip_pitch = 0.0;  ///< hip strategy on a stance leg [rad/rad]
  double hip_roll_rate = 0.0, hip_pitch_rate = 0.0;  ///< and on the base's roll and pitch rates [s]
  double height_damping = 0.0;     ///< pelvis target per m/s of pelvis vertical velocity [s]
  double swing_level = 0.0;        ///< a swing leg's hips take this share of the base tilt out
  bool stance_only = false;        ///< ankle strategy on stance legs only (false: both, as sine_walker)
  BalanceGains balance;
  double k_x = 0.0, k_y = 0.0;     ///< foot placement [m per m/s]
  double k_py = 0.0;               ///< foot placement on the lateral position error [m per m]
  double tau_pos = 1.5;            ///< low-pass of the lateral position error [s]
  double tau = 0.1;                ///< low-pass of the velocity error [s]
  double limit = 0.1;              ///< |offset| limit per axis [m]
};

// State: phase, filtered velocity error (2), held offsets L (2), R (2), swing flags L, R.
enum : int { kPhi, kErrX, kErrY, kHeldLx, kHeldLy, kHeldRx, kHeldRy, kSwingL, kSwingR, kErrPy, kStateSize };

class LipmWalkerNode : public engine::Node {
 public:
  LipmWalkerNode(LipmPattern pat, WalkerJoints j, std::vector<double> initial, WalkerPhase src, Feedback fb,
                 engine::SignalSlot y, engine::SignalSlot pattern, engine::SignalSlot phase_out,
                 engine::SignalSlot speed_out, engine::SignalSlot offsets_out)
      : pat_(std::move(pat)), joints_(j), initial_(std::move(initial)), src_(src), fb_(fb), y_(y),
        pattern_(pattern), phase_out_(phase_out), speed_out_(speed_out), offsets_out_(offsets_out) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }
  int state_size() const override { return kStateSize; }
  void init(std::span<double> state, std::span<double> signals) const override {
    std::fill(state.begin(), state.end(), 0.0);
    state[kPhi] = src_.initial;
    signals[phase_out_.offset] = src_.initial;
    pat_.eval(joints_, src_.initial, 0.0, initial_, {}, {}, signals.subspan(y_.offset, y_.size));
    pat_.eval(joints_, src_.initial, 0.0, initial_, {}, {}, signals.subspan(pattern_.offset, pattern_.size));
  }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    std::span<double> st = ctx.state;
    double rate = 0.0;
    const double phi = src_.take(ctx, &rate);
    if (!std::isfinite(phi)) return engine::StepStatus::fail("the controller phase is not finite");
    ctx.signals[phase_out_.offset] = phi;
    const double g_step = pat_.params().step.at(ctx.t);

    FootOffsets held{{st[kHeldLx], st[kHeldLy]}, {st[kHeldRx], st[kHeldRy]}};
    LipmPose pose;
    std::span<double> pattern = ctx.out(pattern_);
    pat_.eval(joints_, phi, ctx.t, initial_, held, held, pattern, &pose);
    FootOffsets live = held;
    if (fb_.linvel >= 0 && (fb_.k_x != 0.0 || fb_.k_y != 0.0)) {
      // Reference pelvis velocity of the pattern at this phase and rate (world frame, the
      // moving frame advancing at the mean speed).
      const double v_ref_x = pat_.params().walk.at(ctx.t) * pat_.speed(rate) + pose.com_rate[0] * rate;
      const double v_ref_y = pose.com_rate[1] * rate;
      std::span<const double> v = ctx.in(fb_.linvel);
      const double a = std::clamp(ctx.dt / std::max(fb_.tau, ctx.dt), 0.0, 1.0);
      if (std::isfinite(v[0]) && std::isfinite(v[1])) {
        st[kErrX] += a * ((v[0] - v_ref_x) - st[kErrX]);
        st[kErrY] += a * ((v[1] - v_ref_y) - st[kErrY]);
      }
      const double ox = std::clamp(g_step * fb_.k_x * st[kErrX], -fb_.limit, fb_.limit);
      double ey = fb_.k_y * st[kErrY];
      if (fb_.pos >= 0) {  // the lateral position error, averaged over about a cycle
        const double py = ctx.in(fb_.pos)[1];
        const double ap = std::clamp(ctx.dt / std::max(fb_.tau_pos, ctx.dt), 0.0, 1.0);
        if (std::isfinite(py)) st[kErrPy] += ap * ((py - pose.pelvis[1]) - st[kErrPy]);
        ey += fb_.k_py * st[kErrPy];
      }
      const double oy = std::clamp(g_step * ey, -fb_.limit, fb_.limit);
      // A foot in swing takes the live offset; at touch-down it is held for the stance.
      auto foot = [&](double swing, int flag, int hx, int hy, std::array<double, 2>* l) {
        if (swing >= 0) {
          *l = {ox, oy};
          st[flag] = 1.0;
        } else if (st[flag] != 0.0) {
          // the swing ended during the last step: hold what it landed with
          st[flag] = 0.0;
          st[hx] = ox;
          st[hy] = oy;
        }
      };
      foot(pose.left_swing, kSwingL, kHeldLx, kHeldLy, &live.left);
      foot(pose.right_swing, kSwingR, kHeldRx, kHeldRy, &live.right);
    }
    // Active damping of the body's bounce on its servo: the pelvis target moves against the
    // pelvis' vertical velocity.
    double dz = 0.0;
    if (fb_.height_damping != 0.0 && fb_.linvel >= 0) {
      const double vz = ctx.in(fb_.linvel)[2];
      if (std::isfinite(vz)) dz = std::clamp(-fb_.height_damping * vz, -0.03, 0.03) * pat_.params().sway.at(ctx.t);
    }
    std::span<double> y = ctx.out(y_);
    if (dz == 0.0 && live == held) std::copy(pattern.begin(), pattern.end(), y.begin());  // the same evaluation
    else pat_.eval(joints_, phi, ctx.t, initial_, held, live, y, nullptr, dz);
    const double cycles = phi / (2 * M_PI), s = cycles - std::floor(cycles);   // fraction of the cycle
    if (fb_.yaw != 0.0) add_heading(ctx, pose, s, y);   // the factory required its inputs
    if (fb_.rpy >= 0 || fb_.angvel >= 0) add_posture(ctx, pose, s, y);
    ctx.signals[speed_out_.offset] = pat_.params().walk.at(ctx.t) * pat_.speed(rate);
    std::span<double> off = ctx.out(offsets_out_);
    off[0] = live.left[0]; off[1] = live.left[1]; off[2] = live.right[0]; off[3] = live.right[1];
    return engine::StepStatus::fine();
  }

 private:
  // A leg's swing weight: 1 in swing (from 30 % of it), 0 in stance, blended over the first
  // 30 % of the swing and back over the first double support.
  double swing_weight(double swing, double u) const {
    const double d = pat_.params().double_support;
    const Ramp unit{0.0, 1.0};
    if (swing >= 0) return unit.at(swing / 0.3);
    u -= std::floor(u);
    return u < d ? 1.0 - unit.at(u / std::max(d, 1e-9)) : 0.0;
  }
  // Posture feedback on the base's roll and pitch (and their rates): on a stance leg the
  // ankle strategy (balance.h gains on the ankle roll and pitch) and the hip strategy (the
  // hip roll and pitch turn the pelvis back to level, hip_roll/hip_pitch gains); a swing leg's
  // hips take the tilt out of its foot's path (q -= tilt, swing_level gain).
  void add_posture(const engine::StepContext& ctx, const LipmPose& pose, double s, std::span<double> y) const {
    std::span<const double> rpy = fb_.rpy >= 0 ? ctx.in(fb_.rpy) : std::span<const double>{};
    std::span<const double> w = fb_.angvel >= 0 ? ctx.in(fb_.angvel) : std::span<const double>{};
    const double roll = rpy.size() >= 2 ? rpy[0] : 0.0, pitch = rpy.size() >= 2 ? rpy[1] : 0.0;
    const double roll_rate = w.size() >= 2 ? w[0] : 0.0, pitch_rate = w.size() >= 2 ? w[1] : 0.0;
    if (!std::isfinite(roll + pitch + roll_rate + pitch_rate)) return;
    const double gate = pat_.params().sway.at(ctx.t);
    const BalanceGains& b = fb_.balance;
    const double ankle_roll = gate * (b.roll * roll + b.roll_rate * roll_rate);
    const double ankle_pitch = gate * (b.pitch * pitch + b.pitch_rate * pitch_rate);
    using W = WalkerJoints;
    auto add = [&](W::Id id, double v) {
      if (joints_.index[id] >= 0) y[joints_.index[id]] += v;
    };
    auto leg = [&](double sigma, W::Id ar, W::Id ap, W::Id hr, W::Id hp) {
      add(ar, (1.0 - sigma) * ankle_roll);
      add(ap, (1.0 - sigma) * ankle_pitch);
      add(hr, gate * ((1.0 - sigma) * (fb_.hip_roll * roll + fb_.hip_roll_rate * roll_rate) - sigma * fb_.swing_level * roll));
      add(hp, gate * ((1.0 - sigma) * (fb_.hip_pitch * pitch + fb_.hip_pitch_rate * pitch_rate) - sigma * fb_.swing_level * pitch));
    };
    const double sr = fb_.stance_only ? swing_weight(pose.right_swing, s) : 0.0;
    const double sl = fb_.stance_only ? swing_weight(pose.left_swing, s + 0.5) : 0.0;
    leg(sr, W::AnkleRollR, W::AnklePitchR, W::HipRollR, W::HipPitchR);
    leg(sl, W::AnkleRollL, W::AnklePitchL, W::HipRollL, W::HipPitchL);
  }

  // Heading: a swing leg's hip yaw turns its foot to land along the walking direction
  // (q = -yaw_pelvis), a stance leg's turns the pelvis back to it over the foot
  // (q = yaw_foot), weighted by swing_weight. s: the fraction of the cycle.
  void add_heading(const engine::StepContext& ctx, const LipmPose& pose, double s, std::span<double> y) const {
    auto yaw_of = [](std::span<const double> q) {  // x, y, z, w
      return std::atan2(2.0 * (q[3] * q[2] + q[0] * q[1]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
    };
    const double psi_p = ctx.in(fb_.rpy)[2];
    const double g = fb_.yaw * pat_.params().step.at(ctx.t);
    auto leg = [&](double swing, double u, engine::InputId quat, WalkerJoints::Id id) {
      if (joints_.index[id] < 0) return;
      const double sigma = swing_weight(swing, u);
      const double psi_f = yaw_of(ctx.in(quat));
      const double q = (1.0 - sigma) * std::remainder(psi_f, 2 * M_PI) - sigma * psi_p;
      if (std::isfinite(q)) y[joints_.index[id]] += g * std::clamp(q, -0.5, 0.5);
    };
    leg(pose.right_swing, s, fb_.quat_r, WalkerJoints::HipYawR);
    leg(pose.left_swing, s + 0.5 - std::floor(s + 0.5), fb_.quat_l, WalkerJoints::HipYawL);
  }

  LipmPattern pat_;
  WalkerJoints joints_;
  std::vector<double> initial_;
  WalkerPhase src_;
  Feedback fb_;
  engine::SignalSlot y_, pattern_, phase_out_, speed_out_, offsets_out_;
};

// The leg geometry from the body: the knee and ankle joint origins, the hip joint's lateral
// offset, the sole contacts of the left foot.
bool leg_geometry(controllers::NodeParams& r, const spec::Body& b, LegGeometry* g) {
  auto link = [&](const char* name) -> const spec::Link* {
    const int i = b.find_link(name);
    return i >= 0 ? &b.links[i] : nullptr;
  };
  const spec::Link *hip = link("l_hip_yaw"), *knee = link("l_knee"), *ankle = link("l_ankle_pitch"), *foot = link("l_foot");
  if (!hip) hip = link("l_hip_roll");
  if (!hip || !knee || !ankle || !foot) {
    r.error("body", "body '" + b.name + "' needs links l_hip_yaw (or l_hip_roll), l_knee, l_ankle_pitch and l_foot "
                    "for the stepping walker's leg geometry (docs/walking.md)");
    return false;
  }
  g->hip_y = hip->origin[1];
  g->thigh = std::hypot(knee->origin[0], knee->origin[1], knee->origin[2]);
  g->shank = std::hypot(ankle->origin[0], ankle->origin[1], ankle->origin[2]);
  double xmin = 1e300, xmax = -1e300, zmin = 1e300;
  for (const spec::Point& p : foot->points) {
    if (!p.contact) continue;
    xmin = std::min(xmin, p.pos[0]);
    xmax = std::max(xmax, p.pos[0]);
    zmin = std::min(zmin, p.pos[2]);
  }
  if (xmin > xmax) {
    r.error("body", "link l_foot of body '" + b.name + "' has no contact points (the sole the walker steps on)");
    return false;
  }
  g->ankle_height = -zmin;
  g->foot_center = 0.5 * (xmin + xmax);
  g->toe = xmax;
  if (!(g->thigh > 0 && g->shank > 0 && g->ankle_height > 0)) {
    r.error("body", "body '" + b.name + "': the leg's thigh, shank and ankle height must be positive");
    return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<engine::Node> make_lipm_walker(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  BodyJoints body;
  WalkerJoints joints;
  if (!walker_body(r, &body, &joints)) return nullptr;
  LegGeometry geo;
  if (!leg_geometry(r, *ctx.scene().find_body(r.text("body")), &geo)) return nullptr;
  WalkerPhase src;
  if (!read_walker_phase(r, ctx, &src)) return nullptr;
  LipmGaitParams p, d;
  p.omega = src.omega;
  p.step_length = r.number("step_length", d.step_length);
  p.step_width = r.number("step_width", d.step_width);
  p.pelvis_height = r.number("pelvis_height", d.pelvis_height);
  p.com_height = r.number("com_height", 0.0);
  if (p.com_height <= 0.0) p.com_height = p.pelvis_height + 0.07;
  p.double_support = r.number("double_support", d.double_support);   // schema: [0, 0.4]
  p.max_extension = r.number("max_extension", d.max_extension);   // schema: [0.5, 0.9995]
  p.foot_lift = r.number("foot_lift", d.foot_lift);
  p.swing_end = r.number("swing_end", d.swing_end);   // schema: [0.25, 1]
  p.zmp_shift = r.number("zmp_shift", d.zmp_shift);
  p.zmp_inset = r.number("zmp_inset", d.zmp_inset);
  p.sway_scale = r.number("sway_scale", d.sway_scale);
  p.com_offset = r.number("com_offset", d.com_offset);
  p.pelvis_pitch = r.number("pelvis_pitch", d.pelvis_pitch);
  p.torso_pitch = r.number("torso_pitch_bias", d.torso_pitch);
  p.toe_off = r.number("toe_off", d.toe_off);
  p.heel_strike = r.number("heel_strike", d.heel_strike);
  p.arm_swing = r.number("arm_swing", d.arm_swing);
  p.elbow_bias = r.number("elbow_bias", d.elbow_bias);
  p.shoulder_roll_bias = r.number("shoulder_roll_bias", d.shoulder_roll_bias);
  read_walker_ramps(r, &p);
  if (!(p.pelvis_height > geo.ankle_height && p.pelvis_height < geo.ankle_height + geo.thigh + geo.shank))
    r.error("pelvis_height", "pelvis_height must lie between the ankle height and the straight leg's hip height (" +
                                 std::to_string(geo.ankle_height + geo.thigh + geo.shank) + " m)");
  if (!(p.omega > 0.0)) r.error("omega", "omega must be positive (the cycle frequency the pattern is computed for)");
  Feedback fb;
  fb.balance = read_balance_gains(r);
  fb.k_x = r.number("placement_x", 0.0);
  fb.k_y = r.number("placement_y", 0.0);
  fb.tau = r.number("placement_filter", fb.tau);
  fb.limit = r.number("placement_limit", fb.limit);
  if (!r.ok()) return nullptr;
  if (const std::string s = r.text("base_rpy"); !s.empty()) fb.rpy = ctx.input(s, 3, r.span("base_rpy"));
  if (const std::string s = r.text("base_angvel"); !s.empty()) fb.angvel = ctx.input(s, 3, r.span("base_angvel"));
  fb.yaw = r.number("heading_gain", 0.0);
  fb.k_py = r.number("placement_py", 0.0);
  fb.hip_roll = r.number("hip_roll_gain", 0.0);
  fb.hip_pitch = r.number("hip_pitch_gain", 0.0);
  fb.hip_roll_rate = r.number("hip_roll_rate", 0.0);
  fb.hip_pitch_rate = r.number("hip_pitch_rate", 0.0);
  fb.swing_level = r.number("swing_level", 0.0);
  fb.height_damping = r.number("height_damping", 0.0);
  fb.stance_only = r.flag("balance_stance_only", false);
  fb.tau_pos = r.number("placement_py_filter", fb.tau_pos);
  if (const std::string s = r.text("base_pos"); !s.empty()) fb.pos = ctx.input(s, 3, r.span("base_pos"));
  if (fb.k_py != 0.0 && fb.pos < 0) r.error("placement_py", "lateral position feedback needs base_pos (the body's base.pos)");
  if (const std::string s = r.text("left_foot_quat"); !s.empty()) fb.quat_l = ctx.input(s, 4, r.span("left_foot_quat"));
  if (const std::string s = r.text("right_foot_quat"); !s.empty()) fb.quat_r = ctx.input(s, 4, r.span("right_foot_quat"));
  if (fb.yaw != 0.0 && (fb.quat_l < 0 || fb.quat_r < 0 || fb.rpy < 0))
    r.error("heading_gain", "heading feedback needs base_rpy, left_foot_quat and right_foot_quat (the feet's .quat)");
  if (const std::string s = r.text("base_linvel"); !s.empty()) fb.linvel = ctx.input(s, 3, r.span("base_linvel"));
  if ((fb.k_x != 0.0 || fb.k_y != 0.0 || fb.height_damping != 0.0) && fb.linvel < 0)
    r.error("placement_x", "foot placement needs base_linvel (the body's base.linvel)");
  if (!r.ok()) return nullptr;
  const double gravity = std::hypot(ctx.scene().gravity[0], ctx.scene().gravity[1], ctx.scene().gravity[2]);
  LipmPattern pat(p, geo, gravity > 0 ? gravity : 9.81);
  const int size = static_cast<int>(body.names.size());
  engine::SignalSlot y = ctx.output(n.name, "y", size, false, n.span);
  engine::SignalSlot pt = ctx.output(n.name, "pattern", size, false, n.span);
  engine::SignalSlot ph = ctx.output(n.name, "phase", 1, true, n.span);
  engine::SignalSlot sp = ctx.output(n.name, "speed", 1, false, n.span);
  engine::SignalSlot of = ctx.output(n.name, "offsets", 4, false, n.span);
  if (!y.valid() || !pt.valid() || !ph.valid() || !sp.valid() || !of.valid()) return nullptr;
  return std::make_unique<LipmWalkerNode>(std::move(pat), joints, body.initial, src, fb, y, pt, ph, sp, of);
}

}  // namespace sp::walking
