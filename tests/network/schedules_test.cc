// Gains that are schedules, expressions of time and signals, or switched by events.
#include <cmath>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

using Op = spec::Expr::Op;

spec::Expr time_expr() { return op(Op::Time, {}); }

// One oscillator "pg" (omega 4) driven by a held external phase 5 t with gain `gain`.
Harness driven(spec::Expr gain) {
  Harness h;
  auto pg = phase_osc("pg", 4.0, 0.0, {{"ext.phase", 0.0}});
  pg.inputs[0].gain = std::move(gain);
  h.scene.network.oscillators.push_back(pg);
  EXPECT_TRUE(h.build({{"ext.phase", 1}, {"ext.switch", 1}})) << h.errors();
  return h;
}
auto drive(Harness& h) {
  return [&h](double t) { h.sig("ext.phase") = 5.0 * t; };
}

TEST(Schedules, EventGainIsZeroBeforeTheEventAndLocksAfter) {
  // after(t > 2 s) * 3 /s
  Harness h = driven(op(Op::Mul, {op(Op::Latch, {op(Op::Gt, {time_expr(), num(2.0)})}), num(3.0)}));
  ASSERT_TRUE(h.run(3999, 0.5e-3, drive(h)).ok);   // up to t = 1.9995 s: free running
  EXPECT_NEAR(h.sig("pg.phase"), 4.0 * h.t, 1e-9);
  ASSERT_TRUE(h.run(40000, 0.5e-3, drive(h)).ok);  // locked to the input at 5 rad/s
  const double p0 = h.sig("pg.phase");
  ASSERT_TRUE(h.run(2000, 0.5e-3, drive(h)).ok);
  EXPECT_NEAR((h.sig("pg.phase") - p0) / 1.0, 5.0, 1e-6);
  // held input 5 t: sin(5 t - phi) = (5 - 4)/3 at lock (up to the half-step hold delay)
  EXPECT_NEAR(std::sin(5.0 * (h.t - 0.5e-3) - h.sig("pg.phase")), 1.0 / 3.0, 5e-3);
}

TEST(Schedules, SignalThresholdEventSwitchesOnceAndStays) {
  // after(ext.switch > 0.5) * 3
  Harness h = driven(op(Op::Mul, {op(Op::Latch, {op(Op::Gt, {sig("ext.switch"), num(0.5)})}), num(3.0)}));
  ASSERT_TRUE(h.run(1000, 0.5e-3, drive(h)).ok);
  EXPECT_NEAR(h.sig("pg.phase"), 4.0 * h.t, 1e-9);
  h.sig("ext.switch") = 1.0;
  ASSERT_TRUE(h.run(1, 0.5e-3, drive(h)).ok);
  h.sig("ext.switch") = 0.0;   // the event has happened: the gain stays on
  ASSERT_TRUE(h.run(40000, 0.5e-3, drive(h)).ok);
  const double p0 = h.sig("pg.phase");
  ASSERT_TRUE(h.run(2000, 0.5e-3, drive(h)).ok);
  EXPECT_NEAR(h.sig("pg.phase") - p0, 5.0, 1e-6);
}

TEST(Schedules, PiecewiseLinearGainRampsWithTime) {
  // schedule linear { 0 s: 0, 10 s: 2 }: below the locking gain K = 1 until t = 5 s.
  spec::Expr sched = op(Op::Piecewise, {time_expr()});
  sched.table = {{0.0, 0.0}, {10.0, 2.0}};
  Harness h = driven(sched);
  ASSERT_TRUE(h.run(8000, 0.5e-3, drive(h)).ok);   // 4 s: K < 1, drifting
  const double drift = (5.0 * h.t - h.sig("pg.phase"));
  EXPECT_GT(drift, 1.0);
  ASSERT_TRUE(h.run(40000, 0.5e-3, drive(h)).ok);  // K = 2 from 10 s on: locked
  const double p0 = h.sig("pg.phase");
  ASSERT_TRUE(h.run(2000, 0.5e-3, drive(h)).ok);
  EXPECT_NEAR(h.sig("pg.phase") - p0, 5.0, 1e-6);
}

TEST(Schedules, StepScheduleOnTheNaturalFrequency) {
  // omega = schedule step { 0 s: 4, 1 s: 6 }: phase = 4 + 6 (t - 1) after 1 s exactly.
  Harness h;
  auto pg = phase_osc("pg", 0.0, 0.0, {});
  spec::Expr st = op(Op::Steps, {time_expr()});
  st.table = {{0.0, 4.0}, {1.0, 6.0}};
  pg.params["omega"] = value(st);
  h.scene.network.oscillators.push_back(pg);
  ASSERT_TRUE(h.build()) << h.errors();
  ASSERT_TRUE(h.run(4000, 0.5e-3).ok);   // 2 s
  EXPECT_NEAR(h.sig("pg.phase"), 4.0 + 6.0, 1e-9);
}

}  // namespace
}  // namespace sp::network::testing
