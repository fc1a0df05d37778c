#include "cli/scene_loading.h"

#include <algorithm>
#include <cstdio>

#include "controllers/common/node_params.h"
#include "controllers/pattern/model_file.h"
#include "controllers/register.h"
#include "dsl/load.h"
#include "engine/plugin/plugin_loader.h"
#include "engine/run/compile.h"

namespace sp::cli {
namespace {

// external_input (dsl/spec/schemas/external.cc): publishes its state block, which whoever
// steps the run may set between steps (the Python module's Simulation.set_input).
class ExternalInputNode : public engine::Node {
 public:
  ExternalInputNode(std::vector<double> initial, engine::SignalSlot value) : initial_(std::move(initial)), value_(value) {}
  // The estimator stage runs first: estimators and controllers alike see the value of this step.
  engine::Stage stage() const override { return engine::Stage::Estimator; }
  int state_size() const override { return value_.size; }
  void init(std::span<double> state, std::span<double> signals) const override {
    std::copy(initial_.begin(), initial_.end(), state.begin());
    std::copy(initial_.begin(), initial_.end(), signals.begin() + value_.offset);
  }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    std::span<double> out = ctx.out(value_);
    std::copy(ctx.state.begin(), ctx.state.end(), out.begin());
    return engine::StepStatus::fine();
  }

 private:
  std::vector<double> initial_;
  engine::SignalSlot value_;
};

std::unique_ptr<engine::Node> make_external_input(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  std::vector<double> initial = r.numbers("initial", {0.0});
  if (!r.ok()) return nullptr;
  if (initial.empty()) {
    r.error("initial", "'initial' must hold at least one number (its length is the value's size)");
    return nullptr;
  }
  engine::SignalSlot value = ctx.output(n.name, "value", int(initial.size()), false, n.span);
  if (!value.valid()) return nullptr;
  return std::make_unique<ExternalInputNode>(std::move(initial), value);
}

void ensure_nodes_registered() {
  static bool done = [] {
    controllers::register_builtin_nodes(engine::node_registry());
    engine::node_registry().add("external_input", make_external_input);
    return true;
  }();
  (void)done;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets, bool* ok) {
  std::vector<std::pair<std::string, std::string>> out;
  *ok = true;
  for (const auto& s : sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::fprintf(stderr, "stylephase: error: --set expects NAME=VALUE, got '%s'\n", s.c_str());
      *ok = false;
      continue;
    }
    out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return out;
}

run::CompileOptions compile_options(const spec::Scene& scene) {
  ensure_nodes_registered();
  run::CompileOptions co;
  co.style_dim = [&scene](const std::string& node, std::string* error) -> int {
    const spec::Node* n = scene.find_node(node);
    if (!n || n->kind != "pattern_model") {
      *error = "'" + node + "' is not a pattern_model";
      return -1;
    }
    const spec::Value* f = n->param("file");
    if (!f) {
      *error = "pattern_model '" + node + "' has no file";
      return -1;
    }
    auto m = pattern::load_model_cached(f->str, error);
    return m ? m->styles() : -1;
  };
  co.style_mean = [&scene](const std::string& node) -> std::vector<double> {
    const spec::Node* n = scene.find_node(node);
    const spec::Value* f = n ? n->param("file") : nullptr;
    std::string error;
    auto m = f ? pattern::load_model_cached(f->str, &error) : nullptr;
    if (!m) return {};
    Eigen::VectorXd w = m->mean_style();
    return std::vector<double>(w.data(), w.data() + w.size());
  };
  return co;
}

QuietCompile load_quietly(const std::string& file, const std::vector<std::string>& sets, bool compile,
                          int max_errors) {
  QuietCompile out;
  dsl::LoadOptions lo;
  lo.max_errors = max_errors;
  for (const auto& s : sets) {   // parse_sets, without printing
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      const std::string msg = "--set expects NAME=VALUE, got '" + s + "'";
      out.diagnostics.push_back({{}, msg, {}});
      out.text += "stylephase: error: " + msg + "\n";
      out.exit_code = 2;
      continue;
    }
    lo.overrides.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  if (out.exit_code) return out;
  dsl::LoadResult r = dsl::load_scene(file, lo);
  out.text = r.rendered();
  out.diagnostics = r.diagnostics.list();
  if (!r.ok() || !r.scene) {
    out.exit_code = 1;
    return out;
  }
  out.scene = std::move(r.scene);
  if (!compile) return out;
  const spec::Scene& scene = *out.scene;
  run::CompileResult c = run::compile_model(scene, compile_options(scene));
  for (const auto& e : c.errors) {
    out.text += dsl::render_error(e.span, e.message, e.notes);
    out.diagnostics.push_back({e.span, e.message, e.notes});
  }
  if (!c.model) {
    out.exit_code = 1;
    return out;
  }
  out.model = std::move(c.model);
  return out;
}

LoadedScene load_scene_only(const std::string& file, const std::vector<std::string>& sets) {
  LoadedScene out;
  QuietCompile q = load_quietly(file, sets, false);
  if (!q.text.empty()) std::fputs(q.text.c_str(), stderr);
  out.exit_code = q.exit_code;
  out.scene = std::move(q.scene);
  return out;
}

CompiledScene load_and_compile(const std::string& file, const std::vector<std::string>& sets, std::string* errors) {
  CompiledScene out;
  QuietCompile q = load_quietly(file, sets, true);
  if (!q.scene) {
    if (!q.text.empty()) std::fputs(q.text.c_str(), stderr);
    out.exit_code = q.exit_code;
    if (errors) *errors += "the scene does not load with these values (see the log)";
    return out;
  }
  if (!q.text.empty()) std::fputs(q.text.c_str(), stderr);
  if (errors) *errors += q.text;   // a scene that checks: only compile errors
  out.exit_code = q.exit_code;
  out.model = std::move(q.model);
  return out;
}

bool load_plugins(const std::vector<std::string>& paths) {
  for (const auto& p : paths) {
    const std::string err = plugin::load_plugin(p);
    if (!err.empty()) {
      std::fprintf(stderr, "stylephase: error: %s\n", err.c_str());
      return false;
    }
  }
  return true;
}

void print_run_failure(const run::Outcome& o) {
  const std::string msg = o.describe();
  if (o.span.valid())
    std::fputs(dsl::render_error(o.span, msg).c_str(), stderr);
  else
    std::fprintf(stderr, "stylephase run: error: %s\n", msg.c_str());
}

}  // namespace sp::cli
