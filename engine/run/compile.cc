// Spec -> Model. Order: the world declares the body signals, the network the oscillator
// outputs, nodes their outputs; then every requested input is resolved against the full
// signal table, so references may point forward in the scene text.
#include "engine/run/compile.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "dsl/spec/suggest.h"
#include "engine/run/build_context.h"
#include "engine/run/scalar_expr.h"

namespace sp::run {
namespace {

using spec::Node;

// Orders nodes of one stage so that a node reading another node's output runs after it
// (stable: scene order where there is no dependency; cycles keep scene order).
void order_by_dependencies(std::vector<GraphNode>& nodes, const std::vector<std::set<std::string>>& reads) {
  const size_t n = nodes.size();
  std::vector<int> placed(n, 0);
  std::vector<size_t> order;
  for (size_t round = 0; round < n && order.size() < n; ++round) {
    bool progress = false;
    for (size_t i = 0; i < n; ++i) {
      if (placed[i]) continue;
      bool ready = true;
      for (size_t j = 0; j < n && ready; ++j)
        if (j != i && !placed[j] && reads[i].count(nodes[j].name)) ready = false;
      if (ready) {
        placed[i] = 1;
        order.push_back(i);
        progress = true;
      }
    }
    if (!progress) break;
  }
  for (size_t i = 0; i < n; ++i)
    if (!placed[i]) order.push_back(i);
  std::vector<GraphNode> sorted;
  for (size_t i : order) sorted.push_back(std::move(nodes[i]));
  nodes = std::move(sorted);
}

// Expands a record entry to one column per element: "a.b" of size 3 -> a.b[0..2];
// "entity.*" -> every signal of that entity.
void add_record_columns(const std::string& name, const spec::Span& span, const engine::SignalTable& table,
                        std::vector<RecordColumn>& out, std::vector<SceneError>& errors) {
  auto add_slot = [&](const std::string& n, const engine::SignalSlot& s) {
    if (s.size == 1) {
      out.push_back({n, s});
      return;
    }
    for (int i = 0; i < s.size; ++i)
      out.push_back({n + "[" + std::to_string(i) + "]", engine::SignalSlot{s.offset + i, 1, s.phase}});
  };
  if (name.size() > 2 && name.compare(name.size() - 2, 2, ".*") == 0) {
    const std::string prefix = name.substr(0, name.size() - 1);
    bool any = false;
    for (const auto& [n, s] : table.entries())
      if (n.rfind(prefix, 0) == 0) {
        add_slot(n, s);
        any = true;
      }
    if (!any) errors.push_back({span, "no signal matches '" + name + "'", {}});
    return;
  }
  auto s = table.find(name);
  if (!s) {
    SceneError e{span, "cannot record unknown signal '" + name + "'", {}};
    e.notes = spec::did_you_mean(name, table.names());
    errors.push_back(std::move(e));
    return;
  }
  add_slot(name, *s);
}

}  // namespace

CompileResult compile_model(const spec::Scene& scene, const CompileOptions& options) {
  auto model = std::make_unique<Model>();
  model->scene = scene;
  const spec::Scene& sc = model->scene;
  RunBuildContext ctx(sc, model->signals);
  CompileResult result;

  const spec::Experiment& ex = sc.experiment;
  if (!(ex.step > 0) || !std::isfinite(ex.step)) ctx.error(ex.span, "experiment step must be positive");
  if (!(ex.duration >= 0) || !std::isfinite(ex.duration)) ctx.error(ex.span, "experiment duration must be >= 0");
  if (!ctx.errors().empty()) {
    result.errors = std::move(ctx.errors());
    return result;
  }
  model->step = ex.step;
  model->steps = std::lround(ex.duration / ex.step);
  model->record_stride = ex.record_every > 0 ? std::max(1L, std::lround(ex.record_every / ex.step)) : 1;

  // Stage 1 and 5: the physics world (bodies, ground, couplings, sensors, actuators).
  std::unique_ptr<world::WorldModel> world = world::compile_world(sc, ctx);

  // Stage 3: the oscillator network.
  network::NetworkOptions nopt;
  if (options.style_dim) {
    nopt.style_dim = [&](const std::string& node) {
      std::string err;
      int d = options.style_dim(node, &err);
      if (d < 0) {
        const Node* n = sc.find_node(node);
        ctx.error(n ? n->span : spec::Span{}, err.empty() ? "cannot load pattern model '" + node + "'" : err);
      }
      return d;
    };
  }
  if (options.style_mean) nopt.style_mean = options.style_mean;
  model->network = network::compile_network(sc, ctx, nopt);

  // Stages 2 and 4: estimators and controllers from the node registry.
  const engine::NodeRegistry& reg = options.registry ? *options.registry : engine::node_registry();
  std::vector<std::set<std::string>> est_reads, ctl_reads;
  for (const Node& n : sc.nodes) {
    if (n.category == Node::Category::Model || world::handles_node_kind(n.kind)) continue;
    const engine::NodeFactory* f = reg.find(n.kind);
    if (!f) {
      ctx.error(n.span, "no implementation of node kind '" + n.kind + "' is registered");
      continue;
    }
    size_t mark = ctx.mark();
    std::unique_ptr<engine::Node> built = (*f)(n, ctx);
    if (!built) continue;   // the factory reported why
    GraphNode g{n.name, n.kind, n.span, nullptr, 0, built->state_size()};
    const bool estimator = built->stage() == engine::Stage::Estimator;
    g.node = std::move(built);
    (estimator ? est_reads : ctl_reads).push_back(ctx.entities_read_since(mark));
    (estimator ? model->estimators : model->controllers).push_back(std::move(g));
  }

  // Experiment: stop rules and metrics are expressions of signals.
  for (const auto& s : ex.fall) model->stops.push_back({s.label, compile_scalar(s.condition, ctx), s.span});
  for (const auto& m : ex.metrics) {
    static const std::set<std::string> reducers{"mean", "rms", "max", "min", "final", "integral", "mean_abs"};
    if (!reducers.count(m.reducer)) ctx.error(m.span, "unknown metric reducer '" + m.reducer + "'");
    model->metrics.push_back({m.name, m.reducer, compile_scalar(m.expr, ctx), m.from, m.to, m.span});
  }

  model->inputs = ctx.resolve_inputs();
  for (const auto& r : ex.record) add_record_columns(r, ex.span, model->signals, model->record, ctx.errors());

  if (!ctx.errors().empty() || !world || !model->network) {
    result.errors = std::move(ctx.errors());
    if (result.errors.empty()) result.errors.push_back({sc.experiment.span, "the scene could not be compiled", {}});
    return result;
  }
  // The world publishes only what some input (of a node, the network, an actuator, a metric
  // or stop expression) or a recorded column reads.
  std::vector<char> read(model->signals.total_size(), 0);
  for (const engine::SignalSlot& s : model->inputs) std::fill_n(read.begin() + s.offset, s.size, 1);
  for (const RecordColumn& r : model->record) read[r.slot.offset] = 1;
  world::publish_only_read(*world, read);
  model->world = std::move(world);
  order_by_dependencies(model->estimators, est_reads);
  order_by_dependencies(model->controllers, ctl_reads);
  int offset = 0;
  for (auto* stage : {&model->estimators, &model->controllers})
    for (auto& g : *stage) {
      g.state_offset = offset;
      offset += g.state_size;
    }
  model->node_state_size = offset;
  result.model = std::move(model);
  return result;
}

}  // namespace sp::run
