// The `observed_motion` estimator node: a synthetic observed walker for the imitation
// experiment (Sec. 4.3, Fig. 7a). Segment k (from switch_at[k-1] on) walks with style w_k at
// speed omega_k; y = g(phi_h, w) of a learned pattern model, the style blended linearly over
// `blend` seconds after each switch, the phase continuous. Outputs: y (D), phase (the true
// observed phase, phase-valued), omega, style (J).
#include <cmath>

#include "controllers/common/node_params.h"
#include "controllers/pattern/model_file.h"
#include "controllers/walking/observed_segments.h"
#include "controllers/walking/sine_walker_node.h"

namespace sp::walking {
namespace {

class ObservedMotionNode : public engine::Node {
 public:
  struct Outputs { engine::SignalSlot y, phase, omega, style; };
  ObservedMotionNode(std::shared_ptr<const pattern::LearnedModel> m, ObservedSegments seg, Outputs out)
      : model_(std::move(m)), seg_(std::move(seg)), out_(out) {}
  engine::Stage stage() const override { return engine::Stage::Estimator; }
  void init(std::span<double>, std::span<double> signals) const override { write(0.0, signals); }
  engine::StepStatus step(const engine::StepContext& ctx) const override {
    write(ctx.t, ctx.signals);
    return engine::StepStatus::fine();
  }

 private:
  void write(double t, std::span<double> sig) const {
    const ObservedSegments::Sample s = seg_.at(t);
    Eigen::Map<Eigen::VectorXd> w(sig.data() + out_.style.offset, out_.style.size);
    w = s.style;
    Eigen::Map<Eigen::VectorXd> y(sig.data() + out_.y.offset, out_.y.size);
    thread_local Eigen::MatrixXd F;
    F.resize(model_->channels(), model_->styles());
    model_->bases(s.phase, F, nullptr);
    y.noalias() = F * s.style;
    sig[out_.phase.offset] = s.phase;
    sig[out_.omega.offset] = s.omega;
  }
  std::shared_ptr<const pattern::LearnedModel> model_;
  ObservedSegments seg_;
  Outputs out_;
};

// The learned model of the pattern_model node named by parameter `key`.
std::shared_ptr<const pattern::LearnedModel> model_of_node(controllers::NodeParams& r, const std::string& key) {
  const std::string name = r.required_text(key);
  if (name.empty()) return nullptr;
  const spec::Node* m = r.ctx().scene().find_node(name);
  if (!m || m->category != spec::Node::Category::Model) {
    r.error(key, "no pattern model named '" + name + "'");
    return nullptr;
  }
  const spec::Value* f = m->param("file");
  if (!f || f->str.empty()) {
    r.error(key, "model '" + name + "' names no file");
    return nullptr;
  }
  std::string err;
  auto model = pattern::load_model_cached(f->str, &err);   // the checker resolved the path
  if (!model) r.error(key, err);
  return model;
}

}  // namespace

std::unique_ptr<engine::Node> make_observed_motion(const spec::Node& n, engine::BuildContext& ctx) {
  controllers::NodeParams r(n, ctx);
  auto model = model_of_node(r, "model");
  if (!model) return nullptr;
  const int J = model->styles();
  // Styles: rows of the model's training set (training_rows) or explicit vectors (styles, K x J).
  std::vector<Eigen::VectorXd> styles;
  const Eigen::MatrixXd train = model->training_styles();
  for (double row : r.numbers("training_rows")) {
    const int i = static_cast<int>(std::lround(row));
    if (i < 0 || i >= train.rows()) {
      r.error("training_rows", "row " + std::to_string(i) + " is outside the model's " + std::to_string(train.rows()) + " training styles");
      return nullptr;
    }
    styles.push_back(train.row(i).transpose());
  }
  const std::vector<double> flat = r.numbers("styles");
  if (!flat.empty()) {
    if (flat.size() % J != 0) {
      r.error("styles", "'styles' must hold whole style vectors of " + std::to_string(J) + " numbers");
      return nullptr;
    }
    for (size_t k = 0; k < flat.size(); k += J) styles.push_back(Eigen::Map<const Eigen::VectorXd>(flat.data() + k, J));
  }
  std::string err;
  ObservedSegments seg;
  if (!ObservedSegments::make(styles, r.numbers("omega"), r.numbers("switch_at"), r.number("blend", 0.5),
                              r.number("initial_phase", 0.0), &seg, &err)) {
    r.error("omega", err);
    return nullptr;
  }
  if (!r.ok()) return nullptr;
  ObservedMotionNode::Outputs out{ctx.output(n.name, "y", model->channels(), false, n.span),
                                  ctx.output(n.name, "phase", 1, true, n.span),
                                  ctx.output(n.name, "omega", 1, false, n.span),
                                  ctx.output(n.name, "style", J, false, n.span)};
  if (!out.y.valid() || !out.phase.valid() || !out.omega.valid() || !out.style.valid()) return nullptr;
  return std::make_unique<ObservedMotionNode>(model, std::move(seg), out);
}

}  // namespace sp::walking
