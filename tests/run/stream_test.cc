// The streamed run directory (engine/run/run_dir.h RunWriter, engine/io/row_sinks.h): the
// file it streams is byte for byte the in-memory recorder's CSV whatever the chunk size; the
// manifest says "running" until the end; a stop request ends the run as Interrupted with the
// metrics' windows marked; a sink that fails stops the run with an error naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "dsl/load.h"
#include "engine/io/atomic_file.h"
#include "engine/io/row_sinks.h"
#include "engine/run/checkpoint.h"
#include "engine/run/compile.h"
#include "engine/run/run_dir.h"
#include "engine/run/run_loop.h"

namespace sp::run {
namespace {

namespace fs = std::filesystem;

const char* kScene = R"(
world { gravity = [0, 0, -9.81] m/s^2 }
ground { model = none }
body pendulum {
  fixed_base = true
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm {
    parent = support
    joint = revolute { axis = [0, 1, 0]; initial = 10 deg }
    shape = capsule(radius = 0.02 m, length = 1 m)
    shape_offset = [0, 0, -0.5] m
    mass = 1 kg
  }
}
oscillator clock = phase { omega = 2 rad/s }
experiment swing {
  duration = 3 s
  step = 1 ms
  record_every = 5 ms
  record = [pendulum.arm.angle, pendulum.arm.velocity, clock.phase]
  metric peak = max(pendulum.arm.angle)
  metric late = mean(pendulum.arm.angle) from 2.5 s
}
)";

std::unique_ptr<const Model> compile_scene() {
  dsl::LoadResult r = dsl::load_scene_text(kScene, "stream_test.sps");
  EXPECT_TRUE(r.ok()) << r.rendered();
  if (!r.ok()) return nullptr;
  CompileResult c = compile_model(*r.scene);
  EXPECT_TRUE(c.errors.empty());
  return std::move(c.model);
}

nlohmann::json read_json(const std::string& path) {
  std::string text, err;
  EXPECT_TRUE(io::read_file(path, &text, &err)) << err;
  return nlohmann::json::parse(text);
}

std::string temp_dir(const char* name) {
  const std::string d = (fs::temp_directory_path() / name).string();
  fs::remove_all(d);
  return d;
}

TEST(Stream, StreamedCsvIsTheInMemoryCsvForAnyChunkSize) {
  auto model = compile_scene();
  ASSERT_TRUE(model);
  State s0 = make_state(*model);
  io::Recorder mem = make_recorder(*model);
  run(*model, s0, mem);
  ASSERT_EQ(mem.rows(), 601u);
  const std::string dir = temp_dir("sp_stream_chunks");
  fs::create_directories(dir);
  for (size_t chunk : {1u, 7u, 100u, 601u, 5000u}) {
    State s = make_state(*model);
    io::Recorder rec = make_recorder(*model);
    std::string err;
    auto sink = io::open_csv_sink(dir + "/signals.csv", rec.columns(), &err);
    ASSERT_TRUE(sink) << err;
    size_t flushes = 0, last_rows = 0;
    rec.stream_to(std::move(sink), chunk, [&](size_t rows, double) {
      ++flushes;
      EXPECT_GE(rows, last_rows);
      last_rows = rows;
    });
    run(*model, s, rec);
    ASSERT_TRUE(rec.finish()) << rec.error();
    EXPECT_EQ(rec.rows(), 601u);
    EXPECT_EQ(flushes, 601 / chunk + 1) << "chunk " << chunk;   // full chunks, then the rest at finish
    std::string text;
    ASSERT_TRUE(io::read_file(dir + "/signals.csv", &text, &err));
    EXPECT_EQ(text, mem.csv()) << "chunk " << chunk;
  }
  fs::remove_all(dir);
}

TEST(Stream, ManifestSaysRunningUntilTheEnd) {
  auto model = compile_scene();
  ASSERT_TRUE(model);
  const std::string dir = temp_dir("sp_stream_manifest");
  State s = make_state(*model);
  io::Recorder rec = make_recorder(*model);
  RunWriter w(*model, RunInfo{{{"stylephase", "test"}}, {"stylephase", "run"}});
  StreamOptions o;
  o.flush_every = 0.5;
  o.progress_every = 0;   // rewrite the manifest at every flush
  std::string err;
  ASSERT_TRUE(w.begin(dir, rec, o, &err)) << err;
  auto m = read_json(dir + "/manifest.json");
  EXPECT_EQ(m["outcome"], "running");
  EXPECT_EQ(m["complete"], false);
  EXPECT_FALSE(fs::exists(dir + "/metrics.json"));
  RunResult r = run(*model, s, rec);
  // Before finish: the rows of every full chunk are in the file, the manifest says how far.
  m = read_json(dir + "/manifest.json");
  EXPECT_EQ(m["outcome"], "running");
  EXPECT_EQ(m["progress"]["rows"], 600);   // 6 chunks of 100 rows (0.5 s of 5 ms rows); 1 row still buffered
  EXPECT_NEAR(m["progress"]["t"].get<double>(), 2.995, 1e-12);
  ASSERT_TRUE(w.finish(rec, r, &err)) << err;
  m = read_json(dir + "/manifest.json");
  EXPECT_EQ(m["outcome"], "completed");
  EXPECT_EQ(m["complete"], true);
  EXPECT_EQ(m["recorded_rows"], 601);
  EXPECT_FALSE(m.contains("progress"));
  EXPECT_TRUE(fs::exists(dir + "/metrics.json"));
  fs::remove_all(dir);
}

TEST(Stream, StopRequestEndsTheRunAsInterruptedWithWindowsMarked) {
  auto model = compile_scene();
  ASSERT_TRUE(model);
  State s = make_state(*model);
  io::Recorder rec = make_recorder(*model);
  // Stop when the first second is done: request_stop from the flush callback (as a signal
  // handler would, between two steps).
  std::string err;
  const std::string dir = temp_dir("sp_stream_stop");
  fs::create_directories(dir);
  auto sink = io::open_csv_sink(dir + "/signals.csv", rec.columns(), &err);
  rec.stream_to(std::move(sink), 200, [&](size_t rows, double) {
    if (rows >= 200) request_stop(15);
  });
  RunResult r = run(*model, s, rec);
  clear_stop_request();
  ASSERT_EQ(r.outcome.kind, Outcome::Kind::Interrupted);
  EXPECT_EQ(r.outcome.signal, 15);
  EXPECT_NEAR(r.outcome.t, 0.996, 1e-12);   // the step after the row at 0.995 s
  EXPECT_EQ(r.outcome.describe(), "interrupted at 0.9960 s by signal 15");
  EXPECT_FALSE(r.outcome.complete());
  ASSERT_EQ(r.metrics.size(), 2u);
  EXPECT_EQ(r.metrics[0].window, MetricValue::Window::Partial);
  EXPECT_EQ(r.metrics[1].window, MetricValue::Window::NotReached);
  EXPECT_EQ(rec.rows(), 200u);
  fs::remove_all(dir);
}

TEST(Checkpoint, ResumingFromACheckpointGivesTheUninterruptedRun) {
  auto model = compile_scene();
  ASSERT_TRUE(model);
  State s0 = make_state(*model);
  io::Recorder whole = make_recorder(*model);
  const RunResult r0 = run(*model, s0, whole);
  // The same run, checkpointed every 0.7 s (700 steps); the checkpoint at 2.1 s kept, through
  // the file format.
  const std::string dir = temp_dir("sp_checkpoint_test");
  fs::create_directories(dir);
  State s1 = make_state(*model);
  io::Recorder a = make_recorder(*model);
  RunHooks hooks;
  hooks.checkpoint_every = 700;
  int saved = 0;
  std::string err;
  size_t rows_at = 0;
  hooks.checkpoint = [&](const State& st, const RunProgress& p, std::string* e) {
    ++saved;
    if (st.step != 2100) return true;
    rows_at = a.rows();
    Checkpoint c{{{"what", "test"}}, st, p};
    return write_checkpoint(dir + "/checkpoint.bin", c, e);
  };
  const RunResult r1 = run(*model, s1, a, &hooks);
  EXPECT_EQ(saved, 4);   // 0.7, 1.4, 2.1, 2.8 s
  EXPECT_EQ(a.csv(), whole.csv());
  Checkpoint c;
  ASSERT_TRUE(read_checkpoint(dir + "/checkpoint.bin", &c, &err)) << err;
  EXPECT_EQ(c.header["what"], "test");
  EXPECT_EQ(c.state.step, 2100);
  io::Recorder b = make_recorder(*model);
  RunHooks resume;
  resume.resume = &c.progress;
  const RunResult r2 = run(*model, c.state, b, &resume);
  ASSERT_EQ(r2.outcome.kind, Outcome::Kind::Completed);
  ASSERT_EQ(rows_at + b.rows(), whole.rows());
  for (size_t i = 0; i < b.rows(); ++i)
    for (size_t k = 0; k < 3; ++k) ASSERT_EQ(b.value(i, k), whole.value(rows_at + i, k)) << "row " << i;
  ASSERT_EQ(r2.metrics.size(), r0.metrics.size());
  for (size_t i = 0; i < r0.metrics.size(); ++i) {
    EXPECT_EQ(r2.metrics[i].value, r0.metrics[i].value) << r0.metrics[i].name;   // accumulators restored
    EXPECT_EQ(r2.metrics[i].samples, r0.metrics[i].samples);
    EXPECT_EQ(r1.metrics[i].value, r0.metrics[i].value);
  }
  // A checkpoint cut short is refused with its name.
  std::string text;
  ASSERT_TRUE(io::read_file(dir + "/checkpoint.bin", &text, &err));
  ASSERT_TRUE(io::write_file_atomic(dir + "/checkpoint.bin", text.substr(0, text.size() - 8), &err));
  EXPECT_FALSE(read_checkpoint(dir + "/checkpoint.bin", &c, &err));
  EXPECT_NE(err.find("cut short"), std::string::npos) << err;
  fs::remove_all(dir);
}

// A sink whose writes fail after the first chunk, as on a full disk.
class FullDisk final : public io::RowSink {
 public:
  bool write_rows(std::span<const double>, std::span<const double>, std::string* error) override {
    if (++writes_ > 1) {
      *error = "cannot write 'x/signals.csv': No space left on device";
      return false;
    }
    return true;
  }
  bool flush(std::string*) override { return true; }
  bool close(std::string*) override { return true; }
  std::string file_name() const override { return "signals.csv"; }

 private:
  int writes_ = 0;
};

TEST(Stream, AFailingWriteStopsTheRunWithTheError) {
  auto model = compile_scene();
  ASSERT_TRUE(model);
  State s = make_state(*model);
  io::Recorder rec = make_recorder(*model);
  rec.stream_to(std::make_unique<FullDisk>(), 100);
  RunResult r = run(*model, s, rec);
  ASSERT_EQ(r.outcome.kind, Outcome::Kind::Error);
  EXPECT_NE(r.outcome.message.find("No space left"), std::string::npos) << r.outcome.message;
  EXPECT_NEAR(r.outcome.t, 0.995, 1e-12);   // the 200th row: the second chunk
  EXPECT_FALSE(rec.finish());
}

TEST(Stream, AFullDiskIsAnErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  auto model = compile_scene();
  ASSERT_TRUE(model);
  State s = make_state(*model);
  io::Recorder rec = make_recorder(*model);
  std::string err;
  auto sink = io::open_csv_sink("/dev/full", rec.columns(), &err);
  if (!sink) {   // the header's flush may already fail
    EXPECT_NE(err.find("No space left"), std::string::npos) << err;
    return;
  }
  rec.stream_to(std::move(sink), 100);
  RunResult r = run(*model, s, rec);
  ASSERT_EQ(r.outcome.kind, Outcome::Kind::Error);
  EXPECT_NE(r.outcome.message.find("'/dev/full': No space left on device"), std::string::npos) << r.outcome.message;
}

}  // namespace
}  // namespace sp::run
