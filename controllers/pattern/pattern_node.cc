#include "controllers/pattern/pattern_node.h"

#include <cmath>
#include <filesystem>

#include "controllers/pattern/channel_subset.h"
#include "controllers/pattern/model_file.h"

namespace sp::pattern {
namespace {

class PatternNode : public engine::Node {
 public:
  struct Slots {
    engine::InputId phase = -1, style = -1, rate = -1;
    double phase_offset = 0.0;   ///< [rad] model phase = input phase + offset
    engine::SignalSlot y, ydot;
  };
  PatternNode(std::shared_ptr<const LearnedModel> m, Slots s, std::string name)
      : model_(std::move(m)), s_(s), name_(std::move(name)) {}
  engine::Stage stage() const override { return engine::Stage::Controller; }

  engine::StepStatus step(const engine::StepContext& ctx) const override {
    const int D = model_->channels(), J = model_->styles();
    thread_local Eigen::MatrixXd F, dF;  // sized once per thread, then reused
    if (F.rows() != D || F.cols() != J) F.resize(D, J);
    const double phi = ctx.in1(s_.phase) + s_.phase_offset;
    auto w_in = ctx.in(s_.style);
    Eigen::Map<const Eigen::VectorXd> w(w_in.data(), J);
    Eigen::Map<Eigen::VectorXd> y(ctx.signals.data() + s_.y.offset, D);
    Eigen::Map<Eigen::VectorXd> ydot(ctx.signals.data() + s_.ydot.offset, D);
    const bool with_rate = s_.rate >= 0;
    model_->bases(phi, F, with_rate ? &dF : nullptr);
    y.noalias() = F * w;
    if (with_rate) ydot.noalias() = ctx.in1(s_.rate) * (dF * w);
    else ydot.setZero();
    if (!std::isfinite(phi) || !w.allFinite() || !y.allFinite() || !ydot.allFinite())
      return engine::StepStatus::fail("pattern '" + name_ + "': non-finite output at t = " +
                                      std::to_string(ctx.t) + " s (phase " + std::to_string(phi) + ")");
    return engine::StepStatus::fine();
  }

 private:
  std::shared_ptr<const LearnedModel> model_;
  Slots s_;
  std::string name_;
};

}  // namespace

std::shared_ptr<const LearnedModel> model_of_scene_node(const std::string& model_node,
                                                       const spec::Span& span,
                                                       engine::BuildContext& ctx) {
  const spec::Node* m = ctx.scene().find_node(model_node);
  if (!m || m->category != spec::Node::Category::Model) {
    ctx.error(span, "no pattern model named '" + model_node + "'");
    return nullptr;
  }
  const spec::Value* f = m->param("file");
  if (!f || f->str.empty()) {
    ctx.error(m->span, "model '" + model_node + "' names no file");
    return nullptr;
  }
  // The checker already resolves `file` against the scene file (dsl/check/nodes.cc); a spec
  // built otherwise may hold a path relative to its scene, which resolve_path completes.
  std::error_code ec;
  const std::string path = std::filesystem::exists(f->str, ec) ? f->str : ctx.resolve_path(f->str, f->span);
  std::string err;
  auto model = load_model_cached(path, &err);
  if (!model) {
    ctx.error(f->span, "model '" + model_node + "': " + err);
    return nullptr;
  }
  // `channels`: a view of some of the file's channels (controllers/pattern/channel_subset.h).
  if (const spec::Value* c = m->param("channels"); c && !c->str.empty()) {
    LearnedModel sub;
    if (!channel_subset(*model, c->str, &sub, &err)) {
      ctx.error(c->span, "model '" + model_node + "': " + err);
      return nullptr;
    }
    return std::make_shared<const LearnedModel>(std::move(sub));
  }
  return model;
}

std::shared_ptr<const LearnedModel> model_param(controllers::NodeParams& p, const std::string& key) {
  const std::string name = p.signal(key);
  if (name.empty()) return nullptr;
  auto model = model_of_scene_node(name, p.span(key), p.ctx());
  if (!model) p.failed();
  return model;
}

std::unique_ptr<engine::Node> make_pattern_node(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams p(n, ctx);
  const std::string model_name = p.signal("model"), phase = p.signal("phase"), style = p.signal("style");
  const std::string rate = p.string("rate");   // optional: no rate, no ydot
  if (!p.ok()) return nullptr;
  auto model = model_of_scene_node(model_name, p.value("model")->span, ctx);
  if (!model) return nullptr;
  const spec::Value* exact = n.param("exact");
  if (exact && exact->flag)
    model = std::make_shared<const LearnedModel>(model->with_evaluation(Evaluation::Exact));
  PatternNode::Slots s;
  if (const spec::Value* off = n.param("phase_offset")) {
    if (!off->expr.is_const()) {
      ctx.error(off->span, "pattern '" + n.name + "': phase_offset must be a constant");
      return nullptr;
    }
    s.phase_offset = off->expr.value;
  }
  s.phase = ctx.input(phase, 1, p.value("phase")->span);
  s.style = ctx.input(style, model->styles(), p.value("style")->span);
  if (!rate.empty()) s.rate = ctx.input(rate, 1, p.value("rate")->span);
  s.y = ctx.output(n.name, "y", model->channels(), false, n.span);
  s.ydot = ctx.output(n.name, "ydot", model->channels(), false, n.span);
  return std::make_unique<PatternNode>(std::move(model), s, n.name);
}

}  // namespace sp::pattern
