// A URDF body's collision geometry is its contact geometry with Bullet's own ground: a crate
// whose box is turned 90 degrees about z in the URDF (its x and y edges swap when folded
// into stylephase's frames) and a ball, both dropped on a `bullet` ground, come to rest on
// their shapes; with `shape = none` set by the scene the crate falls through the ground.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dsl/load.h"
#include "tests/world/test_context.h"

namespace sp::world::testing {
namespace {

namespace fs = std::filesystem;

const char* kCrate = R"(<?xml version="1.0"?>
<robot name="crate">
  <link name="crate">
    <inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/><geometry><box size="0.6 0.2 0.4"/></geometry></collision>
  </link>
</robot>
)";
const char* kBall = R"(<?xml version="1.0"?>
<robot name="ball">
  <link name="ball">
    <inertial><mass value="1"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
</robot>
)";

spec::Scene load(const std::string& crate_block) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sp_urdf_contact";
  fs::create_directories(dir);
  std::ofstream(dir / "crate.urdf") << kCrate;
  std::ofstream(dir / "ball.urdf") << kBall;
  const std::string text = "ground { model = bullet; friction = 0.8; restitution = 0 }\n"
                           "body crate = urdf(\"crate.urdf\") { position = [0, 0, 0.5] m" + crate_block + " }\n"
                           "body ball = urdf(\"ball.urdf\") { position = [2, 0, 0.5] m }\n"
                           "experiment e { duration = 2 s; step = 0.5 ms }\n";
  dsl::LoadResult r = dsl::load_scene_text(text, (dir / "scene.sps").string());
  EXPECT_TRUE(r.ok()) << r.rendered();
  return r.scene ? *r.scene : spec::Scene{};
}

TEST(UrdfContact, CollisionShapesAreTheContactGeometry) {
  spec::Scene s = load("");
  ASSERT_EQ(s.bodies.size(), 2u);
  const spec::Shape& box = s.bodies[0].links[0].shape;
  ASSERT_EQ(box.kind, spec::Shape::Kind::Box);
  EXPECT_NEAR(box.size[0], 0.2, 1e-15);   // turned by 90 degrees: the edges swap
  EXPECT_NEAR(box.size[1], 0.6, 1e-15);
  Harness h(s);
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  while (h.t < 2.0) ASSERT_TRUE(h.step().ok);
  std::printf("URDF crate at rest at z = %.4f m (half height 0.2 m), ball at z = %.4f m (radius 0.1 m)\n",
              h.get("crate.base.pos[2]"), h.get("ball.base.pos[2]"));
  EXPECT_NEAR(h.get("crate.base.pos[2]"), 0.2, 0.01);
  EXPECT_NEAR(h.get("ball.base.pos[2]"), 0.1, 0.01);
  EXPECT_LT(std::abs(h.get("crate.base.linvel[2]")), 0.05);
}

TEST(UrdfContact, WithoutItsShapeTheCrateFallsThrough) {
  Harness h(load("; link crate { shape = none }"));
  ASSERT_TRUE(h.compile()) << (h.ctx.errors.empty() ? "" : h.ctx.errors[0]);
  while (h.t < 1.0) ASSERT_TRUE(h.step().ok);
  EXPECT_LT(h.get("crate.base.pos[2]"), -2.0);
}

}  // namespace
}  // namespace sp::world::testing
