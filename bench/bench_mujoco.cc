// The standing 22-DOF humanoid (examples/humanoid_standing.sps: paper PD gains Kp 2000,
// Kd 100, 0.5 ms) in our world and in MuJoCo (Debian libmujoco-dev) in this process, one
// thread: steps per second of each and the ratio. Ours: the run loop's world stages
// (publish_sensors, then step) with the paper's spring-damper contact at 8 sole corners,
// publishing what the scene's experiment reads. MuJoCo: the same body exported by
// `stylephase export --mjcf` (dsl/export), its own soft contact (foot boxes on a plane),
// semi-implicit Euler at 0.5 ms; the PD's P term in MuJoCo's control callback and its D term
// as MuJoCo joint damping (which its Euler integrator treats implicitly: an explicit
// Kd = 100 N m s/rad on the light arm links is unstable at 0.5 ms, while our PD is
// stabilised, docs/physics.md). Both must still stand at the end (base height printed).
// Median of alternating runs; SP_BENCH_STEPS / SP_BENCH_REPS shorten them.
#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/timing.h"
#include "dsl/export/export.h"
#include "dsl/load.h"
#include "engine/run/compile.h"
#include "engine/world/world_model.h"

namespace {

using namespace sp;
using bench::Rate;
using bench::Runs;
using bench::thread_cpu_seconds;

[[noreturn]] void die(const std::string& m) {
  std::fprintf(stderr, "bench_mujoco: %s\n", m.c_str());
  std::exit(1);
}

Rate rate(long steps, std::chrono::steady_clock::time_point t0, double c0) {
  return {steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          steps / (thread_cpu_seconds() - c0)};
}

Rate ours(const run::CompileResult& c, double dt, long steps, double* height) {
  const world::WorldModel& w = *c.model->world;
  world::WorldSim sim(w);
  std::vector<double> state(sim.state_size()), sig(c.model->signals.total_size());
  sim.initial_state(state);
  sim.load_state(state);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  for (long k = 0; k < steps; ++k) {
    sim.publish_sensors(k * dt, sig);
    const engine::StepStatus s = sim.step(k * dt, dt, sig, c.model->inputs);
    if (!s.ok) die(s.message);
  }
  const Rate r = rate(steps, t0, c0);
  sim.save_state(state);
  *height = state[w.bodies[0].state_offset + 2];   // base COM height
  return r;
}

// The P term of the PD (the D term is joint damping), on every hinge, holding the zero pose.
double g_kp = 0;
void pd_callback(const mjModel* m, mjData* d) {
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE) d->qfrc_applied[m->jnt_dofadr[j]] = -g_kp * d->qpos[m->jnt_qposadr[j]];
}

Rate mujoco(mjModel* m, long steps, double* height) {
  mjData* d = mj_makeData(m);
  mjcb_control = pd_callback;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  for (long k = 0; k < steps; ++k) mj_step(m, d);
  const Rate r = rate(steps, t0, c0);
  mjcb_control = nullptr;
  *height = d->xipos[3 * 1 + 2];   // base (body 1) COM height
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i])) die("MuJoCo diverged");
  mj_deleteData(d);
  return r;
}

}  // namespace

int main() {
  const std::string root = SP_SOURCE_DIR;
  dsl::LoadResult r = dsl::load_scene(root + "/examples/humanoid_standing.sps");
  if (!r.ok()) die("cannot load humanoid_standing.sps:\n" + r.rendered());
  const spec::Scene& scene = *r.scene;
  const run::CompileResult c = run::compile_model(scene);
  if (!c.model) die(c.errors.empty() ? "compile failed" : c.errors[0].message);
  const world::PdGroup& pd = c.model->world->pd.at(0);
  g_kp = pd.kp;

  std::string err;
  auto xml = dsl::scene_to_mjcf(scene, "examples/humanoid_standing.sps", &err);
  if (!xml) die(err);
  char buf[1000] = "";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, "humanoid.xml", static_cast<int>(xml->size())) != 0) die("MuJoCo VFS");
  std::copy(xml->begin(), xml->end(), static_cast<char*>(vfs.filedata[vfs.nfile - 1]));
  mjModel* m = mj_loadXML("humanoid.xml", &vfs, buf, sizeof buf);
  mj_deleteVFS(&vfs);
  if (!m) die(std::string("MuJoCo cannot load the export: ") + buf);
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE) m->dof_damping[m->jnt_dofadr[j]] = pd.kd;

  const double dt = scene.experiment.step;
  const long steps = std::getenv("SP_BENCH_STEPS") ? std::atol(std::getenv("SP_BENCH_STEPS")) : 20000;
  const int reps = std::getenv("SP_BENCH_REPS") ? std::atoi(std::getenv("SP_BENCH_REPS")) : 5;
  Runs a, b;
  double h_ours = 0, h_mj = 0;
  for (int k = 0; k < reps; ++k) {
    a.add(ours(c, dt, steps, &h_ours));
    b.add(mujoco(m, steps, &h_mj));
  }
  const Rate x = a.rate(), y = b.rate();
  std::printf("bench_mujoco: 22-DOF humanoid standing, dt = %.2f ms, %ld steps (%.0f s) x %d runs (alternating), "
              "median; steps/s by wall clock | by thread CPU time [min-max]\n",
              dt * 1e3, steps, steps * dt, reps);
  std::printf("  %-62s %8.0f | %8.0f [%6.0f-%6.0f]  base COM at %.4f m\n",
              "stylephase world: paper contact (8 points), stabilised PD, sensors", x.wall, x.cpu, a.cpu_min(),
              a.cpu_max(), h_ours);
  std::printf("  %-62s %8.0f | %8.0f [%6.0f-%6.0f]  base COM at %.4f m\n",
              ("MuJoCo " + std::string(mj_versionString()) + ": own contact, PD (P callback, D damping)").c_str(),
              y.wall, y.cpu, b.cpu_min(), b.cpu_max(), h_mj);
  std::printf("  ratio stylephase / MuJoCo: %.2f (CPU time), %.2f (wall clock); goal >= 1\n", x.cpu / y.cpu,
              x.wall / y.wall);
  mj_deleteModel(m);
  return 0;
}
