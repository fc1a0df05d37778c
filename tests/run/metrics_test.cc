// Metric windows and reducers (docs/language.md, "The experiment"): point reducers take the
// states at from <= t <= to, including the final state (final(x) is the last row of
// signals.csv); integrating reducers the steps [t, t + step) inside the window; a window the
// run did not reach is null in metrics.json and marked in manifest.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "dsl/load.h"
#include "engine/io/atomic_file.h"
#include "engine/run/compile.h"
#include "engine/run/run_dir.h"
#include "engine/run/run_loop.h"

namespace sp::run {
namespace {

struct Ran {
  std::unique_ptr<const Model> model;
  io::Recorder rec{{}};
  RunResult result;
  const MetricValue& metric(const std::string& n) const {
    for (const auto& m : result.metrics)
      if (m.name == n) return m;
    throw std::runtime_error("no metric " + n);
  }
};

Ran run_text(const std::string& extra, const std::string& integrator = "semi_implicit_euler") {
  const std::string text = R"(
world { gravity = [0, 0, -9.81] m/s^2; integrator = )" + integrator + R"( }
body ball { position = [0, 0, 10] m; link base { shape = sphere(0.1 m); mass = 1 kg } }
experiment e {
  duration = 1 s
  step = 1 ms
  record = [ball.base.height]
  metric final_z = final(ball.base.height)
  metric time = integral(1 + 0 * t / 1 s)
  metric window = integral(1 + 0 * t / 1 s) from 0.2 s to 0.5 s
  metric peak_t = max(t) to 0.5 s
  metric first_t = min(t) from 0.2 s
  metric mean_t = mean(t) from 0.2 s to 0.5 s
  metric late = mean(t) from 2 s
  metric past_end = max(t) from 0.5 s to 3 s
)" + extra + "\n}\n";
  Ran out;
  dsl::LoadResult r = dsl::load_scene_text(text, "metrics_test.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  if (!r.ok()) return out;
  CompileResult c = compile_model(*r.scene);
  EXPECT_TRUE(c.model);
  out.model = std::move(c.model);
  State s = make_state(*out.model);
  out.rec = make_recorder(*out.model);
  out.result = run(*out.model, s, out.rec);
  return out;
}

TEST(Metrics, FinalIsTheLastRecordedRowAndWindowsAreExact) {
  Ran r = run_text("");
  ASSERT_TRUE(r.model);
  ASSERT_EQ(r.rec.rows(), 1001u);
  // final(x): the state at t = duration, the last row of signals.csv (was the row before: 9.8 mm off here).
  EXPECT_EQ(r.metric("final_z").value, r.rec.value(1000, 0));
  EXPECT_EQ(r.metric("final_z").window, MetricValue::Window::Complete);
  // integral over [0, duration] is the duration; over [0.2 s, 0.5 s] exactly 0.3 s (a step at
  // t = 0.5 s does not leak in: it was 0.301).
  EXPECT_NEAR(r.metric("time").value, 1.0, 1e-12);
  EXPECT_NEAR(r.metric("window").value, 0.3, 1e-12);
  EXPECT_NEAR(r.metric("mean_t").value, 0.3495, 1e-12);   // left rectangles of t over [0.2, 0.5)
  // Point reducers: both ends inclusive.
  EXPECT_NEAR(r.metric("peak_t").value, 0.5, 1e-12);
  EXPECT_NEAR(r.metric("first_t").value, 0.2, 1e-12);
  EXPECT_EQ(r.metric("window").samples, 301);
  // A window past the end: not reached (no value); one reaching past it: complete up to the end.
  EXPECT_FALSE(r.metric("late").defined);
  EXPECT_TRUE(std::isnan(r.metric("late").value));
  EXPECT_EQ(r.metric("late").window, MetricValue::Window::NotReached);
  EXPECT_EQ(r.metric("past_end").window, MetricValue::Window::Complete);
  EXPECT_NEAR(r.metric("past_end").value, 1.0, 1e-12);
}

TEST(Metrics, FreeFallErrorOfTheDefaultIntegratorAndRk4) {
  // docs/physics.md: semi-implicit Euler is off by g t dt / 2 (4.9 mm after 1 s at 1 ms); RK4 is exact.
  Ran euler = run_text("");
  ASSERT_TRUE(euler.model);
  EXPECT_NEAR(euler.metric("final_z").value, 10 - 9.81 / 2 - 9.81 * 1e-3 / 2, 1e-9);
  Ran rk4 = run_text("", "rk4");
  ASSERT_TRUE(rk4.model);
  EXPECT_NEAR(rk4.metric("final_z").value, 10 - 9.81 / 2, 1e-9);
}

TEST(Metrics, AFallLeavesLaterWindowsNotReachedAndTheRunDirSaysSo) {
  Ran r = run_text("  fall when t > 0.7005 s\n  metric after_fall = mean(t) from 0.8 s\n  metric across = max(t) from 0.6 s to 0.9 s");
  ASSERT_TRUE(r.model);
  ASSERT_EQ(r.result.outcome.kind, Outcome::Kind::Fell);
  EXPECT_EQ(r.metric("after_fall").window, MetricValue::Window::NotReached);
  EXPECT_EQ(r.metric("across").window, MetricValue::Window::Partial);
  EXPECT_NEAR(r.metric("across").value, 0.701, 1e-12);   // the state at the fall is sampled
  EXPECT_NEAR(r.metric("final_z").value, r.rec.value(r.rec.rows() - 1, 0), 0);
  namespace fs = std::filesystem;
  const std::string dir = (fs::temp_directory_path() / "sp_metrics_test").string();
  fs::remove_all(dir);
  std::string err, text;
  ASSERT_TRUE(write_run_dir(dir, *r.model, r.rec, r.result, RunInfo{{{"stylephase", "test"}}, {"stylephase", "run"}}, &err)) << err;
  ASSERT_TRUE(io::read_file(dir + "/metrics.json", &text, &err));
  auto metrics = nlohmann::json::parse(text);
  EXPECT_TRUE(metrics["after_fall"].is_null());
  EXPECT_TRUE(metrics["late"].is_null());
  EXPECT_TRUE(metrics["across"].is_number());
  ASSERT_TRUE(io::read_file(dir + "/manifest.json", &text, &err));
  auto w = nlohmann::json::parse(text)["metric_windows"];
  EXPECT_EQ(w["after_fall"]["window"], "not_reached");
  EXPECT_EQ(w["after_fall"]["samples"], 0);
  EXPECT_EQ(w["across"]["window"], "partial");
  EXPECT_EQ(w["window"]["window"], "complete");
  EXPECT_EQ(w["late"]["to"], nullptr);   // no `to`: up to the end
  EXPECT_EQ(w["window"]["to"], 0.5);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sp::run
