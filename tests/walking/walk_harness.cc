#include "tests/walking/walk_harness.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "controllers/register.h"
#include "dsl/load.h"
#include "tests/walking/cop_phase_stand_in.h"

namespace sp::walking::testing {

std::string WalkSummary::describe() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, " at %.3f s", outcome.t_end);
  if (outcome.fell) return "fell" + std::string(buf);
  if (outcome.diverged) return "diverged" + std::string(buf) + ": " + outcome.message;
  return "completed";
}

WalkSummary run_walk(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& sets,
                     double duration, const std::vector<std::string>& record, MiniRecord* recorded) {
  static std::once_flag registered;
  std::call_once(registered, [] {
    controllers::register_builtin_nodes(engine::node_registry());
    add_cop_phase_stand_in(engine::node_registry());
  });
  WalkSummary out;
  dsl::LoadOptions lo;
  lo.overrides = sets;
  dsl::LoadResult l = dsl::load_scene(std::string(SP_SOURCE_DIR) + "/" + scene, lo);
  if (!l.ok()) {
    out.errors = l.rendered();
    return out;
  }
  std::vector<std::string> rec_names = {"robot.base.pos", "robot.base.height"};
  rec_names.insert(rec_names.end(), record.begin(), record.end());
  MiniRecord rec;
  out.outcome = mini_run(*l.scene, rec_names, 0.01, duration, "robot", 0.5, &rec);
  if (!out.outcome.compiled) {
    out.errors = out.outcome.errors;
    return out;
  }
  out.loaded = true;
  const int x = rec.column("robot.base.pos[0]"), y = rec.column("robot.base.pos[1]"),
            h = rec.column("robot.base.height");
  if (x >= 0 && y >= 0 && h >= 0 && rec.t.size() > 1) {
    const size_t last = rec.t.size() - 1;
    out.forward = rec.rows[last][x] - rec.rows[0][x];
    out.lateral = rec.rows[last][y] - rec.rows[0][y];
    out.min_height = rec.rows[0][h];
    size_t from = 0;
    for (size_t i = 0; i < rec.t.size(); ++i) {
      out.min_height = std::min(out.min_height, rec.rows[i][h]);
      if (rec.t[i] <= rec.t[last] - 30.0) from = i;
    }
    const double span = rec.t[last] - rec.t[from];
    if (span > 0) out.speed = (rec.rows[last][x] - rec.rows[from][x]) / span;
  }
  if (recorded) *recorded = std::move(rec);
  return out;
}

}  // namespace sp::walking::testing
