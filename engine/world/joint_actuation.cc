#include "engine/world/joint_actuation.h"

#include <algorithm>
#include <cmath>

namespace sp::world {
namespace {

double clamp_effort(double u, double limit) { return limit > 0 ? std::clamp(u, -limit, limit) : u; }

}  // namespace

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
