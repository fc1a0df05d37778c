// Independent cross-check of the whole 22-DOF humanoid (scenes/bodies/humanoid22.sps) against
// MuJoCo (Debian libmujoco-dev), through `stylephase export --mjcf` (dsl/export): contact off,
// (1) forward dynamics: from random states and joint torques, our joint (and base)
//     accelerations equal MuJoCo's mj_forward;
// (2) inverse dynamics: MuJoCo's mj_inverse of our accelerations gives back the torques we
//     applied and a zero base wrench;
// (3) a 2 s free swing of every joint (base held, gravity, semi-implicit Euler at 0.5 ms in
//     both, every link released near its hanging pose) agrees joint by joint.
// Our accelerations are (qdot(t + dt) - qdot(t)) / dt of one semi-implicit Euler step, which is
// exactly the articulated-body acceleration at t up to rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>

#include "dsl/export/export.h"
#include "dsl/load.h"
#include "engine/world/world_model.h"
#include "tests/world/scene_builder.h"
#include "tests/world/test_context.h"

#ifdef SP_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace sp::world::testing {
namespace {

spec::Scene humanoid(bool fixed_base) {
  const std::string text = std::string("import \"bodies/humanoid22.sps\"\n") +
                           "body robot = humanoid22() { position = [0, 0, 1.5] m; fixed_base = " +
                           (fixed_base ? "true" : "false") + " }\n";
  dsl::LoadResult r = dsl::load_scene_text(text, std::string(SP_SOURCE_DIR) + "/scenes/mujoco_humanoid.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  spec::Scene s = r.scene ? *r.scene : spec::Scene{};
  s.ground.model = spec::Ground::Model::None;   // contact off
  return s;
}

// The scene with joint_torque node "drive" reading the 22 torques from signal "ext.tau".
spec::Scene driven(spec::Scene s) {
  s.nodes.push_back(joint_torque_node("drive", "robot", "ext.tau"));
  return s;
}

void ci_requires_mujoco() {
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") FAIL() << "CI=true but MuJoCo (libmujoco-dev) was not found at configure time";
}

#ifdef SP_HAVE_MUJOCO
struct Mj {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit Mj(const spec::Scene& s, const std::string& name) {
    std::string err;
    auto xml = dsl::scene_to_mjcf(s, "mujoco_humanoid_test", &err);
    EXPECT_TRUE(xml) << err;
    const std::string path = ::testing::TempDir() + "/" + name + ".xml";
    std::ofstream(path) << (xml ? *xml : "");
    char buf[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, buf, sizeof buf);
    EXPECT_NE(m, nullptr) << buf;
    if (!m) return;
    m->opt.disableflags |= mjDSBL_CONTACT;
    d = mj_makeData(m);
  }
  ~Mj() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  int joint(const std::string& n) const { return mj_name2id(m, mjOBJ_JOINT, (body + "." + n).c_str()); }
  std::string body = "robot";   ///< the exporter names joints body.joint
};

using V = std::array<double, 3>;
V cross(const V& a, const V& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
// Rotates v by the unit quaternion (x, y, z, w).
V rotate(const double* q, const V& v) {
  const V u{q[0], q[1], q[2]};
  const V t = cross(u, v);
  const V t2{2 * t[0], 2 * t[1], 2 * t[2]};
  const V c = cross(u, t2);
  return {v[0] + q[3] * t2[0] + c[0], v[1] + q[3] * t2[1] + c[1], v[2] + q[3] * t2[2] + c[2]};
}
V rotate_inv(const double* q, const V& v) {
  const double qi[4] = {-q[0], -q[1], -q[2], q[3]};
  return rotate(qi, v);
}

// Both simulations from the joints' initial angles, side by side for `seconds`: the largest
// angle difference (and its joint) and each joint's largest |angle - initial|. `check` sees
// each of our angles (joint index, angle) after every step.
struct Swing {
  double worst = 0;
  std::string worst_joint;
  std::vector<double> travel;
};
Swing swing_side_by_side(Mj& mj, Harness& h, double seconds,
                         const std::function<void(size_t, double)>& check = nullptr) {
  const BodyModel& b = h.model->bodies[0];
  std::vector<int> adr;
  for (const auto& j : b.joints) {
    adr.push_back(mj.m->jnt_qposadr[mj.joint(j.name)]);
    mj.d->qpos[adr.back()] = j.initial;
  }
  Swing out;
  out.travel.assign(b.joints.size(), 0.0);
  while (h.t < seconds - 1e-12) {
    mj_step(mj.m, mj.d);
    const engine::StepStatus st = h.step();
    EXPECT_TRUE(st.ok) << st.message;
    if (!st.ok) break;
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const double ours = h.get(b.name + "." + b.joints[j].name + ".angle");
      const double d = std::abs(ours - mj.d->qpos[adr[j]]);
      out.travel[j] = std::max(out.travel[j], std::abs(ours - b.joints[j].initial));
      if (d > out.worst) {
        out.worst = d;
        out.worst_joint = b.joints[j].name;
      }
      if (check) check(j, ours);
    }
  }
  return out;
}
#endif

TEST(MujocoHumanoid, ForwardAndInverseDynamicsAgreeWithMujoco) {
#ifndef SP_HAVE_MUJOCO
  ci_requires_mujoco();
  GTEST_SKIP() << "MuJoCo not installed: independent cross-check skipped";
#else
  const spec::Scene scene = humanoid(false);
  Mj mj(scene, "sp_humanoid_free");
  ASSERT_TRUE(mj.d);
  Harness h(driven(scene));
  ASSERT_TRUE(h.compile({{"ext.tau", 22}})) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  const BodyModel& b = h.model->bodies[0];
  ASSERT_EQ(b.joints.size(), 22u);
  ASSERT_EQ(mj.m->nv, 28);
  const double dt = 1e-3;
  const V c0 = b.links[0].com;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n_state = h.sim->state_size();
  double worst_joint = 0, worst_base = 0, worst_tau = 0, worst_wrench = 0, max_acc = 0, max_tau = 0;
  for (int trial = 0; trial < 20; ++trial) {
    // A random state: base pose and twist, joint angles within +-0.8 rad, rates within +-2 rad/s.
    std::vector<double> x(n_state, 0.0);
    double* s = x.data() + b.state_offset;
    double q[4] = {u(rng), u(rng), u(rng), u(rng)};
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& e : q) e /= qn;
    const V origin{u(rng), u(rng), 1 + u(rng)}, w{2 * u(rng), 2 * u(rng), 2 * u(rng)}, v_origin{u(rng), u(rng), u(rng)};
    const V rc = rotate(q, c0);
    const V v_com = [&] { V wr = cross(w, rc); return V{v_origin[0] + wr[0], v_origin[1] + wr[1], v_origin[2] + wr[2]}; }();
    const double head[13] = {origin[0] + rc[0], origin[1] + rc[1], origin[2] + rc[2], q[0], q[1], q[2], q[3],
                             w[0], w[1], w[2], v_com[0], v_com[1], v_com[2]};
    std::copy(head, head + 13, s);
    mj.d->qpos[0] = origin[0];
    mj.d->qpos[1] = origin[1];
    mj.d->qpos[2] = origin[2];
    mj.d->qpos[3] = q[3];
    mj.d->qpos[4] = q[0];
    mj.d->qpos[5] = q[1];
    mj.d->qpos[6] = q[2];
    const V w_local = rotate_inv(q, w);
    for (int k = 0; k < 3; ++k) {
      mj.d->qvel[k] = v_origin[k];
      mj.d->qvel[3 + k] = w_local[k];
    }
    std::vector<double> tau(22);
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const JointModel& jm = b.joints[j];
      const int id = mj.joint(jm.name);
      ASSERT_GE(id, 0) << jm.name;
      const double qj = 0.8 * u(rng), vj = 2 * u(rng);
      tau[j] = 20 * u(rng);
      s[13 + jm.cfg] = qj;
      s[13 + b.n_pos_vars + jm.dof] = vj;
      mj.d->qpos[mj.m->jnt_qposadr[id]] = qj;
      mj.d->qvel[mj.m->jnt_dofadr[id]] = vj;
      mj.d->qfrc_applied[mj.m->jnt_dofadr[id]] = tau[j];
    }
    // Ours: one step from this state with the torques applied.
    h.sim->load_state(x);
    for (size_t j = 0; j < 22; ++j) h.set("ext.tau[" + std::to_string(j) + "]", tau[j]);
    ASSERT_TRUE(h.sim->step(0.0, dt, h.signals, h.inputs).ok);
    std::vector<double> y(n_state);
    h.sim->save_state(y);
    const double* s1 = y.data() + b.state_offset;
    mj_forward(mj.m, mj.d);
    // Joints.
    std::vector<double> acc(28, 0.0);
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const JointModel& jm = b.joints[j];
      const int dof = mj.m->jnt_dofadr[mj.joint(jm.name)];
      const int k = 13 + b.n_pos_vars + jm.dof;
      acc[dof] = (s1[k] - s[k]) / dt;
      worst_joint = std::max(worst_joint, std::abs(acc[dof] - mj.d->qacc[dof]));
      max_acc = std::max(max_acc, std::abs(mj.d->qacc[dof]));
    }
    // Base: our COM acceleration and world angular acceleration in MuJoCo's coordinates
    // (velocity of the frame origin in the world frame, angular velocity in the base frame).
    V alpha, a_com;
    for (int k = 0; k < 3; ++k) {
      alpha[k] = (s1[7 + k] - s[7 + k]) / dt;
      a_com[k] = (s1[10 + k] - s[10 + k]) / dt;
    }
    const V ar = cross(alpha, rc), wwr = cross(w, cross(w, rc));
    const V alpha_local = rotate_inv(q, alpha);
    for (int k = 0; k < 3; ++k) {
      acc[k] = a_com[k] - ar[k] - wwr[k];
      acc[3 + k] = alpha_local[k];
    }
    for (int k = 0; k < 6; ++k) {
      worst_base = std::max(worst_base, std::abs(acc[k] - mj.d->qacc[k]));
      max_acc = std::max(max_acc, std::abs(mj.d->qacc[k]));
    }
    // Inverse dynamics of our accelerations: the applied torques, no base wrench.
    for (int k = 0; k < 28; ++k) mj.d->qacc[k] = acc[k];
    mj_inverse(mj.m, mj.d);
    for (int k = 0; k < 6; ++k) worst_wrench = std::max(worst_wrench, std::abs(mj.d->qfrc_inverse[k]));
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const int dof = mj.m->jnt_dofadr[mj.joint(b.joints[j].name)];
      worst_tau = std::max(worst_tau, std::abs(mj.d->qfrc_inverse[dof] - tau[j]));
      max_tau = std::max(max_tau, std::abs(tau[j]));
    }
  }
  std::printf("MuJoCo %s vs stylephase/Bullet, 22-DOF humanoid, 20 random states: max |qacc difference| joints "
              "%.3g, base %.3g (largest |qacc| %.3g); inverse dynamics: max |torque difference| %.3g N m "
              "(largest torque %.3g), max |base wrench| %.3g\n",
              mj_versionString(), worst_joint, worst_base, max_acc, worst_tau, max_tau, worst_wrench);
  // Absolute limits [rad/s^2], [N m], although accelerations reach 1e4 rad/s^2 on the light links.
  EXPECT_LT(worst_joint, 1e-8);
  EXPECT_LT(worst_base, 1e-8);
  EXPECT_LT(worst_tau, 1e-8);
  EXPECT_LT(worst_wrench, 1e-8);
#endif
}

TEST(MujocoHumanoid, TwoSecondFreeSwingOfEveryJointAgreesWithMujoco) {
#ifndef SP_HAVE_MUJOCO
  ci_requires_mujoco();
  GTEST_SKIP() << "MuJoCo not installed: independent cross-check skipped";
#else
  spec::Scene scene = humanoid(true);
  // Every joint released from a different angle (0.1 to 0.3 rad, alternating sign).
  int k = 0;
  for (auto& l : scene.bodies[0].links)
    if (l.joint.type == spec::Joint::Type::Revolute) {
      l.joint.initial = (k % 2 ? -1 : 1) * (0.1 + 0.2 * (k % 5) / 4.0);
      // The trunk and the arms hang below the held pelvis (waist and shoulder pitch turned by
      // pi), the feet toes down under the ankles (their COM is 0.044 H ahead of and 0.0195 H
      // below the ankle): every link starts near a stable hanging pose, so the swing stays
      // regular (no joint swings through a gimbal lock of the 3-axis hips and shoulders).
      if (l.name == "waist_pitch" || l.name.find("shoulder_pitch") != std::string::npos) l.joint.initial += M_PI;
      if (l.name.find("ankle_pitch") != std::string::npos) l.joint.initial += std::atan2(0.044, 0.0195);
      ++k;
    }
  ASSERT_EQ(k, 22);
  Mj mj(scene, "sp_humanoid_fixed");
  ASSERT_TRUE(mj.d);
  ASSERT_EQ(mj.m->nv, 22);
  ASSERT_EQ(mj.m->opt.timestep, 0.5e-3);
  Harness h(scene);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  const BodyModel& b = h.model->bodies[0];
  const Swing sw = swing_side_by_side(mj, h, 2.0);
  const std::vector<double>& travel = sw.travel;
  const double least = *std::min_element(travel.begin(), travel.end());
  const double most = *std::max_element(travel.begin(), travel.end());
  std::printf("MuJoCo %s vs stylephase/Bullet, 22-DOF humanoid, base held, 2 s free swing at 0.5 ms: max |angle "
              "difference| = %.3g rad (joint %s); each joint swings %.3f to %.3f rad from its start\n",
              mj_versionString(), sw.worst, sw.worst_joint.c_str(), least, most);
  EXPECT_LT(sw.worst, 1e-4);
  EXPECT_GT(least, 0.05);   // every joint really swings
  EXPECT_LT(most, 2 * M_PI);   // and none turns a full revolution (the neutral yaw and ankle-roll
                               // axes drift up to 3.4 rad; the gravity-loaded ones swing 0.27-0.6 rad)
#endif
}

// The hand-written URDF leg (scenes/bodies/leg_winter.urdf) through the same chain: URDF ->
// spec -> MJCF; MuJoCo reads the same masses and joint ranges, and a 2 s swing from a flexed
// hip, knee and ankle agrees. Our world does not enforce joint position limits (MuJoCo does),
// so the swing must stay inside them: the dangling foot hangs toes down at 1.15 rad, beyond
// the ankle's 50 deg of plantarflexion, and the knee swings through straight as the hip swings
// back, so the scene widens those two ranges for this test.
TEST(MujocoHumanoid, UrdfLegSwingsAsInMujoco) {
#ifndef SP_HAVE_MUJOCO
  ci_requires_mujoco();
  GTEST_SKIP() << "MuJoCo not installed: independent cross-check skipped";
#else
  dsl::LoadResult r = dsl::load_scene_text(R"(body leg = urdf("bodies/leg_winter.urdf") {
  link thigh { joint = revolute { initial = -0.2 } }
  link shank { joint = revolute { initial = 0.3; limits = [-1, 2.3561945] } }
  link foot { joint = revolute { initial = 1.0; limits = [-0.35, 2.5] } }
}
)", std::string(SP_SOURCE_DIR) + "/scenes/mujoco_leg.sps");
  ASSERT_TRUE(r.ok()) << r.rendered();
  const spec::Scene& scene = *r.scene;
  Mj mj(scene, "sp_leg");
  ASSERT_TRUE(mj.d);
  mj.body = "leg";
  ASSERT_EQ(mj.m->nv, 3);
  const spec::Body& sb = scene.bodies[0];
  for (size_t i = 0; i < sb.links.size(); ++i) {
    const int id = mj_name2id(mj.m, mjOBJ_BODY, ("leg." + sb.links[i].name).c_str());
    ASSERT_GE(id, 0) << sb.links[i].name;
    EXPECT_EQ(mj.m->body_mass[id], sb.links[i].mass) << sb.links[i].name;
  }
  Harness h(scene);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  const BodyModel& b = h.model->bodies[0];
  ASSERT_EQ(b.joints.size(), 3u);
  for (const auto& j : b.joints) {
    const int id = mj.joint(j.name);
    ASSERT_GE(id, 0) << j.name;
    const spec::Joint& sj = sb.links[j.link].joint;
    EXPECT_TRUE(mj.m->jnt_limited[id]);
    EXPECT_EQ(mj.m->jnt_range[2 * id], sj.lower);
    EXPECT_EQ(mj.m->jnt_range[2 * id + 1], sj.upper);
  }
  const Swing sw = swing_side_by_side(mj, h, 2.0, [&](size_t j, double ours) {
    const spec::Joint& sj = sb.links[b.joints[j].link].joint;
    EXPECT_TRUE(ours > sj.lower && ours < sj.upper) << b.joints[j].name << " left its range: the swing must stay inside";
  });
  const double travel = *std::max_element(sw.travel.begin(), sw.travel.end());
  std::printf("MuJoCo %s vs stylephase/Bullet, leg_winter.urdf via MJCF, 2 s swing: max |angle difference| = %.3g "
              "rad; largest swing %.3f rad\n",
              mj_versionString(), sw.worst, travel);
  EXPECT_LT(sw.worst, 1e-4);
  EXPECT_GT(travel, 0.3);
#endif
}

}  // namespace
}  // namespace sp::world::testing
