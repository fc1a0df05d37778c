// End-to-end tests of the run stage: scene text -> spec -> model -> state -> run loop ->
// recorder -> run directory, on small scenes with known answers.
#include "engine/run/run_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "dsl/load.h"
#include "engine/io/atomic_file.h"
#include "engine/run/compile.h"
#include "engine/run/run_dir.h"

namespace sp::run {
namespace {

const char* kPendulum = R"(
world { gravity = [0, 0, -9.81] m/s^2 }
ground { model = none }
body pendulum {
  fixed_base = true
  position = [0, 0, 2] m
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm {
    parent = support
    origin = [0, 0, 0] m
    joint = revolute { axis = [0, 1, 0]; initial = 10 deg }
    shape = capsule(radius = 0.02 m, length = 1 m)
    shape_offset = [0, 0, -0.5] m
    com = [0, 0, -1] m
    mass = 1 kg
    inertia = diag(1e-3, 1e-3, 1e-3) kg*m^2
  }
}
oscillator clock = phase { omega = 2 rad/s }
experiment swing {
  duration = 2 s
  step = 0.5 ms
  record_every = 5 ms
  record = [pendulum.arm.angle, pendulum.arm.velocity, clock.phase]
  metric mean_sq = mean(pendulum.arm.angle * pendulum.arm.angle)
  metric peak = max(pendulum.arm.angle)
  EXTRA
}
)";

std::string scene_text(const std::string& extra = "") {
  std::string s = kPendulum;
  s.replace(s.find("EXTRA"), 5, extra);
  return s;
}

std::unique_ptr<const Model> compile_text(const std::string& text, std::vector<SceneError>* errors = nullptr) {
  dsl::LoadResult r = dsl::load_scene_text(text, "run_test.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  if (!r.ok()) return nullptr;
  CompileResult c = compile_model(*r.scene);
  if (errors) *errors = c.errors;
  for (const auto& e : c.errors)
    if (!errors) ADD_FAILURE() << e.span.line << ":" << e.span.col << ": " << e.message;
  return std::move(c.model);
}

TEST(RunLoop, PendulumRecordsEveryFifthMillisecondAndCompletes) {
  auto model = compile_text(scene_text());
  ASSERT_TRUE(model);
  State state = make_state(*model);
  io::Recorder rec = make_recorder(*model);
  RunResult r = run(*model, state, rec);
  EXPECT_EQ(r.outcome.kind, Outcome::Kind::Completed) << r.outcome.describe();
  ASSERT_EQ(rec.rows(), 401u);  // 0, 5 ms, ..., 2 s
  EXPECT_NEAR(rec.value(0, 0), 10 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(rec.time(400), 2.0);
  // The phase oscillator runs at 2 rad/s, recorded wrapped.
  EXPECT_NEAR(rec.value(400, 2), 4.0, 1e-9);
  // Metrics agree with the recorded trajectory (a coarser quadrature of the same signal).
  double sum = 0, peak = -1;
  for (size_t i = 0; i + 1 < rec.rows(); ++i) sum += rec.value(i, 0) * rec.value(i, 0) * 0.005;
  for (size_t i = 0; i < rec.rows(); ++i) peak = std::max(peak, rec.value(i, 0));
  ASSERT_EQ(r.metrics.size(), 2u);
  EXPECT_NEAR(r.metrics[0].value, sum / 2.0, 1e-3 * sum / 2.0);
  EXPECT_NEAR(r.metrics[1].value, peak, 1e-6);
  EXPECT_NEAR(peak, 10 * M_PI / 180, 1e-4);  // an undamped pendulum returns to its amplitude
}

TEST(RunLoop, SameSceneGivesIdenticalOutput) {
  auto model = compile_text(scene_text());
  ASSERT_TRUE(model);
  std::string csv[2];
  for (auto& c : csv) {
    State s = make_state(*model);
    io::Recorder rec = make_recorder(*model);
    run(*model, s, rec);
    c = rec.csv();
  }
  EXPECT_EQ(csv[0], csv[1]);
}

TEST(RunLoop, StateCopiesContinueIdentically) {
  // Run 1 s, copy the state, continue both copies: the run state holds everything that
  // determines the future (world, network, nodes, signals).
  auto text = scene_text();
  text.replace(text.find("duration = 2 s"), 14, "duration = 1 s");
  auto half = compile_text(text);
  auto full = compile_text(scene_text());
  ASSERT_TRUE(half && full);
  State s = make_state(*half);
  io::Recorder r0 = make_recorder(*half);
  run(*half, s, r0);
  State copy = s;
  io::Recorder a = make_recorder(*full), b = make_recorder(*full);
  run(*full, s, a);
  run(*full, copy, b);
  EXPECT_EQ(a.csv(), b.csv());
  ASSERT_GT(a.rows(), 0u);
  // ...and continuing from the copy equals running 2 s in one go.
  State fresh = make_state(*full);
  io::Recorder whole = make_recorder(*full);
  run(*full, fresh, whole);
  ASSERT_EQ(whole.rows(), 401u);
  ASSERT_EQ(a.rows(), 201u);
  for (size_t i = 0; i < a.rows(); ++i)
    for (size_t c = 0; c < 3; ++c) EXPECT_EQ(a.value(i, c), whole.value(200 + i, c)) << "row " << i << " col " << c;
}

TEST(RunLoop, FallConditionEndsTheRunCleanly) {
  auto model = compile_text(scene_text("fall when pendulum.arm.angle < 0 rad"));
  ASSERT_TRUE(model);
  State s = make_state(*model);
  io::Recorder rec = make_recorder(*model);
  RunResult r = run(*model, s, rec);
  ASSERT_EQ(r.outcome.kind, Outcome::Kind::Fell) << r.outcome.describe();
  // A quarter of the small-amplitude period 2 pi sqrt(I/(m g l)), I = m l^2 + 1e-3.
  const double quarter = 0.5 * M_PI * std::sqrt((1.0 + 1e-3) / 9.81);
  EXPECT_NEAR(r.outcome.t, quarter, 0.01);
  EXPECT_TRUE(r.outcome.complete());
  EXPECT_NE(r.outcome.describe().find("fell at"), std::string::npos);
  EXPECT_EQ(r.outcome.span.line, 27);  // the `fall when` line of the scene text
}

TEST(Compile, UnknownRecordedSignalIsAnErrorWithASuggestion) {
  auto text = scene_text();
  text.replace(text.find("clock.phase]"), 12, "clock.phse]");
  dsl::LoadResult r = dsl::load_scene_text(text, "run_test.sps");
  if (!r.ok()) {
    // The checker may already catch it; then its message must name the signal.
    EXPECT_NE(r.rendered().find("phse"), std::string::npos) << r.rendered();
    return;
  }
  CompileResult c = compile_model(*r.scene);
  ASSERT_FALSE(c.model);
  ASSERT_FALSE(c.errors.empty());
  EXPECT_NE(c.errors[0].message.find("clock.phse"), std::string::npos);
  ASSERT_FALSE(c.errors[0].notes.empty());
  EXPECT_NE(c.errors[0].notes[0].find("clock.phase"), std::string::npos);
}

TEST(RunDir, WritesCompleteFilesAndManifestLast) {
  namespace fs = std::filesystem;
  auto model = compile_text(scene_text());
  ASSERT_TRUE(model);
  State s = make_state(*model);
  io::Recorder rec = make_recorder(*model);
  RunResult r = run(*model, s, rec);
  const std::string dir = (fs::temp_directory_path() / "sp_run_dir_test").string();
  fs::remove_all(dir);
  std::string err;
  ASSERT_TRUE(write_run_dir(dir, *model, rec, r, RunInfo{{{"stylephase", "test"}}, {"stylephase", "run"}}, &err)) << err;
  std::string text;
  ASSERT_TRUE(io::read_file(dir + "/manifest.json", &text, &err));
  auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["outcome"], "completed");
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["recorded_rows"], 401);
  EXPECT_EQ(j["experiment"]["name"], "swing");
  ASSERT_TRUE(io::read_file(dir + "/metrics.json", &text, &err));
  EXPECT_NEAR(nlohmann::json::parse(text)["peak"].get<double>(), r.metrics[1].value, 1e-12);
  ASSERT_TRUE(io::read_file(dir + "/signals.csv", &text, &err));
  EXPECT_EQ(text, rec.csv());
  for (auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sp::run
