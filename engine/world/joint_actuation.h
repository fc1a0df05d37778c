// Joint torques of one step: PD servo groups (paper Eq. 15) with stabilised damping,
// direct torque inputs, effort limits, and viscous joint damping (which Bullet's solver
// does not apply itself).
//
// Stabilised PD (docs/physics.md): u = Kp e - kd' qdot / (1 + dt a_ii kd'), kd' = Kd + dt Kp,
// a_ii = (M^-1)_ii. Only the damping is made implicit; the stiffness Kp e stays explicit,
// so the static stiffness is the paper's.
#pragma once

#include <span>
#include <vector>

#include "engine/world/world_model.h"

namespace sp::world {

/// The stabilised damping coefficient applied to qdot for a damping kd at inverse inertia a.
inline double stabilised_damping(double kd, double a, double dt) { return kd / (1.0 + dt * a * kd); }

/// Actuator torque of every 1-DOF joint of every body (index: body, then joint), after
/// limits. q, qd and a are per body, in Bullet dof order.
struct JointState {
  std::span<const double> q, qd, inv_inertia;
};

/// Computes actuator torques (PD + direct, limited) into `tau` (per body, per joint).
void compute_actuator_torques(const WorldModel& m, const std::vector<JointState>& js, double dt,
                              std::span<const double> signals, const std::vector<engine::SignalSlot>& inputs,
                              std::vector<std::vector<double>>& tau);

/// Passive viscous damping torque of joint j (stabilised the same way).
inline double joint_damping_torque(const JointModel& j, const JointState& s, double dt) {
  return j.damping > 0 ? -stabilised_damping(j.damping, s.inv_inertia[j.dof], dt) * s.qd[j.dof] : 0.0;
}

/// The joint limit as a one-sided spring-damper, the stiffest the step allows: outside
/// [lower, upper] by d, torque k d - c' qdot with k = kJointLimitStiffness / (dt^2 a_ii) (a
/// quarter of the explicit bound omega dt = 2: omega dt = 0.5) and c = 2 sqrt(k / a_ii)
/// (critical), stabilised as the PD's damping. Zero inside the limits.
inline constexpr double kJointLimitStiffness = 0.25;
double joint_limit_torque(const JointModel& j, const JointState& s, double dt);

}  // namespace sp::world
