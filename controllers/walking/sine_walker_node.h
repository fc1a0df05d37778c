// Factories of the walking area's node kinds (registered in controllers/walking/register.cc).
#pragma once

#include <memory>
#include <string>

#include "controllers/common/node_params.h"
#include "controllers/walking/balance.h"
#include "controllers/walking/body_joints.h"
#include "controllers/walking/sine_pattern.h"
#include "engine/plugin/node.h"

namespace sp::walking {

/// The node's `body` and the walker's joints in it; false after an error at `body`.
bool walker_body(controllers::NodeParams& r, BodyJoints* body, WalkerJoints* joints);

/// Reads balance_roll, balance_roll_rate, balance_pitch, balance_pitch_rate (default 0).
BalanceGains read_balance_gains(controllers::NodeParams& r);

/// Reads a ramp's `<prefix>_start` and `<prefix>_ramp` (fallback: `fallback`'s).
Ramp read_ramp(controllers::NodeParams& r, const std::string& prefix, Ramp fallback);

/// Reads the four ramps of a walking pattern (posture, sway, step, walk) into p, the defaults
/// being a default-constructed P's.
template <class P>
void read_walker_ramps(controllers::NodeParams& r, P* p) {
  const P d;
  p->posture = read_ramp(r, "posture", d.posture);
  p->sway = read_ramp(r, "sway", d.sway);
  p->step = read_ramp(r, "step", d.step);
  p->walk = read_ramp(r, "walk", d.walk);
}

/// Reads every sine_pattern parameter of a node (angles rad, times s); false after errors.
bool read_sine_pattern(controllers::NodeParams& r, SinePatternParams* p);

/// `sine_walker`: joint targets y of the sinusoidal walking pattern of a phase signal.
std::unique_ptr<engine::Node> make_sine_walker(const spec::Node& n, engine::BuildContext& ctx);

/// `lipm_walker`: joint targets y of the stepping pattern of lipm_pattern.h (footprints, LIPM
/// centre of mass, leg inverse kinematics) with ankle balance and foot placement feedback.
std::unique_ptr<engine::Node> make_lipm_walker(const spec::Node& n, engine::BuildContext& ctx);

/// `observed_motion`: a synthetic observed walker, y = g(phi_h, w_h) of a pattern model with
/// styles and speeds switched at given times (the test data of Sec. 4.3).
std::unique_ptr<engine::Node> make_observed_motion(const spec::Node& n, engine::BuildContext& ctx);

/// `tracking_error`: E(t) = |a - b| / D of two joint vectors (Fig. 11).
std::unique_ptr<engine::Node> make_tracking_error(const spec::Node& n, engine::BuildContext& ctx);

/// `ankle_balance`: a joint target vector with the balance feedback of balance.h added.
std::unique_ptr<engine::Node> make_ankle_balance(const spec::Node& n, engine::BuildContext& ctx);

/// `recorded_pattern`: the joint pattern of a recorded walk at a phase signal (the simulated
/// user's intended motion, Sec. 4.4).
std::unique_ptr<engine::Node> make_recorded_pattern(const spec::Node& n, engine::BuildContext& ctx);

/// `signal_blend`: y = (1 - g(t)) a + g(t) b, g a smooth ramp (hand-over between references).
std::unique_ptr<engine::Node> make_signal_blend(const spec::Node& n, engine::BuildContext& ctx);
/// `signal_sum`: y = a + gain (b - c), c optional (a reference plus another node's correction).
std::unique_ptr<engine::Node> make_signal_sum(const spec::Node& n, engine::BuildContext& ctx);

}  // namespace sp::walking
