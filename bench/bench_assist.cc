// The whole user-exoskeleton closed loop of Sec. 4.4 (a Fig. 17 point of scenes/assist_fig17.sps,
// normal 4.2 rad/s, dt_pred = 100 ms, its recorder; and scenes/assist_fig12a.sps, whose recorder
// also keeps every link of both bodies for the report's 3D replay): two 22-DOF
// bodies on the paper's ground, 11 cuffs, the style-phase EM estimator with prediction, the
// CoP phase observers, the oscillator network (pg, the user's phase, style adaptation), the
// pattern generator, the sinusoidal starters and both PD servos, at 0.5 ms, one thread —
// through the real run loop (engine/run/run_loop.h) with the scene's recorder. Baseline in the
// same process: Bullet's own world (btMultiBodyDynamicsWorld::stepSimulation) stepping the same
// two humanoids with no forces of ours. Prints steps/s, the real-time factor (goal >= 20x) and
// the ratio to the baseline. The runs of the two cases alternate; medians by thread CPU time.
//   build/bench/bench_assist            (SP_BENCH_SECONDS=10 simulated seconds per run, 3 runs)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/timing.h"
#include "cli/scene_loading.h"
#include "engine/run/compile.h"
#include "engine/run/run_loop.h"
#include "engine/run/state.h"
#include "engine/world/bullet.h"
#include "engine/world/multibody_factory.h"
#include "engine/world/world_model.h"

namespace {

using namespace sp;

using bench::thread_cpu_seconds;
using bench::Runs;

// Steps per CPU second of the closed loop: one run of the scene's experiment (its duration
// set by the caller) from a fresh state, recorded as a run records it.
double closed_loop(const run::Model& model, long* steps) {
  run::State state = run::make_state(model);
  io::Recorder rec = run::make_recorder(model);
  const double c0 = thread_cpu_seconds();
  const run::RunResult r = run::run(model, state, rec);
  const double cpu = thread_cpu_seconds() - c0;
  if (r.outcome.kind != run::Outcome::Kind::Completed) {
    std::fprintf(stderr, "bench_assist: the run did not complete: %s\n", r.outcome.describe().c_str());
    std::exit(1);
  }
  *steps = std::lround(model.scene.experiment.duration / model.scene.experiment.step);
  return *steps / cpu;
}

// Bullet alone: the scene's two bodies in Bullet's world, no gravity, forces or sensors.
double bullet_alone(const run::Model& model, long steps, double dt) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld w(&dispatcher, &broadphase, &solver, &config);
  w.setGravity(btVector3(0, 0, 0));
  std::vector<std::unique_ptr<btMultiBody>> bodies;
  for (const auto& b : model.world->bodies) {
    bodies.push_back(world::make_multibody(b, false));
    w.addMultiBody(bodies.back().get());
  }
  const double c0 = thread_cpu_seconds();
  for (long k = 0; k < steps; ++k) w.stepSimulation(dt, 0, dt);
  const double rate = steps / (thread_cpu_seconds() - c0);
  for (auto& b : bodies) w.removeMultiBody(b.get());
  return rate;
}

}  // namespace

int main() {
  const std::string root = SP_SOURCE_DIR;
  const std::string seconds = std::getenv("SP_BENCH_SECONDS") ? std::getenv("SP_BENCH_SECONDS") : "10";
  const int reps = std::getenv("SP_BENCH_REPS") ? std::atoi(std::getenv("SP_BENCH_REPS")) : 3;
  struct Case {
    const char* scene;
    std::vector<std::string> sets;
    const char* what;
  };
  const std::vector<Case> cases = {
      {"assist_fig17.sps", {"dt_pred=100ms"}, "closed loop, a Fig. 17 point: 2 bodies, 11 cuffs, EM, network, 2 PD"},
      {"assist_fig12a.sps", {}, "the same, Fig. 12a's recorder (every link of both bodies)"}};
  std::printf("bench_assist: %s s simulated per run x %d runs, median steps/s by thread CPU time\n", seconds.c_str(), reps);
  bool first = true;
  for (const Case& k : cases) {
    std::vector<std::string> sets = k.sets;
    sets.push_back("experiment.duration=" + seconds + "s");
    cli::CompiledScene c = cli::load_and_compile(root + "/scenes/" + k.scene, sets);
    if (!c.model) return 1;
    const run::Model& model = *c.model;
    const double dt = model.scene.experiment.step;
    std::vector<double> loop, base;
    long steps = 0;
    for (int r = 0; r < reps; ++r) {
      loop.push_back(closed_loop(model, &steps));
      base.push_back(bullet_alone(model, steps, dt));
    }
    const double l = Runs::median(loop), b = Runs::median(base), real_time = 1.0 / dt;
    if (first)
      std::printf("  %-72s %8.0f steps/s  %6.1fx real time\n", "baseline: Bullet alone, the same 2 humanoids, no forces", b, b / real_time);
    first = false;
    std::printf("  %-72s %8.0f steps/s  %6.1fx real time  %.2f of baseline; goal 20x\n", k.what, l, l / real_time, l / b);
  }
  return 0;
}
