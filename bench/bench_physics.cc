// Physics speed: steps per second of the standing 22-DOF humanoid and of two humanoids
// joined by 11 couplings, the paper's contact model (8 foot corners each), 0.5 ms step,
// one thread. Each figure is a median of repeated runs in this process, printed with its
// real-time factor and its ratio to the baseline measured here: Bullet's world
// (btMultiBodyDynamicsWorld::stepSimulation) stepping the same humanoid with no sensors,
// contact, couplings or PD. The scenes are compiled by the run compiler, so the world
// publishes what each scene's experiment reads (its records, fall rules and metrics, as in
// a run: docs/physics.md, "Speed"), and step as the run loop's stages 1 and 5 do
// (publish_sensors, then step; Stepping::Auto: each multibody stepped directly) and, for
// comparison, through stepSimulation; the second baseline line is Bullet alone stepped
// directly.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/timing.h"
#include "dsl/load.h"
#include "engine/run/compile.h"
#include "engine/world/bullet.h"
#include "engine/world/direct_step.h"
#include "engine/world/multibody_factory.h"
#include "engine/world/world_model.h"

namespace {

using namespace sp;

const char* kPair = R"(
import "scenes/bodies/humanoid22.sps"
ground { model = spring_damper; kp_z = 30000 N/m; kd_z = 1000 N*s/m; kd_x = 2500 N*s/m; kd_y = 2500 N*s/m }
body robot = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.835] m }
body user = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.835] m }
controller robot_pd = pd { body = robot; joints = all; kp = 3000 N*m/rad; kd = 100 N*m*s/rad }
controller user_pd = pd { body = user; joints = all; kp = 2000 N*m/rad; kd = 100 N*m*s/rad }
coupling cuff_pelvis { a = robot.pelvis @ [0, 0, 0] m; b = user.pelvis @ [0, 0, 0] m; kp = 150 N/m; kd = 5 N*s/m }
for s in [l, r] {
  coupling cuff_{s}_thigh { a = robot.{s}_hip_pitch @ [0, 0, -0.19] m; b = user.{s}_hip_pitch @ [0, 0, -0.19] m; kp = 150 N/m; kd = 5 N*s/m }
  coupling cuff_{s}_shank { a = robot.{s}_knee @ [0, 0, -0.19] m; b = user.{s}_knee @ [0, 0, -0.19] m; kp = 150 N/m; kd = 5 N*s/m }
  coupling cuff_{s}_foot { a = robot.{s}_foot @ [0.07, 0, 0] m; b = user.{s}_foot @ [0.07, 0, 0] m; kp = 3000 N/m; kd = 100 N*s/m }
  coupling cuff_{s}_upper_arm { a = robot.{s}_shoulder_yaw @ [0, 0, -0.14] m; b = user.{s}_shoulder_yaw @ [0, 0, -0.14] m; kp = 150 N/m; kd = 5 N*s/m }
  coupling cuff_{s}_forearm { a = robot.{s}_elbow @ [0, 0, -0.16] m; b = user.{s}_elbow @ [0, 0, -0.16] m; kp = 150 N/m; kd = 5 N*s/m }
}
# What a coupled run reads (cf. scenes/imitation.sps, which reads the same of its one
# robot): fall rules on both bodies, each body's lateral CoP in its heading frame (a CoP
# phase observer), the base's forward speed; recorded every 10 ms: base positions and
# heights, CoPs, joint angles (the user's are what a style-phase estimator observes), total
# torques and the 11 coupling forces. Not read: link poses and velocities, contact points,
# the support polygon.
experiment e {
  duration = 10 s; step = 0.5 ms; record_every = 10 ms
  record = [robot.base.pos, robot.base.height, user.base.pos, user.base.height, robot.cop, user.cop,
            robot.joints.angle, user.joints.angle, robot.torque_total, user.torque_total,
            cuff_pelvis.force, cuff_l_thigh.force, cuff_r_thigh.force, cuff_l_shank.force, cuff_r_shank.force,
            cuff_l_foot.force, cuff_r_foot.force, cuff_l_upper_arm.force, cuff_r_upper_arm.force,
            cuff_l_forearm.force, cuff_r_forearm.force]
  fall when robot.base.height < 0.5 m
  fall when user.base.height < 0.5 m
  metric robot_cop = mean(robot.cop_heading[1])
  metric user_cop = mean(user.cop_heading[1])
  metric speed = mean(robot.base.linvel[0])
}
)";

using bench::Rate;
using bench::Runs;
using bench::thread_cpu_seconds;

// A scene compiled as a run compiles it: the world publishes only what the experiment reads.
struct Compiled {
  explicit Compiled(const spec::Scene& s) : scene(s), result(run::compile_model(s)) {
    if (!result.model) {
      std::fprintf(stderr, "bench_physics: %s\n", result.errors.empty() ? "compile failed" : result.errors[0].message.c_str());
      std::exit(1);
    }
  }
  const world::WorldModel& world() const { return *result.model->world; }
  const spec::Scene& scene;
  run::CompileResult result;
};

// One run of `steps` run-loop steps (sensors, then step).
Rate world_run(const Compiled& c, long steps, world::Stepping stepping) {
  const std::vector<engine::SignalSlot>& inputs = c.result.model->inputs;
  world::WorldSim sim(c.world(), stepping);
  if (stepping == world::Stepping::Auto && !sim.steps_directly()) {
    std::fprintf(stderr, "bench_physics: expected direct stepping\n");
    std::exit(1);
  }
  std::vector<double> state(sim.state_size()), sig(c.result.model->signals.total_size());
  sim.initial_state(state);
  sim.load_state(state);
  const double dt = c.scene.experiment.step;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  for (long k = 0; k < steps; ++k) {
    sim.publish_sensors(k * dt, sig);
    const engine::StepStatus s = sim.step(k * dt, dt, sig, inputs);
    if (!s.ok) {
      std::fprintf(stderr, "bench_physics: %s\n", s.message.c_str());
      std::exit(1);
    }
  }
  return {steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          steps / (thread_cpu_seconds() - c0)};
}

// Baseline: Bullet alone stepping the same humanoid (no forces of ours, no sensors), through
// the world's stepSimulation or (direct) with the world's per-multibody calls only.
Rate bullet_run(const Compiled& c, long steps, bool direct) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld w(&dispatcher, &broadphase, &solver, &config);
  w.setGravity(btVector3(0, 0, 0));
  auto mb = world::make_multibody(c.world().bodies[0], false);
  w.addMultiBody(mb.get());
  world::DirectStepper stepper;
  const double dt = c.scene.experiment.step;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  for (long k = 0; k < steps; ++k) {
    if (direct)
      stepper.step(w, *mb, dt);
    else
      w.stepSimulation(dt, 0, dt);
  }
  const Rate r{steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               steps / (thread_cpu_seconds() - c0)};
  w.removeMultiBody(mb.get());
  return r;
}

// SP_BENCH_PUBLISH=all records every body and coupling signal as well, so the world
// publishes everything it declares (the cost of the signals no experiment reads).
spec::Scene load(const dsl::LoadResult& r, const char* what) {
  if (!r.ok()) {
    std::fprintf(stderr, "bench_physics: cannot load %s:\n%s", what, r.rendered().c_str());
    std::exit(1);
  }
  spec::Scene s = *r.scene;
  if (std::getenv("SP_BENCH_PUBLISH") && std::string(std::getenv("SP_BENCH_PUBLISH")) == "all") {
    for (const spec::Body& b : r.scene->bodies) s.experiment.record.push_back(b.name + ".*");
    for (const spec::Coupling& c : r.scene->couplings) s.experiment.record.push_back(c.name + ".*");
  }
  return s;
}

}  // namespace

int main() {
  const std::string root = SP_SOURCE_DIR;
  const spec::Scene one = load(dsl::load_scene(root + "/examples/humanoid_standing.sps"), "humanoid_standing.sps");
  const spec::Scene pair = load(dsl::load_scene_text(kPair, root + "/bench_pair.sps"), "the coupled pair");
  // SP_BENCH_STEPS / SP_BENCH_REPS shorten the runs (for profiling under valgrind).
  const long steps = std::getenv("SP_BENCH_STEPS") ? std::atol(std::getenv("SP_BENCH_STEPS")) : 20000;   // 10 s simulated
  const int reps = std::getenv("SP_BENCH_REPS") ? std::atoi(std::getenv("SP_BENCH_REPS")) : 5;
  const double real_time = 1.0 / one.experiment.step;
  // The runs of the cases alternate (run r of every case, then run r + 1), so a change in
  // the machine's load falls on all of them alike.
  const Compiled c1(one), c2(pair);
  Runs base, base_direct, r1_world, r1, r2_world, r2;
  // SP_BENCH_ONLY=pair (or one) runs that direct-stepping case alone (for profiling).
  const std::string only = std::getenv("SP_BENCH_ONLY") ? std::getenv("SP_BENCH_ONLY") : "";
  if (!only.empty()) {
    const Rate x = world_run(only == "pair" ? c2 : c1, steps, world::Stepping::Auto);
    std::printf("bench_physics: %s only: %.0f steps/s (CPU)\n", only.c_str(), x.cpu);
    return 0;
  }
  for (int r = 0; r < reps; ++r) {
    base.add(bullet_run(c1, steps, false));
    base_direct.add(bullet_run(c1, steps, true));
    r1_world.add(world_run(c1, steps, world::Stepping::World));
    r1.add(world_run(c1, steps, world::Stepping::Auto));
    r2_world.add(world_run(c2, steps, world::Stepping::World));
    r2.add(world_run(c2, steps, world::Stepping::Auto));
  }
  const Rate b = base.rate();
  std::printf("bench_physics: dt = %.2f ms, %ld steps x %d runs (alternating), median; steps/s by wall clock | "
              "by thread CPU time [min-max of the CPU-time runs]\n",
              one.experiment.step * 1e3, steps, reps);
  auto row = [&](const char* what, const Runs& runs, const char* goal) {
    const Rate r = runs.rate();
    std::printf("  %-58s %8.0f | %8.0f steps/s [%6.0f-%6.0f]  %5.1fx | %5.1fx real time  %.2f of baseline (CPU)%s\n", what,
                r.wall, r.cpu, runs.cpu_min(), runs.cpu_max(), r.wall / real_time, r.cpu / real_time, r.cpu / b.cpu, goal);
  };
  auto published = [](const Compiled& c) {
    int dropped = 0;
    for (const engine::SignalSlot& u : c.world().unpublished) dropped += u.size;
    const int total = c.result.model->signals.total_size();
    return std::to_string(total - dropped) + " of " + std::to_string(total);
  };
  const bool all = std::getenv("SP_BENCH_PUBLISH") && std::string(std::getenv("SP_BENCH_PUBLISH")) == "all";
  std::printf("  signal values published (%s): 1 humanoid %s, pair %s\n",
              all ? "SP_BENCH_PUBLISH=all: every signal" : "what the experiment reads", published(c1).c_str(),
              published(c2).c_str());
  row("baseline: Bullet alone, 1 humanoid, no forces", base, "");
  row("Bullet alone, 1 humanoid, no forces, direct stepping", base_direct, "");
  row("1 humanoid, paper contact, PD, sensors, via stepSimulation", r1_world, "");
  row("1 humanoid, paper contact, PD, sensors", r1, "; goal 40x");
  row("2 humanoids + 11 couplings, via stepSimulation", r2_world, "");
  row("2 humanoids + 11 couplings", r2, "; goal 20x");
  return 0;
}
