// WorldSim: one run's btMultiBodyDynamicsWorld, its state I/O and the fixed step.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/sensors/publish_body.h"
#include "engine/world/body_kinematics.h"
#include "engine/world/bullet.h"
#include "engine/world/bullet_ground.h"
#include "engine/world/coupling_force.h"
#include "engine/world/direct_step.h"
#include "engine/world/divergence.h"
#include "engine/world/ground_contact.h"
#include "engine/world/inverse_inertia.h"
#include "engine/world/joint_actuation.h"
#include "engine/world/multibody_factory.h"
#include "engine/world/world_model.h"

namespace sp::world {

struct WorldSim::Impl {
  const WorldModel& model;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btMultiBody>> bodies;
  std::unique_ptr<BulletGround> bullet_ground;
  std::vector<BodyKinematics> kin;
  std::vector<std::vector<double>> inv_inertia;     // PD cache per body (part of the state)
  InverseInertiaScratch inv_inertia_scratch;
  sensors::PublishScratch publish_scratch;
  std::vector<BodyContact> contact;                 // for the current state, if forces_valid
  std::vector<CouplingForce> coupling;
  std::vector<std::array<double, 9>> coupling_w;    // stable couplings' W cache (part of the state)
  bool forces_valid = false;
  double forces_dt = 0.0;
  std::vector<double> initial;
  std::vector<std::vector<double>> tau;             // actuator torques of the last step
  std::vector<std::vector<double>> q;               // joint positions per body (scratch)
  std::vector<JointState> joint_state;
  bool direct = false;                              // steps bypass stepSimulation (world.h)
  DirectStepper stepper;
  const double* unpublished_marked = nullptr;       // signal vector whose unpublished slots are NaN

  // Sets the signals that no reader uses (WorldModel::unpublished) to NaN, once per signal
  // vector: they are never written, so no stale value can pass for a current one.
  void mark_unpublished(std::span<double> signals) {
    if (unpublished_marked == signals.data()) return;
    for (const engine::SignalSlot& s : model.unpublished)
      std::fill_n(signals.begin() + s.offset, s.size, std::numeric_limits<double>::quiet_NaN());
    unpublished_marked = signals.data();
  }

  Impl(const WorldModel& m, Stepping stepping) : model(m) {
    world.setGravity(to_bt(m.gravity));
    for (const BodyModel& b : m.bodies) {
      bodies.push_back(make_multibody(b, m.rk4, m.max_joint_speed));
      world.addMultiBody(bodies.back().get());
    }
    if (m.ground.model == spec::Ground::Model::Bullet) bullet_ground = std::make_unique<BulletGround>(m, bodies, world);
    direct = stepping == Stepping::Auto && !m.rk4 && DirectStepper::applies(world);
    kin.resize(m.bodies.size());
    set_needed_links();
    contact.resize(m.bodies.size());
    coupling.resize(m.couplings.size());
    coupling_w.assign(m.couplings.size(), {});
    inv_inertia.resize(m.bodies.size());
    q.resize(m.bodies.size());
    tau.resize(m.bodies.size());
    for (size_t i = 0; i < m.bodies.size(); ++i) {
      inv_inertia[i].assign(m.bodies[i].n_dofs, 0.0);
      tau[i].assign(m.bodies[i].joints.size(), 0.0);
    }
    initial.assign(m.state_size, 0.0);
    for (const BodyModel& b : m.bodies) initial_body_state(b, block(initial, b));
    load(initial);
    refresh_inverse_inertia();
    save(initial);
  }

  // World-frame rotations and velocities are computed for the links that something reads
  // every step: the base, contact links, coupled links and links whose signals are published.
  void set_needed_links() {
    std::vector<std::vector<char>> needed(model.bodies.size());
    for (size_t i = 0; i < model.bodies.size(); ++i) {
      const BodyModel& b = model.bodies[i];
      needed[i].assign(b.links.size(), 0);
      needed[i][0] = 1;
      for (const ContactLink& c : b.contact_links) needed[i][c.link] = 1;
      for (size_t l = 0; l < b.links.size(); ++l)
        if (b.signals.links[l].published()) needed[i][l] = 1;
    }
    for (const CouplingModel& c : model.couplings) {
      needed[c.body_a][c.link_a] = 1;
      needed[c.body_b][c.link_b] = 1;
    }
    for (size_t i = 0; i < model.bodies.size(); ++i) kin[i].set_needed(std::move(needed[i]));
  }

  ~Impl() {
    bullet_ground.reset();
    for (auto& mb : bodies) world.removeMultiBody(mb.get());
  }

  static std::span<double> block(std::span<double> s, const BodyModel& b) {
    return s.subspan(b.state_offset, b.state_size());
  }

  void load(std::span<const double> s) {
    for (size_t i = 0; i < model.bodies.size(); ++i) {
      const BodyModel& b = model.bodies[i];
      std::span<const double> blk = s.subspan(b.state_offset, b.state_size());
      write_multibody_state(b, blk, *bodies[i]);
      const int c = inertia_cache_offset(b);
      std::copy(blk.begin() + c, blk.begin() + c + b.n_dofs, inv_inertia[i].begin());
    }
    for (size_t c = 0; c < model.couplings.size(); ++c)
      if (model.couplings[c].cache_offset >= 0)
        std::copy_n(s.begin() + model.couplings[c].cache_offset, 9, coupling_w[c].begin());
    refresh_kinematics();
  }

  void save(std::span<double> s) const {
    for (size_t i = 0; i < model.bodies.size(); ++i) {
      const BodyModel& b = model.bodies[i];
      std::span<double> blk = block(s, b);
      read_multibody_state(b, *bodies[i], blk);
      std::copy(inv_inertia[i].begin(), inv_inertia[i].end(), blk.begin() + inertia_cache_offset(b));
    }
    for (size_t c = 0; c < model.couplings.size(); ++c)
      if (model.couplings[c].cache_offset >= 0)
        std::copy(coupling_w[c].begin(), coupling_w[c].end(), s.begin() + model.couplings[c].cache_offset);
  }

  void refresh_kinematics() {
    for (size_t i = 0; i < bodies.size(); ++i) kin[i].refresh(*bodies[i]);
    if (bullet_ground) bullet_ground->sync_colliders(bodies);
    forces_valid = false;
  }

  void refresh_inverse_inertia() {
    for (size_t i = 0; i < bodies.size(); ++i)
      if (model.bodies[i].n_dofs > 0) inverse_inertia_diagonal(*bodies[i], inv_inertia[i], inv_inertia_scratch);
    // A stable coupling's W = W_a + W_b at its two points, from the same articulated-body
    // caches (a body without joints has none yet: its pass runs here).
    for (size_t c = 0; c < model.couplings.size(); ++c) {
      const CouplingModel& cm = model.couplings[c];
      if (!cm.stable) continue;
      coupling_w[c].fill(0.0);
      add_point_inverse_inertia(*bodies[cm.body_a], cm.link_a - 1, kin[cm.body_a].point(cm.link_a, cm.r_a), coupling_w[c].data(),
                                inv_inertia_scratch, model.bodies[cm.body_a].n_dofs == 0);
      add_point_inverse_inertia(*bodies[cm.body_b], cm.link_b - 1, kin[cm.body_b].point(cm.link_b, cm.r_b), coupling_w[c].data(),
                                inv_inertia_scratch, model.bodies[cm.body_b].n_dofs == 0);
    }
  }

  // Contact and coupling forces depend only on the state (and dt): computed once per step,
  // by publish_sensors or by step, whichever comes first.
  void ensure_forces(double dt) {
    if (forces_valid && forces_dt == dt) return;
    if (model.ground.model == spec::Ground::Model::SpringDamper)
      for (size_t i = 0; i < bodies.size(); ++i)
        compute_ground_contact(model.bodies[i], kin[i], model.ground, dt, contact[i]);
    for (size_t c = 0; c < model.couplings.size(); ++c) coupling[c] = compute_coupling(model.couplings[c], kin, dt, coupling_w[c].data());
    forces_valid = true;
    forces_dt = dt;
  }

  // Adds a force and a torque about the COM to a link (spec index; 0 = the base).
  void add_wrench(int body, int link, const btVector3& f, const btVector3& torque) {
    btMultiBody& mb = *bodies[body];
    if (link == 0) {
      mb.addBaseForce(f);
      mb.addBaseTorque(torque);
    } else {
      mb.addLinkForce(link - 1, f);
      mb.addLinkTorque(link - 1, torque);
    }
  }

  // Adds force f at world point p (Bullet applies link forces at the COM: r x f is added).
  void add_force(int body, int link, const btVector3& f, const btVector3& p) {
    add_wrench(body, link, f, (p - kin[body].links()[link].com).cross(f));
  }

  void apply_contact_and_couplings(std::span<double> signals) {
    if (model.ground.model == spec::Ground::Model::SpringDamper)
      for (size_t i = 0; i < bodies.size(); ++i) {
        const BodyModel& b = model.bodies[i];
        for (size_t c = 0; c < b.contact_links.size(); ++c)
          add_wrench(static_cast<int>(i), b.contact_links[c].link, contact[i].link_force[c], contact[i].link_torque[c]);
      }
    for (size_t c = 0; c < model.couplings.size(); ++c) {
      const CouplingModel& cm = model.couplings[c];
      const CouplingForce& f = coupling[c];
      add_force(cm.body_b, cm.link_b, f.force_b, f.point_b);
      add_force(cm.body_a, cm.link_a, -f.force_b, f.point_a);
      if (!cm.force.valid()) continue;
      signals[cm.force.offset] = f.force_b.x();
      signals[cm.force.offset + 1] = f.force_b.y();
      signals[cm.force.offset + 2] = f.force_b.z();
    }
  }

  void apply_joint_torques(double dt, std::span<double> signals, const std::vector<engine::SignalSlot>& inputs) {
    joint_state.resize(bodies.size());
    for (size_t i = 0; i < bodies.size(); ++i) {
      const BodyModel& b = model.bodies[i];
      const btMultiBody& mb = *bodies[i];
      q[i].resize(b.n_pos_vars);
      for (const JointModel& j : b.joints) q[i][j.cfg] = mb.getLink(j.link - 1).m_jointPos[0];
      // qdot straight from Bullet's velocity vector (base twist first, then the joint dofs)
      joint_state[i] = {q[i], std::span<const double>(mb.getVelocityVector() + 6, b.n_dofs), inv_inertia[i]};
    }
    compute_actuator_torques(model, joint_state, dt, signals, inputs, tau);
    for (size_t i = 0; i < bodies.size(); ++i) {
      const BodyModel& b = model.bodies[i];
      const sensors::BodySignals& s = b.signals;
      btMultiBody& mb = *bodies[i];
      double total = 0.0;
      for (size_t k = 0; k < b.joints.size(); ++k) {
        const JointModel& j = b.joints[k];
        // what btMultiBody::addJointTorque does, inline
        mb.getLink(j.link - 1).m_jointTorque[0] +=
            tau[i][k] + joint_damping_torque(j, joint_state[i], dt) + joint_limit_torque(j, joint_state[i], dt);
        if (s.joints_torque.valid()) signals[s.joints_torque.offset + k] = tau[i][k];
        if (s.joint_torque[k].valid()) signals[s.joint_torque[k].offset] = tau[i][k];
        total += std::abs(tau[i][k]);
      }
      if (s.torque_total.valid()) signals[s.torque_total.offset] = total;
    }
  }
};

WorldSim::WorldSim(const WorldModel& model, Stepping stepping) : impl_(std::make_unique<Impl>(model, stepping)) {}
WorldSim::~WorldSim() = default;

int WorldSim::state_size() const { return impl_->model.state_size; }
void WorldSim::save_state(std::span<double> out) const { impl_->save(out); }
void WorldSim::load_state(std::span<const double> in) { impl_->load(in); }
void WorldSim::initial_state(std::span<double> out) const { std::copy(impl_->initial.begin(), impl_->initial.end(), out.begin()); }
const WorldModel& WorldSim::model() const { return impl_->model; }
bool WorldSim::steps_directly() const { return impl_->direct; }

void WorldSim::publish_sensors(double t, std::span<double> signals) {
  Impl& m = *impl_;
  m.mark_unpublished(signals);
  const bool contact = m.model.ground.model == spec::Ground::Model::SpringDamper;
  if (contact || !m.model.couplings.empty()) m.ensure_forces(m.forces_valid ? m.forces_dt : m.model.step);
  for (size_t i = 0; i < m.bodies.size(); ++i)
    sensors::publish_body(m.model.bodies[i], *m.bodies[i], m.kin[i], contact ? &m.contact[i] : nullptr,
                          m.model.ground, signals, m.publish_scratch);
}

engine::StepStatus WorldSim::step(double t, double dt, std::span<double> signals,
                                  const std::vector<engine::SignalSlot>& inputs) {
  Impl& m = *impl_;
  if (!(dt > 0) || !std::isfinite(dt)) return engine::StepStatus::fail("world step: dt must be positive");
  m.mark_unpublished(signals);
  const long k = std::lround(t / dt);
  if (k % BulletSettings::inertia_refresh_steps == 0 && k > 0) m.refresh_inverse_inertia();
  m.ensure_forces(dt);
  m.apply_joint_torques(dt, signals, inputs);
  m.apply_contact_and_couplings(signals);
  if (m.direct)
    for (auto& mb : m.bodies) m.stepper.step(m.world, *mb, dt);
  else
    m.world.stepSimulation(dt, 0, dt);
  m.refresh_kinematics();
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    std::string what = check_divergence(m.model.bodies[i], *m.bodies[i], m.kin[i], m.model.ground);
    if (!what.empty()) {
      char when[64];
      std::snprintf(when, sizeof when, "at t = %.6g s: ", t + dt);
      return engine::StepStatus::fail(when + what);
    }
  }
  return engine::StepStatus::fine();
}

}  // namespace sp::world
