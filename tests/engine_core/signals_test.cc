#include "engine/plugin/signals.h"

#include <gtest/gtest.h>

namespace sp::engine {
namespace {

TEST(SignalTable, AddsContiguousSlotsAndRejectsDuplicates) {
  SignalTable t;
  SignalSlot a = t.add("robot.r_knee.angle", 1);
  SignalSlot b = t.add("pg_style.w", 6);
  SignalSlot c = t.add("pg.phase", 1, true);
  EXPECT_EQ(a.offset, 0);
  EXPECT_EQ(b.offset, 1);
  EXPECT_EQ(b.size, 6);
  EXPECT_EQ(c.offset, 7);
  EXPECT_TRUE(c.phase);
  EXPECT_EQ(t.total_size(), 8);
  EXPECT_FALSE(t.add("pg.phase", 1).valid());
  EXPECT_EQ(t.total_size(), 8);
}

TEST(SignalTable, FindsWholeSignalsAndElements) {
  SignalTable t;
  t.add("a.x", 1);
  t.add("b.w", 3, true);
  auto w = t.find("b.w");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->size, 3);
  auto w2 = t.find("b.w[2]");
  ASSERT_TRUE(w2);
  EXPECT_EQ(w2->offset, 3);
  EXPECT_EQ(w2->size, 1);
  EXPECT_TRUE(w2->phase);
  EXPECT_FALSE(t.find("b.w[3]"));
  EXPECT_FALSE(t.find("b.w[-1]"));
  EXPECT_FALSE(t.find("b.w[x]"));
  EXPECT_FALSE(t.find("b.w]"));
  EXPECT_FALSE(t.find("c.z"));
}

TEST(SignalTable, SuggestsCloseNames) {
  SignalTable t;
  t.add("robot.r_knee.angle", 1);
  t.add("robot.l_knee.angle", 1);
  t.add("cop.phase", 1);
  EXPECT_EQ(t.closest("cop.phse"), "cop.phase");
  EXPECT_EQ(t.closest("robot.r_kne.angle"), "robot.r_knee.angle");
  EXPECT_EQ(t.closest("something.else.entirely"), "");
}

}  // namespace
}  // namespace sp::engine
