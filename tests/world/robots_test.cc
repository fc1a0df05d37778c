// The robot descriptions of ../shared/data/robots (nine robots, 20 URDFs, as published: see
// its README) imported as a new user would, `body r = urdf("file.urdf")` and nothing else
// (tools/robot_check.cc, the rows of the table in docs/urdf.md): the ones that import swing
// with their base held for 2 s exactly as MuJoCo does reading our MJCF export, and the ones
// that do not are refused for the reason expected (a missing mesh, mimic joints, joint
// friction, an inertia no rigid body has). Skipped when the folder is absent: the project
// runs without it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "tools/robot_check.h"

namespace sp::tools {
namespace {

namespace fs = std::filesystem;

const std::string kRobots = std::string(SP_SHARED_DATA_DIR) + "/robots";

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += s + "\n";
  return out;
}

TEST(Robots, SharedRobotDescriptionsImportOrSayWhyNot) {
  if (!fs::is_directory(kRobots)) GTEST_SKIP() << kRobots << " is absent: nothing to import";
  const auto files = find_urdfs(kRobots);
  ASSERT_EQ(files.size(), 20u);
  // What each file is expected to give: imported, or a phrase of the first reason.
  const std::map<std::string, std::string> refused = {
      {"a1.urdf", "the visual mesh 'package://example-robot-data/robots/a1_description/meshes/trunk.dae' does not exist"},
      {"icub.urdf", "violates the triangle inequality"},
      {"icub_reduced.urdf", "violates the triangle inequality"},
      {"panda.urdf", "<mimic> joints are not supported"},
      {"panda_collision.urdf", "<mimic> joints are not supported"},
      {"talos_full_v2.urdf", "joint (Coulomb) friction is not modelled"},
      {"talos_full_v2_box.urdf", "joint (Coulomb) friction is not modelled"},
      {"talos_left_arm.urdf", "joint (Coulomb) friction is not modelled"},
      {"talos_reduced.urdf", "joint (Coulomb) friction is not modelled"},
      {"talos_reduced_box.urdf", "joint (Coulomb) friction is not modelled"},
      {"talos_reduced_corrected.urdf", "joint (Coulomb) friction is not modelled"},
  };
  const std::string scratch = (fs::path(::testing::TempDir()) / "sp_robots_test").string();
  int imported = 0;
  for (const auto& f : files) {
    const std::string name = fs::path(f).filename().string();
    SCOPED_TRACE(name);
    const RobotResult r = check_robot(f, name, scratch);
    const auto it = refused.find(name);
    if (it != refused.end()) {
      EXPECT_FALSE(r.imported);
      ASSERT_FALSE(r.errors.empty());
      EXPECT_NE(r.errors[0].find(it->second), std::string::npos) << joined(r.errors);
      continue;
    }
    ASSERT_TRUE(r.imported) << joined(r.errors);
    ++imported;
    EXPECT_GT(r.dofs, 0);
    EXPECT_EQ(r.links + r.merged, r.urdf_links);
    std::printf("%s: %d links (%d merged, %d with a full tensor), %d DOF, %.2f kg; 2 s swing, base held: max |dq| "
                "against MuJoCo reading our MJCF %.2g rad, reading the URDF %.2g rad (-1: MuJoCo refuses it); "
                "largest swing %.2f rad\n",
                name.c_str(), r.links, r.merged, r.rotated, r.dofs, r.mass, r.diff_mjcf, r.diff_urdf, r.travel);
    if (!have_mujoco()) continue;
    EXPECT_TRUE(r.compared) << r.compare_note;
    EXPECT_GE(r.diff_mjcf, 0) << r.compare_note;
    EXPECT_LT(r.diff_mjcf, 1e-8);
    EXPECT_GT(r.travel, 0.05);   // it really swings
    // MuJoCo reading the URDF itself: exact where every tensor is diagonal; with full tensors
    // its mju_eig3 leaves the principal axes off by up to ~1e-6 rad (UrdfInertia.*), which
    // a 2 s swing through chaotic motion amplifies.
    if (r.diff_urdf >= 0 && r.rotated == 0) EXPECT_LT(r.diff_urdf, 1e-8);
  }
  EXPECT_EQ(imported, 9);
}

}  // namespace
}  // namespace sp::tools
