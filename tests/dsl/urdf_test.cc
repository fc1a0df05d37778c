// URDF bodies (dsl/urdf/, docs/urdf.md): the round trip scene body -> URDF -> imported body
// keeps every mass, inertia, frame, axis and shape; joint rotations are folded into
// world-parallel frames; the scene's overrides apply; every URDF problem names the URDF's
// file:line and the scene's line; the checked-in URDFs load.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/export/export.h"
#include "dsl/load.h"

namespace sp::dsl {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(SP_SOURCE_DIR) + "/scenes";

spec::Body load_body(const std::string& text, const std::string& dir = kScenes) {
  LoadResult r = load_scene_text(text, dir + "/urdf_test.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  return r.scene && !r.scene->bodies.empty() ? r.scene->bodies[0] : spec::Body{};
}

std::string errors_of(const std::string& text, const std::string& dir) {
  LoadResult r = load_scene_text(text, dir + "/scene.sps");
  EXPECT_FALSE(r.ok());
  return r.rendered();
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sp_urdf_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

std::string temp_dir() { return (fs::path(::testing::TempDir()) / "sp_urdf_test").string(); }

double max_abs_diff(const spec::Vec3& a, const spec::Vec3& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

const char* kHumanoid = "import \"bodies/humanoid22.sps\"\nbody robot = humanoid22()\n";

TEST(Urdf, HumanoidRoundTripKeepsMassesInertiasAndKinematics) {
  const spec::Body a = load_body(kHumanoid);
  std::string err;
  auto urdf = body_to_urdf(a, "humanoid22", &err);
  ASSERT_TRUE(urdf) << err;
  const std::string path = write_temp("humanoid22.urdf", *urdf);
  const spec::Body b = load_body("body robot = urdf(\"humanoid22.urdf\")\n", temp_dir());
  ASSERT_EQ(a.links.size(), b.links.size());
  double worst = 0;
  for (size_t i = 0; i < a.links.size(); ++i) {
    const spec::Link &x = a.links[i], &y = b.links[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent) << x.name;
    EXPECT_EQ(x.joint.type, y.joint.type) << x.name;
    EXPECT_EQ(x.joint.limited, y.joint.limited) << x.name;
    EXPECT_EQ(x.shape.kind, y.shape.kind) << x.name;
    worst = std::max({worst, std::abs(x.mass - y.mass), max_abs_diff(x.origin, y.origin), max_abs_diff(x.com, y.com),
                      max_abs_diff(x.joint.axis, y.joint.axis), max_abs_diff(x.shape_offset, y.shape_offset),
                      max_abs_diff(x.shape.size, y.shape.size), std::abs(x.shape.radius - y.shape.radius),
                      std::abs(x.shape.length - y.shape.length)});
    for (int k = 0; k < 9; ++k) worst = std::max(worst, std::abs(x.inertia[k] - y.inertia[k]));
  }
  std::printf("humanoid22 scene body -> URDF -> imported body: %zu links, max |difference| = %.3g\n",
              a.links.size(), worst);
  EXPECT_LE(worst, 1e-12);
}

TEST(Urdf, CheckedInHumanoidIsTheExportOfTheSceneBody) {
  const spec::Body a = load_body(kHumanoid);
  const spec::Body b = load_body("body robot = urdf(\"bodies/humanoid22.urdf\")\n");
  ASSERT_EQ(a.links.size(), b.links.size());
  ASSERT_EQ(a.links.size(), 26u);   // pelvis, 2 waist links, head, 7 per leg, 4 per arm
  double worst = 0;
  for (size_t i = 0; i < a.links.size(); ++i) {
    EXPECT_EQ(a.links[i].name, b.links[i].name);
    worst = std::max({worst, std::abs(a.links[i].mass - b.links[i].mass), max_abs_diff(a.links[i].origin, b.links[i].origin)});
  }
  EXPECT_EQ(worst, 0.0) << "scenes/bodies/humanoid22.urdf is stale: re-export it (docs/urdf.md)";
}

TEST(Urdf, JointRotationsAreFoldedIntoWorldParallelFrames) {
  // A leg whose hip frame is yawed by 90 degrees and whose knee frame is pitched by 90
  // degrees: the knee's axis, origin and COM come out in world-parallel axes.
  write_temp("rotated.urdf", R"(<?xml version="1.0"?>
<robot name="leg">
  <link name="pelvis"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/></inertial></link>
  <joint name="hip" type="continuous">
    <origin xyz="0 0.1 0" rpy="0 0 1.5707963267948966"/>
    <parent link="pelvis"/><child link="thigh"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thigh">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
    <collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.1 0.05"/></geometry></collision>
  </link>
  <joint name="knee" type="revolute">
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <parent link="thigh"/><child link="shank"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.5" effort="80" velocity="5"/><dynamics damping="0.3"/>
  </joint>
  <link name="shank"><inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial></link>
</robot>
)");
  const spec::Body b = load_body("body leg = urdf(\"rotated.urdf\") { fixed_base = true }\n", temp_dir());
  ASSERT_EQ(b.links.size(), 3u);
  const spec::Link& thigh = b.links[1];
  const spec::Link& knee = b.links[2];
  // Yaw +90 deg: local x is world y, local y is world -x.
  EXPECT_NEAR(thigh.joint.axis[1], 1.0, 1e-15);
  EXPECT_NEAR(thigh.com[1], 0.2, 1e-15);
  EXPECT_NEAR(thigh.inertia[0], 0.02, 1e-15);   // world-x moment is the local y moment
  EXPECT_NEAR(thigh.inertia[4], 0.01, 1e-15);
  EXPECT_NEAR(thigh.shape.size[0], 0.1, 1e-15);  // the box's edges swap
  EXPECT_NEAR(thigh.shape.size[1], 0.4, 1e-15);
  EXPECT_NEAR(knee.origin[1], 0.4, 1e-15);
  EXPECT_NEAR(knee.joint.axis[0], -1.0, 1e-15);
  EXPECT_TRUE(knee.joint.limited);
  EXPECT_EQ(knee.joint.lower, -2.0);
  EXPECT_EQ(knee.joint.effort_limit, 80.0);
  EXPECT_EQ(knee.joint.damping, 0.3);
  EXPECT_EQ(knee.joint.name, "knee");
  EXPECT_EQ(b.links[1].joint.name, "hip");
}

TEST(Urdf, SceneOverridesApplyOnTop) {
  const spec::Body b = load_body(R"(body robot = urdf("bodies/humanoid22.urdf") {
  position = [0, 0, 1] m
  mass_scale = 1.5
  link l_foot { contact l_heel = [-0.05, 0.04, -0.06] m; point l_cuff = [0, 0, 0] m }
  link r_knee { mass = 5.22 kg; joint = revolute { initial = 0.3 } }
  link r_foot { shape = sphere(radius = 0.02 m) }
  link backpack { parent = waist_pitch; origin = [-0.1, 0, 0.1] m; mass = 3 kg; shape = box(0.2 m, 0.3 m, 0.3 m) }
}
)");
  const spec::Body a = load_body(kHumanoid);
  ASSERT_EQ(b.links.size(), a.links.size() + 1);
  EXPECT_EQ(b.base_pos[2], 1.0);
  const int foot = b.find_link("l_foot"), knee = b.find_link("r_knee"), rfoot = b.find_link("r_foot");
  ASSERT_GE(foot, 0);
  ASSERT_EQ(b.links[foot].points.size(), 2u);
  EXPECT_TRUE(b.links[foot].points[0].contact);
  EXPECT_FALSE(b.links[foot].points[1].contact);
  EXPECT_DOUBLE_EQ(b.links[foot].mass, 1.5 * a.links[foot].mass);
  // A new mass scales the URDF's inertia with it (then mass_scale scales both).
  EXPECT_DOUBLE_EQ(b.links[knee].mass, 1.5 * 5.22);
  EXPECT_NEAR(b.links[knee].inertia[0], 1.5 * a.links[knee].inertia[0] * 5.22 / a.links[knee].mass, 1e-15);
  EXPECT_EQ(b.links[knee].joint.initial, 0.3);
  EXPECT_EQ(b.links[knee].joint.axis, a.links[knee].joint.axis);   // the URDF's axis is kept
  EXPECT_EQ(b.links[rfoot].shape.kind, spec::Shape::Kind::Sphere);
  EXPECT_EQ(b.links.back().name, "backpack");
  EXPECT_EQ(b.links.back().parent, b.find_link("waist_pitch"));
}

TEST(Urdf, ImportedBodiesWorkInCouplingsSignalsAndControllers) {
  // An exoskeleton-style pair: the URDF humanoid coupled to the scene-language one at the
  // shanks, its PD and its signals (joint angle, CoP) recorded, a fall rule on its base.
  LoadResult r = load_scene_text(std::string(kHumanoid) + R"(
ground { model = spring_damper; kp_z = 30000 N/m; kd_z = 1000 N*s/m; kd_x = 2500 N*s/m; kd_y = 2500 N*s/m }
body exo = urdf("bodies/humanoid22.urdf") { link l_foot { contact heel = [-0.05, 0, -0.06] m } }
coupling cuff { a = exo.l_knee @ [0, 0, -0.19] m; b = robot.l_knee @ [0, 0, -0.19] m; kp = 150 N/m; kd = 5 N*s/m }
controller exo_pd = pd { body = exo; joints = all; kp = 100 N*m/rad; kd = 5 N*m*s/rad }
experiment e {
  duration = 1 s; step = 0.5 ms
  record = [exo.l_knee.angle, exo.cop, cuff.force]
  fall when exo.base.height < 0.5 m
}
)", kScenes + "/urdf_pair.sps");
  ASSERT_TRUE(r.ok()) << r.rendered();
  ASSERT_EQ(r.scene->bodies.size(), 2u);
  EXPECT_EQ(r.scene->couplings.at(0).body_a, "exo");
  // The URDF is one of the scene's files (its SHA-256 goes into the manifest).
  bool listed = false;
  for (const auto& f : r.scene->files) listed = listed || f.path.find("humanoid22.urdf") != std::string::npos;
  EXPECT_TRUE(listed);
  // A misspelt URDF link is an error at the scene's reference, as for any body.
  LoadResult bad = load_scene_text(std::string(kHumanoid) + R"(
body exo = urdf("bodies/humanoid22.urdf")
coupling cuff { a = exo.l_kne @ [0, 0, 0] m; b = robot.l_knee @ [0, 0, 0] m; kp = 150 N/m; kd = 5 N*s/m }
)", kScenes + "/urdf_pair.sps");
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.rendered().find("l_kne"), std::string::npos) << bad.rendered();
}

TEST(Urdf, WinterLegLoadsWithItsPublishedMass) {
  const spec::Body b = load_body("body leg = urdf(\"bodies/leg_winter.urdf\")\n");
  ASSERT_FALSE(b.links.empty());
  double mass = 0;
  int joints = 0;
  for (const auto& l : b.links) {
    mass += l.mass;
    joints += l.joint.type == spec::Joint::Type::Revolute;
  }
  std::printf("leg_winter.urdf: %zu links, %d revolute joints, %.3f kg\n", b.links.size(), joints, mass);
  EXPECT_EQ(joints, 3);
  EXPECT_TRUE(b.fixed_base);
  EXPECT_EQ(b.base_pos[2], 1.0);
  EXPECT_NEAR(mass - b.links[0].mass, 12.075, 1e-12);   // thigh, shank and foot of a 75 kg subject
  const int knee = b.find_link("shank");
  ASSERT_GE(knee, 0);
  EXPECT_EQ(b.links[knee].joint.name, "knee");
  EXPECT_NEAR(b.links[knee].joint.upper, 2.3561945, 1e-12);   // 135 deg of flexion
}

// Each problem: its URDF file:line, the message, and the scene line that asked for the file.
struct Bad {
  const char* what;
  const char* urdf;
  const char* expect;   // in the rendered diagnostics
};

TEST(Urdf, EveryProblemNamesTheUrdfLineAndTheSceneLine) {
  const std::string inertial = R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)";
  const Bad cases[] = {
      {"missing inertial", "<robot name=\"r\">\n  <link name=\"a\"/>\n</robot>\n",
       "bad.urdf:2:3: error: link 'a' has no mass (no <inertial>, or mass 0) and is the base of a floating body"},
      {"floating joint",
       "<robot name=\"r\">\n<link name=\"a\">I</link>\n<joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>\n<link name=\"b\">I</link>\n</robot>\n",
       "bad.urdf:3:1: error: joint 'j': unsupported joint type"},
      {"missing mesh",
       "<robot name=\"r\">\n<link name=\"a\">I\n  <collision><geometry><mesh filename=\"nowhere.stl\"/></geometry></collision>\n</link>\n</robot>\n",
       "bad.urdf:3:24: error: link 'a': the collision mesh 'nowhere.stl' does not exist"},
      {"bad xml", "<robot name=\"r\">\n<link name=\"a\">\n</robot>\n", "bad.urdf:3:"},
      {"revolute without limit (urdfdom)",
       "<robot name=\"r\">\n<link name=\"a\">I</link>\n<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n<link name=\"b\">I</link>\n</robot>\n",
       "bad.urdf:3:1: error: URDF:"},
      {"inertia violating the triangle inequality",
       "<robot name=\"r\">\n<link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"3\"/></inertial></link>\n</robot>\n",
       "bad.urdf:2:16: error: link 'a': the inertia violates the triangle inequality"},
      {"inertia with a negative principal moment",
       "<robot name=\"r\">\n<link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"2\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n</robot>\n",
       "bad.urdf:2:16: error: link 'a': the inertia has a negative principal moment"},
      {"mimic joint",
       "<robot name=\"r\">\n<link name=\"a\">I</link>\n<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n<link name=\"b\">I</link>\n"
       "<joint name=\"k\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/><mimic joint=\"j\"/></joint>\n<link name=\"c\">I</link>\n</robot>\n",
       "bad.urdf:5:1: error: joint 'k': <mimic> joints are not supported yet"},
  };
  for (const auto& c : cases) {
    std::string text = c.urdf;
    for (size_t p; (p = text.find(">I<")) != std::string::npos || (p = text.find(">I\n")) != std::string::npos;)
      text.replace(p + 1, 1, inertial);
    write_temp("bad.urdf", text);
    const std::string out = errors_of("param x = 1\nbody robot = urdf(\"bad.urdf\")\n", temp_dir());
    EXPECT_NE(out.find(c.expect), std::string::npos) << c.what << ":\n" << out;
    EXPECT_NE(out.find("in the URDF body 'robot' at " + temp_dir() + "/scene.sps:2:14"), std::string::npos)
        << c.what << ":\n" << out;
  }
  // A mesh that exists is drawn, not a contact shape: the link has none unless the scene sets one.
  write_temp("a.stl", "solid a\nendsolid a\n");
  write_temp("mesh.urdf", "<robot name=\"r\">\n<link name=\"a\">" + inertial +
                              "<collision><geometry><mesh filename=\"a.stl\"/></geometry></collision></link>\n</robot>\n");
  const spec::Body b = load_body("body robot = urdf(\"mesh.urdf\") { link a { shape = box(0.1 m, 0.1 m, 0.1 m) } }\n", temp_dir());
  EXPECT_EQ(b.links.size(), 1u);
  EXPECT_EQ(b.links[0].shape.kind, spec::Shape::Kind::Box);
  EXPECT_EQ(load_body("body robot = urdf(\"mesh.urdf\")\n", temp_dir()).links[0].shape.kind, spec::Shape::Kind::None);
  // The scene's own mistakes: a missing file (at the path string), a parent the URDF sets.
  EXPECT_NE(errors_of("body robot = urdf(\"nowhere.urdf\")\n", temp_dir()).find("scene.sps:1:19: error:"), std::string::npos);
  EXPECT_NE(errors_of("body robot = urdf(\"mesh.urdf\") { link a { parent = a; shape = none } }\n", temp_dir())
                .find("the parent of link 'a' is given by the URDF"),
            std::string::npos);
  EXPECT_NE(errors_of("body robot = urdf(path = \"mesh.urdf\")\n", temp_dir()).find("scene.sps:1:14: error: a URDF body is written"),
            std::string::npos);
}


// The scene's block comes before the URDF's checks it can satisfy; a URDF that did not import
// gives no follow-on errors; a note pointing into the URDF names it.
TEST(Urdf, OverridesFixWhatTheyCanAndFailuresDoNotCascade) {
  const std::string I = R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";
  write_temp("fixable.urdf", "<robot name=\"r\">\n<link name=\"a\">" + I +
                                 "</link>\n<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                                 "<link name=\"b\"/>\n"
                                 "<joint name=\"k\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
                                 "<link name=\"c\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                                 "iyy=\"0.01\" iyz=\"0\" izz=\"0.05\"/></inertial></link>\n</robot>\n");
  // Alone: b has no mass on a moving joint, c's inertia violates the triangle inequality.
  const std::string alone = errors_of("body robot = urdf(\"fixable.urdf\")\n", temp_dir());
  EXPECT_NE(alone.find("fixable.urdf:4:1: error: link 'b' has no mass"), std::string::npos) << alone;
  EXPECT_NE(alone.find("fixable.urdf:6:16: error: link 'c': the inertia violates the triangle inequality"),
            std::string::npos) << alone;
  // The block gives b a mass and an inertia and c an inertia: fine.
  const spec::Body b = load_body(R"(body robot = urdf("fixable.urdf") {
  link b { mass = 0.5 kg; inertia = [0.001, 0.001, 0.001] kg*m^2 }
  link c { inertia = [0.01, 0.01, 0.015] kg*m^2 }
}
)", temp_dir());
  ASSERT_EQ(b.links.size(), 3u);
  EXPECT_EQ(b.links[1].mass, 0.5);
  // A mass alone does not make b's missing inertia.
  EXPECT_NE(errors_of("body robot = urdf(\"fixable.urdf\") { link b { mass = 0.5 kg }\n link c { inertia = [0.01, 0.01, 0.015] kg*m^2 } }\n",
                      temp_dir()).find("link 'b' has no mass"),
            std::string::npos);
  // A floating base without mass is fine once the scene fixes it.
  write_temp("massless_root.urdf", "<robot name=\"r\">\n<link name=\"base\"/>\n"
                                   "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/></joint>\n"
                                   "<link name=\"arm\">" + I + "</link>\n</robot>\n");
  EXPECT_NE(errors_of("body robot = urdf(\"massless_root.urdf\")\n", temp_dir()).find("is the base of a floating body"),
            std::string::npos);
  EXPECT_EQ(load_body("body robot = urdf(\"massless_root.urdf\") { fixed_base = true }\n", temp_dir()).links.size(), 2u);
  // No cascade: the body's signals recorded and used by a controller are not reported again.
  write_temp("broken.urdf", "<robot name=\"r\">\n<link name=\"a\">" + I +
                                "<visual><geometry><mesh filename=\"gone.dae\"/></geometry></visual></link>\n</robot>\n");
  const std::string cascade = errors_of(R"(body robot = urdf("broken.urdf")
experiment e { duration = 1 s; step = 1 ms; record = [robot.base.pos, robot.base.height] }
)", temp_dir());
  EXPECT_NE(cascade.find("the visual mesh 'gone.dae' does not exist"), std::string::npos) << cascade;
  EXPECT_EQ(cascade.find("unknown name"), std::string::npos) << cascade;
  // A merged frame is a point: adding it again is a duplicate whose note names the URDF.
  write_temp("tool.urdf", "<robot name=\"r\">\n<link name=\"a\">" + I +
                              "</link>\n<joint name=\"f\" type=\"fixed\"><origin xyz=\"0 0 0.2\"/><parent link=\"a\"/><child link=\"tool0\"/></joint>\n"
                              "<link name=\"tool0\"/>\n</robot>\n");
  const spec::Body t = load_body("body robot = urdf(\"tool.urdf\")\n", temp_dir());
  ASSERT_EQ(t.links.size(), 1u);
  ASSERT_EQ(t.links[0].points.size(), 1u);
  EXPECT_EQ(t.links[0].points[0].name, "tool0");
  EXPECT_EQ(t.links[0].points[0].pos[2], 0.2);
  const std::string dup = errors_of("body robot = urdf(\"tool.urdf\") { link a { point tool0 = [0, 0, 0] m } }\n", temp_dir());
  EXPECT_NE(dup.find("first defined at " + temp_dir() + "/tool.urdf:4:1"), std::string::npos) << dup;
}

// Turned collision shapes keep their rotation (a cylinder along x, a box at 30 degrees), and
// several collision elements are several shapes; the MJCF export writes them turned.
TEST(Urdf, TurnedAndSeveralCollisionShapes) {
  const std::string I = R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";
  write_temp("shapes.urdf", "<robot name=\"r\">\n<link name=\"a\">" + I +
                                "<collision><origin rpy=\"0 1.5707963267948966 0\"/><geometry><cylinder radius=\"0.05\" length=\"0.4\"/></geometry></collision>"
                                "<collision><origin xyz=\"0.1 0 0\" rpy=\"0 0 0.5235987755982988\"/><geometry><box size=\"0.1 0.2 0.3\"/></geometry></collision>"
                                "</link>\n</robot>\n");
  const std::string scene = "body robot = urdf(\"shapes.urdf\")\n";
  const spec::Body b = load_body(scene, temp_dir());
  ASSERT_EQ(b.links.size(), 1u);
  const spec::Link& l = b.links[0];
  EXPECT_EQ(l.shape.kind, spec::Shape::Kind::Cylinder);
  EXPECT_TRUE(l.shape.turned());
  EXPECT_NEAR(std::abs(l.shape.quat[1]), std::sqrt(0.5), 1e-15);   // pi/2 about y
  ASSERT_EQ(l.more_shapes.size(), 1u);
  EXPECT_EQ(l.more_shapes[0].shape.kind, spec::Shape::Kind::Box);
  EXPECT_NEAR(l.more_shapes[0].shape.quat[2], std::sin(0.5235987755982988 / 2), 1e-15);
  EXPECT_EQ(l.more_shapes[0].offset[0], 0.1);
  LoadResult r = load_scene_text(scene, temp_dir() + "/urdf_test.sps");
  ASSERT_TRUE(r.ok()) << r.rendered();
  std::string err;
  const auto xml = scene_to_mjcf(*r.scene, "test", &err);
  ASSERT_TRUE(xml) << err;
  EXPECT_NE(xml->find("name=\"robot.a.1\""), std::string::npos) << *xml;
  EXPECT_NE(xml->find("quat="), std::string::npos) << *xml;
  // The scene's shape replaces both.
  const spec::Body c = load_body("body robot = urdf(\"shapes.urdf\") { link a { shape = sphere(0.1 m) } }\n", temp_dir());
  EXPECT_EQ(c.links[0].shape.kind, spec::Shape::Kind::Sphere);
  EXPECT_TRUE(c.links[0].more_shapes.empty());
}

// package:// paths: ROS_PACKAGE_PATH, then the URDF's folder and its parents.
TEST(Urdf, PackagePathsResolve) {
  const fs::path root = fs::path(temp_dir()) / "ws";
  fs::create_directories(root / "src" / "my_robot" / "meshes");
  fs::create_directories(root / "elsewhere");
  std::ofstream(root / "src" / "my_robot" / "meshes" / "a.stl") << "solid a\nendsolid a\n";
  const std::string I = R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";
  const std::string urdf = "<robot name=\"r\">\n<link name=\"a\">" + I +
                           "<visual><geometry><mesh filename=\"package://my_robot/meshes/a.stl\"/></geometry></visual></link>\n</robot>\n";
  // Beside the package (a parent of the URDF's folder holds it): found without ROS_PACKAGE_PATH.
  std::ofstream(root / "src" / "my_robot" / "r.urdf") << urdf;
  std::ofstream(root / "elsewhere" / "r.urdf") << urdf;
  unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(load_body("body robot = urdf(\"ws/src/my_robot/r.urdf\")\n", temp_dir()).links.size(), 1u);
  // Elsewhere: not found, unless ROS_PACKAGE_PATH names the folder holding the package.
  EXPECT_NE(errors_of("body robot = urdf(\"ws/elsewhere/r.urdf\")\n", temp_dir()).find("the visual mesh 'package://my_robot/meshes/a.stl' does not exist"),
            std::string::npos);
  setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (root / "src").string()).c_str(), 1);
  EXPECT_EQ(load_body("body robot = urdf(\"ws/elsewhere/r.urdf\")\n", temp_dir()).links.size(), 1u);
  unsetenv("ROS_PACKAGE_PATH");
}

}  // namespace
}  // namespace sp::dsl
