#include "tests/walking/mini_run.h"

#include <cmath>
#include <memory>

#include "controllers/pattern/model_file.h"
#include "engine/network/network.h"
#include "engine/world/world.h"
#include "engine/world/world_model.h"

namespace sp::walking::testing {
namespace {

class Ctx : public engine::BuildContext {
 public:
  explicit Ctx(const spec::Scene& s) : scene_(s) {}
  engine::SignalSlot output(const std::string& node, const std::string& output, int size, bool phase,
                            const spec::Span& span) override {
    engine::SignalSlot s = table.add(node + "." + output, size, phase, span);
    if (!s.valid()) error(span, "signal '" + node + "." + output + "' is declared twice");
    return s;
  }
  engine::InputId input(const std::string& signal, int size, const spec::Span&) override {
    pending.push_back({signal, size});
    return static_cast<engine::InputId>(pending.size() - 1);
  }
  void error(const spec::Span& span, const std::string& m) override {
    errors += span.file + ":" + std::to_string(span.line) + ":" + std::to_string(span.col) + ": " + m + "\n";
  }
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& p, const spec::Span&) const override { return p; }
  std::vector<engine::SignalSlot> resolve() {
    std::vector<engine::SignalSlot> out;
    for (const auto& [name, size] : pending) {
      auto s = table.find(name);
      if (!s) error({}, "unknown signal '" + name + "'");
      else if (size >= 0 && s->size != size) error({}, "signal '" + name + "' has the wrong size");
      out.push_back(s ? *s : engine::SignalSlot{});
    }
    return out;
  }
  engine::SignalTable table;
  std::vector<std::pair<std::string, int>> pending;
  std::string errors;

 private:
  const spec::Scene& scene_;
};

}  // namespace

int MiniRecord::column(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

MiniOutcome mini_run(const spec::Scene& scene, const std::vector<std::string>& record, double record_every,
                     double duration, const std::string& body, double fall_height, MiniRecord* rec) {
  MiniOutcome out;
  Ctx ctx(scene);
  auto world = world::compile_world(scene, ctx);
  network::NetworkOptions nopt;
  nopt.style_dim = [&](const std::string& node) {
    const spec::Node* n = scene.find_node(node);
    const spec::Value* f = n ? n->param("file") : nullptr;
    std::string err;
    auto m = f ? pattern::load_model_cached(f->str, &err) : nullptr;
    if (!m) ctx.error(n ? n->span : spec::Span{}, "cannot load pattern model '" + node + "': " + err);
    return m ? m->styles() : -1;
  };
  nopt.style_mean = [&](const std::string& node) {
    const spec::Node* n = scene.find_node(node);
    const spec::Value* f = n ? n->param("file") : nullptr;
    std::string err;
    auto m = f ? pattern::load_model_cached(f->str, &err) : nullptr;
    std::vector<double> v;
    if (m) {
      Eigen::VectorXd w = m->mean_style();
      v.assign(w.data(), w.data() + w.size());
    }
    return v;
  };
  auto net = network::compile_network(scene, ctx, nopt);
  struct G { std::unique_ptr<engine::Node> node; int off = 0; };
  std::vector<G> est, ctl;
  int state_size = 0;
  for (const spec::Node& n : scene.nodes) {
    if (n.category == spec::Node::Category::Model || world::handles_node_kind(n.kind)) continue;
    const engine::NodeFactory* f = engine::node_registry().find(n.kind);
    if (!f) {
      ctx.error(n.span, "no implementation of node kind '" + n.kind + "'");
      continue;
    }
    auto built = (*f)(n, ctx);
    if (!built) continue;
    G g{std::move(built), state_size};
    state_size += g.node->state_size();
    (g.node->stage() == engine::Stage::Estimator ? est : ctl).push_back(std::move(g));
  }
  std::vector<engine::SignalSlot> inputs = ctx.resolve();
  std::vector<engine::SignalSlot> cols;
  for (const auto& r : record) {
    auto s = ctx.table.find(r);
    if (!s) {
      ctx.error({}, "cannot record unknown signal '" + r + "'");
      continue;
    }
    for (int i = 0; i < s->size; ++i) {
      rec->names.push_back(s->size == 1 ? r : r + "[" + std::to_string(i) + "]");
      cols.push_back({s->offset + i, 1, s->phase});
    }
  }
  auto height = ctx.table.find(body + ".base.height");
  if (!height) ctx.error({}, "no signal " + body + ".base.height");
  if (!ctx.errors.empty() || !world || !net) {
    out.errors = ctx.errors;
    return out;
  }
  out.compiled = true;
  std::vector<double> sig(ctx.table.total_size(), 0.0), nodes(state_size, 0.0);
  world::WorldSim ws(*world);
  std::vector<double> wstate(ws.state_size());
  ws.initial_state(wstate);
  ws.load_state(wstate);
  network::NetworkSim ns(*net);
  std::vector<double> nstate(ns.state_size());
  ns.initial_state(nstate);
  ns.load_state(nstate);
  ns.publish(sig);
  for (auto* stage : {&est, &ctl})
    for (auto& g : *stage) g.node->init(std::span<double>(nodes).subspan(g.off, g.node->state_size()), sig);

  const double dt = scene.experiment.step;
  const long steps = std::lround((duration > 0 ? duration : scene.experiment.duration) / dt);
  const long stride = std::max(1L, std::lround(record_every / dt));
  engine::StepContext sc;
  sc.dt = dt;
  sc.signals = sig;
  sc.inputs = &inputs;
  for (long k = 0;; ++k) {
    const double t = k * dt;
    sc.t = t;
    out.t_end = t;
    ws.publish_sensors(t, sig);
    for (auto* stage : {&est, &ctl})
      for (auto& g : *stage) {
        sc.state = std::span<double>(nodes).subspan(g.off, g.node->state_size());
        engine::StepStatus s = g.node->step(sc);
        if (!s.ok) {
          out.diverged = true;
          out.message = s.message;
          return out;
        }
      }
    if (k % stride == 0) {
      rec->t.push_back(t);
      std::vector<double> row;
      for (const auto& c : cols) row.push_back(sig[c.offset]);
      rec->rows.push_back(std::move(row));
    }
    if (sig[height->offset] < fall_height) {
      out.fell = true;
      out.message = "fell";
      return out;
    }
    if (k >= steps) break;
    engine::StepStatus s = ns.advance(t, dt, sig, inputs);
    if (s.ok) s = ws.step(t, dt, sig, inputs);
    if (!s.ok) {
      out.diverged = true;
      out.message = s.message;
      return out;
    }
  }
  return out;
}

}  // namespace sp::walking::testing
