#include "engine/world/joint_actuation.h"

#include <algorithm>
#include <cmath>

namespace sp::world {
namespace {

double clamp_effort(double u, double limit) { return limit > 0 ? std::clamp(u, -limit, limit) : u; }

}  // namespace

double joint_limit_torque(const JointModel& j, const JointState& s, double dt) {
  if (!j.limited) return 0.0;
  const double q = s.q[j.cfg];
  const double d = q < j.lower ? j.lower - q : q > j.upper ? j.upper - q : 0.0;   // toward the range
  if (d == 0.0) return 0.0;
  const double a = std::max(s.inv_inertia[j.dof], 1e-12);
  const double k = kJointLimitStiffness / (dt * dt * a);
  const double c = 2.0 * std::sqrt(k / a) + dt * k;
  return k * d - stabilised_damping(c, a, dt) * s.qd[j.dof];
}

void compute_actuator_torques(const WorldModel& m, const std::vector<JointState>& js, double dt,
                              std::span<const double> signals, const std::vector<engine::SignalSlot>& inputs,
                              std::vector<std::vector<double>>& tau) {
  tau.resize(m.bodies.size());
  for (size_t b = 0; b < m.bodies.size(); ++b) tau[b].assign(m.bodies[b].joints.size(), 0.0);
  for (const PdGroup& g : m.pd) {
    const BodyModel& body = m.bodies[g.body];
    const JointState& s = js[g.body];
    const double* target = g.target >= 0 ? signals.data() + inputs[g.target].offset : g.hold.data();
    const double kd_prime = g.kd + dt * g.kp;
    for (size_t i = 0; i < g.joints.size(); ++i) {
      const JointModel& j = body.joints[g.joints[i]];
      const double e = target[i] - s.q[j.cfg];
      const double u = g.kp * e - stabilised_damping(kd_prime, s.inv_inertia[j.dof], dt) * s.qd[j.dof];
      tau[g.body][g.joints[i]] += clamp_effort(u, g.effort_limit);
    }
  }
  for (const TorqueGroup& g : m.torques) {
    const double* u = signals.data() + inputs[g.torque].offset;
    for (size_t i = 0; i < g.joints.size(); ++i) tau[g.body][g.joints[i]] += u[i];
  }
  for (size_t b = 0; b < m.bodies.size(); ++b)
    for (size_t i = 0; i < tau[b].size(); ++i) tau[b][i] = clamp_effort(tau[b][i], m.bodies[b].joints[i].effort_limit);
}

}  // namespace sp::world
