// libFuzzer target of the stages after the front end: a scene that checks is compiled (Bullet
// world, oscillator network, controller graph; the CLI's compile options) and run for at most
// 0.05 s of simulated time. Errors are fine; a crash, a sanitizer report, a compile failure
// without a message, or a failed run without one is a bug. Run it from scenes/ so that imports
// and model files of the seeds resolve:
//   cd scenes && ../build-fuzz/fuzz_compile -max_total_time=300 ../tests/fuzz/corpus
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/scene_loading.h"
#include "dsl/load.h"
#include "engine/run/compile.h"
#include "engine/run/run_loop.h"
#include "engine/run/state.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  sp::dsl::LoadOptions o;
  o.max_expansions = 20000;
  sp::dsl::LoadResult r = sp::dsl::load_scene_text(text, "fuzz.sps", o);
  if (!r.ok() || !r.scene) return 0;
  sp::spec::Scene& scene = *r.scene;
  scene.experiment.duration = std::min(scene.experiment.duration, 0.05);
  sp::run::CompileResult c = sp::run::compile_model(scene, sp::cli::compile_options(scene));
  if (!c.model) {
    if (c.errors.empty()) std::abort();
    for (const auto& e : c.errors)
      if (e.message.empty()) std::abort();
    return 0;
  }
  sp::run::State state = sp::run::make_state(*c.model);
  sp::io::Recorder rec = sp::run::make_recorder(*c.model);
  sp::run::RunResult res = sp::run::run(*c.model, state, rec);
  if (!res.outcome.complete() && res.outcome.message.empty()) std::abort();
  return 0;
}
