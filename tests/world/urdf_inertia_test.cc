// Real URDFs (docs/urdf.md): full inertia tensors about rotated inertial frames, massless
// links on fixed joints (a massless `base_footprint` root, a tool frame) merged into their
// parents. The world turns Bullet's link frame to the principal axes (engine/world/link_axes.h);
// checked against MuJoCo reading the original URDF (its own URDF parser and inertia
// diagonalisation), against MuJoCo reading our MJCF export for a floating base spinning about
// a skew inertia, and with Bullet's own ground for a box whose inertia is skew.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "dsl/export/export.h"
#include "dsl/load.h"
#include "engine/world/world_model.h"
#include "tests/world/test_context.h"

#ifdef SP_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace sp::world::testing {
namespace {

namespace fs = std::filesystem;

// A 3-joint arm: its base is a massless `base_footprint` root with `base_link` fixed to it;
// every inertia is a full tensor about an inertial frame turned by rpy; the joints are turned;
// `tool0` and `flange` are massless frames on fixed joints at the end.
const char* kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base_footprint"/>
  <joint name="footprint_to_base" type="fixed">
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/><parent link="base_footprint"/><child link="base_link"/>
  </joint>
  <link name="base_link">
    <inertial><origin xyz="0.01 0.02 0.05" rpy="0.1 0.2 0.3"/><mass value="4"/>
      <inertia ixx="0.05" ixy="0.004" ixz="-0.003" iyy="0.06" iyz="0.002" izz="0.04"/></inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <origin xyz="0 0 0.2" rpy="1.5707963267948966 0 0"/><parent link="base_link"/><child link="upper"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="upper">
    <inertial><origin xyz="0.15 0.01 0.02" rpy="0.4 -0.2 0.7"/><mass value="2"/>
      <inertia ixx="0.004" ixy="0.0011" ixz="0.0007" iyy="0.03" iyz="-0.0009" izz="0.031"/></inertial>
  </link>
  <joint name="elbow" type="continuous">
    <origin xyz="0.3 0 0" rpy="0 0.5 0.2"/><parent link="upper"/><child link="fore"/>
    <axis xyz="0.3 0.9 0.1"/>
  </joint>
  <link name="fore">
    <inertial><origin xyz="0.12 -0.01 0.0" rpy="-0.3 0.1 1.1"/><mass value="1.2"/>
      <inertia ixx="0.002" ixy="-0.0004" ixz="0.0003" iyy="0.012" iyz="0.0005" izz="0.0125"/></inertial>
  </link>
  <joint name="wrist" type="continuous">
    <origin xyz="0.25 0 0.01" rpy="0.2 0 -0.4"/><parent link="fore"/><child link="hand"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0.04 0.02 0.01" rpy="0.9 0.3 0.2"/><mass value="0.5"/>
      <inertia ixx="0.0006" ixy="0.0001" ixz="0.00005" iyy="0.0009" iyz="-0.00008" izz="0.0011"/></inertial>
  </link>
  <joint name="hand_to_flange" type="fixed">
    <origin xyz="0.08 0 0" rpy="0 1.5707963267948966 0"/><parent link="hand"/><child link="flange"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_to_tool" type="fixed">
    <origin xyz="0 0 0.05" rpy="0 0 0"/><parent link="flange"/><child link="tool0"/>
  </joint>
  <link name="tool0"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
</robot>
)";

std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sp_urdf_inertia";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

spec::Scene load(const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sp_urdf_inertia";
  dsl::LoadResult r = dsl::load_scene_text(text, (dir / "scene.sps").string());
  EXPECT_TRUE(r.ok()) << r.rendered();
  return r.scene ? *r.scene : spec::Scene{};
}

TEST(UrdfInertia, MasslessFramesAreMergedAndFullTensorsKept) {
  write("arm.urdf", kArm);
  const spec::Scene s = load("body arm = urdf(\"arm.urdf\") { fixed_base = true }\n");
  ASSERT_EQ(s.bodies.size(), 1u);
  const spec::Body& b = s.bodies[0];
  // base_footprint takes base_link (fixed to it, the root has no mass); flange and tool0 go
  // into hand: 4 links for 7.
  ASSERT_EQ(b.links.size(), 4u);
  EXPECT_EQ(b.links[0].name, "base_footprint");
  EXPECT_EQ(b.links[0].mass, 4.0);
  EXPECT_EQ(b.links[3].name, "hand");
  EXPECT_EQ(b.links[3].mass, 0.5);
  std::vector<std::string> points;
  for (const auto& p : b.links[3].points) points.push_back(p.name);
  EXPECT_EQ(points, (std::vector<std::string>{"flange", "tool0"}));
  ASSERT_EQ(b.links[0].points.size(), 1u);
  EXPECT_EQ(b.links[0].points[0].name, "base_link");
  EXPECT_NEAR(b.links[0].points[0].pos[2], 0.1, 1e-15);
  // The inertia is the full tensor, symmetric, with the URDF's (turned) principal moments.
  for (const auto& l : b.links) {
    const auto& I = l.inertia;
    EXPECT_EQ(I[1], I[3]);
    EXPECT_EQ(I[2], I[6]);
    EXPECT_EQ(I[5], I[7]);
  }
  EXPECT_GT(std::abs(b.links[1].inertia[1]), 1e-4);
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  EXPECT_TRUE(h.model->bodies[0].links[1].rotated);
  EXPECT_EQ(h.model->bodies[0].joints.size(), 3u);
  // The trace is invariant under the rotation to principal axes.
  for (size_t i = 0; i < b.links.size(); ++i) {
    const auto& m = h.model->bodies[0].links[i].inertia;
    const auto& I = b.links[i].inertia;
    EXPECT_NEAR(m[0] + m[1] + m[2], I[0] + I[4] + I[8], 1e-15) << b.links[i].name;
  }
}

// The tool frame (a merged link's point) is where the chain of URDF transforms puts it.
TEST(UrdfInertia, MergedFramePointsFollowTheirLinks) {
  write("arm.urdf", kArm);
  spec::Scene s = load("body arm = urdf(\"arm.urdf\") { fixed_base = true; link hand { point tip = [0, 0, 0] m } }\n");
  ASSERT_EQ(s.bodies.size(), 1u);
  const spec::Link& hand = s.bodies[0].links[3];
  // flange is 0.08 m along the hand's URDF x axis, tool0 0.05 m along the flange's z axis,
  // which is the hand's x axis (turned by pi/2 about y): 0.13 m from the wrist.
  const auto& f = hand.points[0].pos;
  const auto& t = hand.points[1].pos;
  const double d = std::sqrt((t[0] - f[0]) * (t[0] - f[0]) + (t[1] - f[1]) * (t[1] - f[1]) + (t[2] - f[2]) * (t[2] - f[2]));
  EXPECT_NEAR(d, 0.05, 1e-15);
  const double r = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  EXPECT_NEAR(r, 0.08, 1e-15);
  EXPECT_NEAR(std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), 0.13, 1e-15);
}

void ci_requires_mujoco() {
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") FAIL() << "CI=true but MuJoCo (libmujoco-dev) was not found at configure time";
}

#ifdef SP_HAVE_MUJOCO
struct Mj {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit Mj(const std::string& path) {
    char buf[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, buf, sizeof buf);
    EXPECT_NE(m, nullptr) << buf;
    if (!m) return;
    m->opt.disableflags |= mjDSBL_CONTACT;
    m->opt.timestep = 0.5e-3;
    m->opt.integrator = mjINT_EULER;
    d = mj_makeData(m);
  }
  ~Mj() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};
#endif

// The arm in MuJoCo twice: reading the original URDF (its own parser fuses the static links
// and diagonalises each tensor with mju_eig3), and reading our MJCF export (the principal axes
// we computed, so MuJoCo does not diagonalise). Forward dynamics at 20 random states, then a
// 2 s swing from the same angles, semi-implicit Euler at 0.5 ms, gravity, no contact.
TEST(UrdfInertia, ArmWithSkewInertiasMatchesMujoco) {
#ifndef SP_HAVE_MUJOCO
  ci_requires_mujoco();
  GTEST_SKIP() << "MuJoCo not installed: independent cross-check skipped";
#else
  const std::string path = write("arm.urdf", kArm);
  spec::Scene s = load(R"(body arm = urdf("arm.urdf") {
  fixed_base = true
  link upper { joint = revolute { initial = 0.4 } }
  link fore { joint = revolute { initial = -0.7 } }
  link hand { joint = revolute { initial = 1.1 } }
}
)");
  s.ground.model = spec::Ground::Model::None;
  std::string err;
  auto xml = dsl::scene_to_mjcf(s, "urdf_inertia_test", &err);
  ASSERT_TRUE(xml) << err;
  Mj from_urdf(path), from_mjcf(write("arm.xml", *xml));
  ASSERT_TRUE(from_urdf.d && from_mjcf.d);
  ASSERT_EQ(from_urdf.m->nv, 3);
  ASSERT_EQ(from_mjcf.m->nv, 3);
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  const BodyModel& b = h.model->bodies[0];
  struct Dof {
    int qpos, qvel;
  };
  auto dofs = [&](const Mj& mj, const std::string& prefix) {
    std::vector<Dof> out;
    for (const auto& j : b.joints) {
      const int id = mj_name2id(mj.m, mjOBJ_JOINT, (prefix + j.name).c_str());
      EXPECT_GE(id, 0) << j.name;
      out.push_back({mj.m->jnt_qposadr[std::max(id, 0)], mj.m->jnt_dofadr[std::max(id, 0)]});
    }
    return out;
  };
  const std::vector<Dof> du = dofs(from_urdf, ""), dm = dofs(from_mjcf, "arm.");
  // Forward dynamics: our joint accelerations (one semi-implicit Euler step's velocity change
  // over dt) against mj_forward's.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> x0(h.sim->state_size()), x, y(h.sim->state_size());
  h.sim->save_state(x0);
  double worst_mjcf = 0, worst_urdf = 0, largest = 0;
  for (int trial = 0; trial < 20; ++trial) {
    x = x0;
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const double q = 3 * u(rng), qd = 3 * u(rng);
      x[b.state_offset + 13 + b.joints[j].cfg] = q;
      x[b.state_offset + 13 + b.n_pos_vars + b.joints[j].dof] = qd;
      from_urdf.d->qpos[du[j].qpos] = from_mjcf.d->qpos[dm[j].qpos] = q;
      from_urdf.d->qvel[du[j].qvel] = from_mjcf.d->qvel[dm[j].qvel] = qd;
    }
    h.sim->load_state(x);
    ASSERT_TRUE(h.sim->step(0.0, 1e-3, h.signals, h.inputs).ok);
    h.sim->save_state(y);
    mj_forward(from_urdf.m, from_urdf.d);
    mj_forward(from_mjcf.m, from_mjcf.d);
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const int k = b.state_offset + 13 + b.n_pos_vars + b.joints[j].dof;
      const double ours = (y[k] - x[k]) / 1e-3;
      worst_mjcf = std::max(worst_mjcf, std::abs(ours - from_mjcf.d->qacc[dm[j].qvel]));
      worst_urdf = std::max(worst_urdf, std::abs(ours - from_urdf.d->qacc[du[j].qvel]));
      largest = std::max(largest, std::abs(ours));
    }
  }
  std::printf("arm.urdf (skew inertias, turned inertial frames and joints, 3 merged frames), 20 random states: max "
              "|qacc difference| against MuJoCo %s reading our MJCF %.3g, reading the URDF %.3g rad/s^2 (largest |qacc| "
              "%.3g)\n",
              mj_versionString(), worst_mjcf, worst_urdf, largest);
  EXPECT_LT(worst_mjcf, 1e-8);
  // MuJoCo's own diagonalisation (mju_eig3 stops at rotations under ~1.4e-6 rad) leaves its
  // principal axes off by up to that: relative 1e-6 here, never the O(1) of a wrong frame.
  EXPECT_LT(worst_urdf, 1e-5 * largest);
  // The swing.
  h.sim->load_state(x0);
  h.publish();
  mj_resetData(from_urdf.m, from_urdf.d);
  mj_resetData(from_mjcf.m, from_mjcf.d);
  for (size_t j = 0; j < b.joints.size(); ++j)
    from_urdf.d->qpos[du[j].qpos] = from_mjcf.d->qpos[dm[j].qpos] = b.joints[j].initial;
  double swing_mjcf = 0, swing_urdf = 0, travel = 0;
  while (h.t < 2.0 - 1e-12) {
    mj_step(from_urdf.m, from_urdf.d);
    mj_step(from_mjcf.m, from_mjcf.d);
    ASSERT_TRUE(h.step().ok);
    for (size_t j = 0; j < b.joints.size(); ++j) {
      const double ours = h.get("arm." + b.joints[j].name + ".angle");
      swing_mjcf = std::max(swing_mjcf, std::abs(ours - from_mjcf.d->qpos[dm[j].qpos]));
      swing_urdf = std::max(swing_urdf, std::abs(ours - from_urdf.d->qpos[du[j].qpos]));
      travel = std::max(travel, std::abs(ours - b.joints[j].initial));
    }
  }
  std::printf("arm.urdf, 2 s swing at 0.5 ms: max |angle difference| against MuJoCo reading our MJCF %.3g rad, "
              "reading the URDF %.3g rad; largest swing %.3f rad\n",
              swing_mjcf, swing_urdf, travel);
  EXPECT_LT(swing_mjcf, 1e-8);
  EXPECT_LT(swing_urdf, 1e-4);
  EXPECT_GT(travel, 0.5);
#endif
}

// A floating body whose base inertia is skew, tumbling with a pendulum on it: our base
// orientation (the spec frame's, published as base.quat) and the joint follow MuJoCo reading
// our MJCF export.
TEST(UrdfInertia, FloatingSkewBaseTumblesAsInMujoco) {
#ifndef SP_HAVE_MUJOCO
  ci_requires_mujoco();
  GTEST_SKIP() << "MuJoCo not installed: independent cross-check skipped";
#else
  write("tumbler.urdf", R"(<robot name="t">
  <link name="core"><inertial><origin xyz="0.02 -0.01 0.03" rpy="0.3 0.5 -0.2"/><mass value="3"/>
    <inertia ixx="0.02" ixy="0.003" ixz="-0.002" iyy="0.05" iyz="0.004" izz="0.06"/></inertial></link>
  <joint name="swing" type="continuous"><origin xyz="0.1 0 0" rpy="0.2 0.1 0"/><parent link="core"/><child link="bob"/>
    <axis xyz="0 1 0"/></joint>
  <link name="bob"><inertial><origin xyz="0.1 0 0" rpy="0 0 0.4"/><mass value="0.4"/>
    <inertia ixx="0.0002" ixy="0.00005" ixz="0" iyy="0.001" iyz="0" izz="0.0011"/></inertial></link>
</robot>
)");
  spec::Scene s = load("body t = urdf(\"tumbler.urdf\") { position = [0, 0, 1] m; link bob { joint = revolute { initial = 0.3 } } }\n"
                       "world { gravity = [0, 0, 0] m/s^2 }\nexperiment e { duration = 1 s; step = 0.5 ms }\n");
  s.ground.model = spec::Ground::Model::None;
  std::string err;
  auto xml = dsl::scene_to_mjcf(s, "urdf_inertia_test", &err);
  ASSERT_TRUE(xml) << err;
  Mj mj(write("tumbler.xml", *xml));
  ASSERT_TRUE(mj.d);
  ASSERT_EQ(mj.m->nv, 7);
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  ASSERT_TRUE(h.model->bodies[0].links[0].rotated);
  // Start spinning: the same body-frame angular velocity in both (MuJoCo's free joint takes
  // it in the body frame, ours in the world frame; the base starts unrotated).
  const double w[3] = {2.0, -1.0, 3.0};
  std::vector<double> x(h.sim->state_size());
  h.sim->save_state(x);
  for (int k = 0; k < 3; ++k) x[h.model->bodies[0].state_offset + 7 + k] = w[k];
  // The base's COM velocity is zero in ours; MuJoCo's free joint velocity is that of the body
  // frame origin: -w x com.
  const auto& c = s.bodies[0].links[0].com;
  const double v[3] = {-(w[1] * c[2] - w[2] * c[1]), -(w[2] * c[0] - w[0] * c[2]), -(w[0] * c[1] - w[1] * c[0])};
  h.sim->load_state(x);
  h.publish();
  for (int k = 0; k < 3; ++k) {
    mj.d->qvel[k] = v[k];
    mj.d->qvel[3 + k] = w[k];
  }
  const int jid = mj_name2id(mj.m, mjOBJ_JOINT, "t.swing");
  ASSERT_GE(jid, 0);
  mj.d->qpos[mj.m->jnt_qposadr[jid]] = 0.3;
  double worst_q = 0, worst_j = 0, worst_p = 0;
  while (h.t < 1.0 - 1e-12) {
    mj_step(mj.m, mj.d);
    ASSERT_TRUE(h.step().ok);
    const double* mq = mj.d->qpos + 3;   // w, x, y, z
    const double ours[4] = {h.get("t.base.quat[3]"), h.get("t.base.quat[0]"), h.get("t.base.quat[1]"), h.get("t.base.quat[2]")};
    const double sign = ours[0] * mq[0] + ours[1] * mq[1] + ours[2] * mq[2] + ours[3] * mq[3] < 0 ? -1 : 1;
    for (int k = 0; k < 4; ++k) worst_q = std::max(worst_q, std::abs(ours[k] - sign * mq[k]));
    for (int k = 0; k < 3; ++k) worst_p = std::max(worst_p, std::abs(h.get("t.base.pos[" + std::to_string(k) + "]") - mj.d->qpos[k]));
    worst_j = std::max(worst_j, std::abs(h.get("t.swing.angle") - mj.d->qpos[mj.m->jnt_qposadr[jid]]));
  }
  std::printf("MuJoCo %s vs stylephase, floating skew-inertia base tumbling 1 s: max |quaternion difference| %.3g, "
              "|base position difference| %.3g m, |joint difference| %.3g rad\n",
              mj_versionString(), worst_q, worst_p, worst_j);
  EXPECT_LT(worst_q, 1e-8);
  EXPECT_LT(worst_j, 1e-8);
  // Positions are two discretisations of the same motion: Bullet steps the base's centre of
  // mass, MuJoCo its frame origin (which circles the spinning COM): O(dt) apart after 1 s.
  EXPECT_LT(worst_p, 1e-4);
#endif
}

// With Bullet's ground, a flat box whose inertia is skew (so Bullet's frame is turned) rests on
// its largest face: its contact shape stays along the link's axes, not the principal ones.
TEST(UrdfInertia, SkewInertiaBoxRestsOnItsShape) {
  write("slab.urdf", R"(<robot name="s"><link name="slab">
  <inertial><mass value="2"/><inertia ixx="0.03" ixy="0.01" ixz="0.004" iyy="0.05" iyz="-0.006" izz="0.07"/></inertial>
  <collision><geometry><box size="0.6 0.4 0.1"/></geometry></collision></link></robot>
)");
  spec::Scene s = load("ground { model = bullet; friction = 0.8; restitution = 0 }\n"
                       "body slab = urdf(\"slab.urdf\") { position = [0, 0, 0.2] m }\n"
                       "experiment e { duration = 1.5 s; step = 0.5 ms }\n");
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  ASSERT_TRUE(h.model->bodies[0].links[0].rotated);
  while (h.t < 1.5) ASSERT_TRUE(h.step().ok);
  const double z = h.get("slab.base.pos[2]");
  std::printf("skew-inertia slab at rest at z = %.4f m (half thickness 0.05 m); base quat w = %.6f\n", z,
              h.get("slab.base.quat[3]"));
  EXPECT_NEAR(z, 0.05, 2e-3);
  EXPECT_NEAR(std::abs(h.get("slab.base.quat[3]")), 1.0, 1e-4);   // lies flat, unturned
}


// URDF joint damping, as the world applies it: a viscous torque -d' qdot with d' = d / (1 +
// dt a_ii d), a_ii the joint's inverse-inertia diagonal (the PD's stabilised damping, a_ii
// refreshed every 40 steps), added to the other torques of the step. MuJoCo's Euler
// integrator solves (M + dt D) qacc = f - D qdot, implicit in the damping with the whole mass
// matrix and dividing every force by M + dt D. The two updates differ at first order in dt,
// even for one joint (the other forces are not divided by 1 + dt a_ii d here). Measured
// against MuJoCo reading our MJCF export (which writes the damping): halving dt halves it.
#ifdef SP_HAVE_MUJOCO
double damped_swing(const std::string& urdf_name, const std::string& body_block, double dt, double seconds) {
  spec::Scene s = load("body arm = urdf(\"" + urdf_name + "\") {\n" + body_block + "}\n");
  s.ground.model = spec::Ground::Model::None;
  s.experiment.step = dt;
  std::string err;
  auto xml = dsl::scene_to_mjcf(s, "urdf_inertia_test", &err);
  EXPECT_TRUE(xml) << err;
  Mj mj(write("damped.xml", xml ? *xml : ""));
  if (!mj.d) return -1;
  mj.m->opt.timestep = dt;
  Harness h(s);
  EXPECT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  if (!h.sim) return -1;
  const BodyModel& b = h.model->bodies[0];
  std::vector<int> adr;
  for (const auto& j : b.joints) {
    adr.push_back(mj.m->jnt_qposadr[mj_name2id(mj.m, mjOBJ_JOINT, ("arm." + j.name).c_str())]);
    mj.d->qpos[adr.back()] = j.initial;
    EXPECT_GT(mj.m->dof_damping[mj.m->jnt_dofadr[mj_name2id(mj.m, mjOBJ_JOINT, ("arm." + j.name).c_str())]], 0);
  }
  double worst = 0;
  while (h.t < seconds - 1e-12) {
    mj_step(mj.m, mj.d);
    EXPECT_TRUE(h.step().ok);
    for (size_t j = 0; j < b.joints.size(); ++j)
      worst = std::max(worst, std::abs(h.get("arm." + b.joints[j].name + ".angle") - mj.d->qpos[adr[j]]));
  }
  return worst;
}
#endif

TEST(UrdfInertia, JointDampingAgainstMujoco) {
#ifndef SP_HAVE_MUJOCO
  ci_requires_mujoco();
  GTEST_SKIP() << "MuJoCo not installed: independent cross-check skipped";
#else
  // One joint: a damped pendulum with a skew inertia.
  write("pendulum.urdf", R"(<robot name="p"><link name="world"/>
  <joint name="fix" type="fixed"><origin xyz="0 0 1"/><parent link="world"/><child link="mount"/></joint>
  <link name="mount"/>
  <joint name="swing" type="continuous"><parent link="mount"/><child link="bob"/><axis xyz="0 1 0"/>
    <dynamics damping="0.8"/></joint>
  <link name="bob"><inertial><origin xyz="0.3 0 -0.1" rpy="0.2 0.4 0.1"/><mass value="1.5"/>
    <inertia ixx="0.01" ixy="0.002" ixz="0.001" iyy="0.02" iyz="0" izz="0.025"/></inertial></link>
</robot>
)");
  const double one = damped_swing("pendulum.urdf", "  link bob { joint = revolute { initial = 1.0 } }\n", 0.5e-3, 2.0);
  const double one_half = damped_swing("pendulum.urdf", "  link bob { joint = revolute { initial = 1.0 } }\n", 0.25e-3, 2.0);
  // The arm, every joint damped.
  std::string arm = kArm;
  for (const char* j : {"shoulder", "elbow", "wrist"}) {
    const std::string tag = "<joint name=\"" + std::string(j) + "\" type=\"continuous\">";
    arm.replace(arm.find(tag), tag.size(), tag + "<dynamics damping=\"0.3\"/>");
  }
  write("arm_damped.urdf", arm);
  const std::string block = "  fixed_base = true\n  link upper { joint = revolute { initial = 0.4 } }\n"
                            "  link fore { joint = revolute { initial = -0.7 } }\n  link hand { joint = revolute { initial = 1.1 } }\n";
  const double chain = damped_swing("arm_damped.urdf", block, 0.5e-3, 0.1);
  const double chain_half = damped_swing("arm_damped.urdf", block, 0.25e-3, 0.1);
  std::printf("joint damping vs MuJoCo %s (implicit in M + dt D): one damped joint, 2 s: max |dq| %.3g rad at dt "
              "0.5 ms, %.3g at 0.25 ms (ratio %.2f); damped 3-joint arm, 0.1 s: %.3g rad at 0.5 ms, %.3g at 0.25 ms "
              "(ratio %.2f)\n",
              mj_versionString(), one, one_half, one / one_half, chain, chain_half, chain / chain_half);
  // Not the same update (undamped, the same robots agree to 1e-13: the tests above)...
  EXPECT_GT(one, 1e-6);
  EXPECT_GT(chain, 1e-6);
  // ...but both first order in dt: the difference halves with the step.
  EXPECT_GT(one / one_half, 1.6);
  EXPECT_LT(one / one_half, 2.4);
  EXPECT_GT(chain / chain_half, 1.6);
  EXPECT_LT(chain / chain_half, 2.4);
#endif
}

}  // namespace
}  // namespace sp::world::testing
