#include "cli/scene_loading.h"

#include <cstdio>

#include "controllers/pattern/model_file.h"
#include "controllers/register.h"
#include "dsl/load.h"
#include "engine/plugin/plugin_loader.h"
#include "engine/run/compile.h"

namespace sp::cli {
namespace {

void ensure_nodes_registered() {
  static bool done = [] {
    controllers::register_builtin_nodes(engine::node_registry());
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

LoadedScene load_scene_only(const std::string& file, const std::vector<std::string>& sets) {
  LoadedScene out;
  bool ok = true;
  dsl::LoadOptions lo;
  lo.overrides = parse_sets(sets, &ok);
  if (!ok) {
    out.exit_code = 2;
    return out;
  }
  dsl::LoadResult r = dsl::load_scene(file, lo);
  std::string text = r.rendered();
  if (!text.empty()) std::fputs(text.c_str(), stderr);
  if (!r.ok() || !r.scene) {
    out.exit_code = 1;
    return out;
  }
  out.scene = std::move(r.scene);
  return out;
}

CompiledScene load_and_compile(const std::string& file, const std::vector<std::string>& sets, std::string* errors) {
  CompiledScene out;
  LoadedScene l = load_scene_only(file, sets);
  if (!l.scene) {
    out.exit_code = l.exit_code;
    if (errors) *errors += "the scene does not load with these values (see the log)";
    return out;
  }
  const spec::Scene& scene = *l.scene;
  run::CompileResult c = run::compile_model(scene, compile_options(scene));
  for (const auto& e : c.errors) {
    const std::string text = dsl::render_error(e.span, e.message, e.notes);
    std::fputs(text.c_str(), stderr);
    if (errors) *errors += text;
  }
  if (!c.model) {
    out.exit_code = 1;
    return out;
  }
  out.model = std::move(c.model);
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
