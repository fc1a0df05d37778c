// Node kinds of controllers/estimation, registered explicitly (see controllers/register.cc):
// style_phase_em, cop_phase, afo_phase, heel_strike_phase. Schemas (parameters, units) are in
// dsl/spec/schemas/estimation.cc; docs/estimation.md explains them.
#include <cmath>
#include <memory>
#include <utility>
#include <numbers>

#include "controllers/common/node_params.h"
#include "controllers/estimation/adaptive_oscillator.h"
#include "controllers/estimation/cop_phase_observer.h"
#include "controllers/estimation/heel_strike_timer.h"
#include "controllers/estimation/style_phase_em.h"
#include "controllers/pattern/learned_model.h"
#include "controllers/pattern/pattern_node.h"
#include "engine/plugin/node.h"

namespace sp::controllers {
namespace {

using engine::BuildContext;
using engine::InputId;
using engine::SignalSlot;
using engine::StepContext;
using engine::StepStatus;

// Estimators word a bad parameter with its key first ("rate: expected a number").
NodeParams params(const spec::Node& n, BuildContext& ctx) { return NodeParams(n, ctx, NodeParams::Wording::Keyed); }

std::string at_time(const std::string& node, double t) {
  return "estimator '" + node + "' at t = " + std::to_string(t) + " s";
}

// Constructs a node; a configuration the estimator rejects becomes a scene error at the node.
template <class T, class... Args>
std::unique_ptr<engine::Node> construct(const spec::Node& n, BuildContext& ctx, Args&&... args) {
  try {
    return std::make_unique<T>(std::forward<Args>(args)...);
  } catch (const std::invalid_argument& e) {
    ctx.error(n.span, e.what());
    return nullptr;
  }
}

// ---- style_phase_em ----------------------------------------------------------------------
class StylePhaseEmNode : public engine::Node {
 public:
  StylePhaseEmNode(std::string name, std::shared_ptr<const pattern::ObservationModel> model,
                   estimation::EmConfig cfg, double rate)
      : name_(std::move(name)), model_(std::move(model)), em_(*model_, cfg), period_(1.0 / rate) {}

  void connect(BuildContext& ctx, const std::string& observe, const spec::Span& span) {
    in_ = ctx.input(observe, model_->channels(), span);
    phase_ = ctx.output(name_, "phase", 1, true, span);
    omega_ = ctx.output(name_, "omega", 1, false, span);
    pred_ = ctx.output(name_, "phase_pred", 1, true, span);
    style_ = ctx.output(name_, "style", model_->styles(), false, span);
    y_pred_ = ctx.output(name_, "y_pred", model_->channels(), false, span);
    cov_ = ctx.output(name_, "cov", 3, false, span);
    converged_ = ctx.output(name_, "converged", 1, false, span);
  }
  engine::Stage stage() const override { return engine::Stage::Estimator; }
  int state_size() const override { return 1 + em_.state_size(); }
  void init(std::span<double> state, std::span<double> signals) const override {
    state[0] = NAN;   // time of the last update
    em_.init(state.subspan(1));
    write(state.subspan(1), signals);
  }
  StepStatus step(const StepContext& ctx) const override {
    thread_local estimation::EmWorkspace ws;
    double t_end = ctx.t + ctx.dt;
    double& last = ctx.state[0];
    if (std::isnan(last)) last = t_end - period_;
    if (t_end - last < period_ * (1 - 1e-9)) return StepStatus::fine();
    auto y = ctx.in(in_);
    Eigen::Map<const Eigen::VectorXd> yv(y.data(), static_cast<long>(y.size()));
    auto s = ctx.state.subspan(1);
    if (!em_.update(s, yv, t_end - last, ws))
      return StepStatus::fail(at_time(name_, ctx.t) + ": the observation is not finite");
    last = t_end;
    write(s, ctx.signals, &ws);
    return StepStatus::fine();
  }

 private:
  void write(std::span<const double> s, std::span<double> sig, estimation::EmWorkspace* ws = nullptr) const {
    auto o = em_.output(s);
    sig[phase_.offset] = o.phase;
    sig[omega_.offset] = o.omega;
    sig[pred_.offset] = o.phase_pred;
    auto w = em_.style(s);
    for (int j = 0; j < w.size(); ++j) sig[style_.offset + j] = w[j];
    estimation::EmWorkspace local;
    Eigen::Map<Eigen::VectorXd> yp(&sig[y_pred_.offset], model_->channels());
    em_.predicted_pattern(s, yp, ws ? *ws : local);
    sig[cov_.offset] = o.var_phase;
    sig[cov_.offset + 1] = o.cov_phase_omega;
    sig[cov_.offset + 2] = o.var_omega;
    sig[converged_.offset] = o.converged ? 1.0 : 0.0;
  }

  std::string name_;
  std::shared_ptr<const pattern::ObservationModel> model_;
  estimation::StylePhaseEm em_;
  double period_;
  InputId in_ = -1;
  SignalSlot phase_, omega_, pred_, style_, y_pred_, cov_, converged_;
};

std::unique_ptr<engine::Node> make_style_phase_em(const spec::Node& n, BuildContext& ctx) {
  NodeParams p = params(n, ctx);
  auto model = pattern::model_param(p, "model");
  std::string observe = p.signal("observe");
  double rate = p.number("rate", 150.0);
  estimation::EmConfig cfg;
  if (rate <= 0) p.error("rate", "rate must be > 0");
  // Paper form (per step at `rate`) or densities (SI, independent of the rate).
  if (auto q = p.diagonal2("Q")) {
    cfg.q_phi = (*q)[0] * rate;
    cfg.q_omega = (*q)[1] * rate * rate * rate;
  }
  cfg.q_phi = p.number("q_phi", cfg.q_phi);
  cfg.q_omega = p.number("q_omega", cfg.q_omega);
  if (n.param("R")) cfg.r = p.number("R", 0.0) / rate;
  cfg.r = p.number("r", cfg.r);
  // The model error: AR(1) with correlation time error_time (0: white, the paper's R).
  cfg.error_time = p.number("error_time", cfg.error_time);
  cfg.lambda = p.number("lambda", 0.0);
  cfg.forget_time = p.number("forget_time", cfg.forget_time);
  cfg.style_pull = p.number("style_pull", cfg.style_pull);
  cfg.phi0 = p.number("initial_phase", cfg.phi0);
  cfg.omega0 = p.number("initial_omega", cfg.omega0);
  cfg.omega0_from_model = !n.param("initial_omega");  // default: middle of the training frequencies
  cfg.omega_min = p.number("omega_min", cfg.omega_min);
  cfg.omega_max = p.number("omega_max", cfg.omega_max);
  cfg.predict_horizon = p.number("prediction", 0.0);
  cfg.acquire = p.flag("acquire", true);
  if (!model || !p.ok()) return nullptr;
  try {
    auto node = std::make_unique<StylePhaseEmNode>(n.name, model, cfg, rate);
    node->connect(ctx, observe, n.span);
    return node;
  } catch (const std::invalid_argument& e) {
    ctx.error(n.span, e.what());
    return nullptr;
  }
}

// ---- cop_phase ----------------------------------------------------------------------------
class CopPhaseNode : public engine::Node {
 public:
  CopPhaseNode(const std::string& name, estimation::CopPhaseConfig cfg, BuildContext& ctx,
               const std::string& signal, const spec::Span& span)
      : obs_(cfg) {
    in_ = ctx.input(signal, 1, span);
    phase_ = ctx.output(name, "phase", 1, true, span);
    rate_ = ctx.output(name, "rate", 1, false, span);
    amp_ = ctx.output(name, "amplitude", 1, false, span);
    conf_ = ctx.output(name, "confidence", 1, false, span);
  }
  engine::Stage stage() const override { return engine::Stage::Estimator; }
  int state_size() const override { return estimation::CopPhaseObserver::state_size(); }
  void init(std::span<double> state, std::span<double> signals) const override {
    obs_.init(state);
    write(obs_.output(state), signals);
  }
  StepStatus step(const StepContext& ctx) const override {
    estimation::CopPhaseOutput o;
    obs_.update(ctx.state, ctx.in1(in_), ctx.dt, &o);   // a NaN sample free-runs
    write(o, ctx.signals);
    return StepStatus::fine();
  }

 private:
  void write(const estimation::CopPhaseOutput& o, std::span<double> sig) const {
    sig[phase_.offset] = o.phase;
    sig[rate_.offset] = o.rate;
    sig[amp_.offset] = o.amplitude;
    sig[conf_.offset] = o.confidence;
  }
  estimation::CopPhaseObserver obs_;
  InputId in_ = -1;
  SignalSlot phase_, rate_, amp_, conf_;
};

std::unique_ptr<engine::Node> make_cop_phase(const spec::Node& n, BuildContext& ctx) {
  NodeParams p = params(n, ctx);
  estimation::CopPhaseConfig cfg;
  std::string signal = p.signal("signal");
  cfg.omega = p.number("omega", cfg.omega);
  cfg.filter = p.flag("filter", cfg.filter);
  cfg.cutoff = p.number("cutoff", cfg.cutoff);
  cfg.highpass = p.number("highpass", cfg.highpass);
  cfg.compensate_lag = p.flag("compensate_lag", cfg.compensate_lag);
  cfg.lock_gain = p.number("lock_gain", cfg.lock_gain);
  cfg.omega_gain = p.number("omega_gain", cfg.omega_gain);
  cfg.rate_band = p.number("rate_band", cfg.rate_band);
  if (!p.ok()) return nullptr;
  return construct<CopPhaseNode>(n, ctx, n.name, cfg, ctx, signal, n.span);
}

// ---- afo_phase ----------------------------------------------------------------------------
class AfoNode : public engine::Node {
 public:
  AfoNode(const std::string& name, estimation::AfoConfig cfg, double delta_m, BuildContext& ctx,
          const std::string& signal, const spec::Span& span)
      : afo_(cfg), delta_m_(delta_m) {
    in_ = ctx.input(signal, 1, span);
    phase_ = ctx.output(name, "phase", 1, true, span);
    omega_ = ctx.output(name, "omega", 1, false, span);
  }
  engine::Stage stage() const override { return engine::Stage::Estimator; }
  int state_size() const override { return afo_.state_size(); }
  void init(std::span<double> state, std::span<double> signals) const override {
    afo_.init(state);
    write(afo_.output(state), signals);
  }
  StepStatus step(const StepContext& ctx) const override {
    estimation::AfoOutput o;
    afo_.update(ctx.state, ctx.in1(in_), ctx.dt, &o);
    write(o, ctx.signals);
    return StepStatus::fine();
  }

 private:
  void write(const estimation::AfoOutput& o, std::span<double> sig) const {
    sig[phase_.offset] = std::isnan(delta_m_) ? o.phase : estimation::aligned_phase(o, delta_m_);
    sig[omega_.offset] = o.omega;
  }
  estimation::AdaptiveOscillator afo_;
  double delta_m_;
  InputId in_ = -1;
  SignalSlot phase_, omega_;
};

std::unique_ptr<engine::Node> make_afo(const spec::Node& n, BuildContext& ctx) {
  NodeParams p = params(n, ctx);
  estimation::AfoConfig cfg;
  std::string signal = p.signal("signal");
  cfg.omega0 = p.number("omega", cfg.omega0);
  cfg.harmonics = static_cast<int>(std::lround(p.number("harmonics", cfg.harmonics)));
  cfg.nu_phi = p.number("nu_phi", cfg.nu_phi);
  cfg.nu_omega = p.number("nu_omega", cfg.nu_omega);
  cfg.eta = p.number("eta", cfg.eta);
  double delta_m = NAN;
  if (n.param("model")) {
    auto model = pattern::model_param(p, "model");
    std::string channel = p.string("channel");
    if (model) {
      const auto& names = model->channel_names();
      auto it = std::find(names.begin(), names.end(), channel);
      if (it == names.end())
        p.error("channel", "'" + channel + "' is not a channel of the model");
      else
        delta_m = estimation::model_fundamental_phase(*model, static_cast<int>(it - names.begin()));
    }
  }
  if (!p.ok()) return nullptr;
  return construct<AfoNode>(n, ctx, n.name, cfg, delta_m, ctx, signal, n.span);
}

// ---- heel_strike_phase ----------------------------------------------------------------------
class HeelStrikeNode : public engine::Node {
 public:
  HeelStrikeNode(const std::string& name, double omega0, BuildContext& ctx, const std::string& signal,
                 const spec::Span& span)
      : timer_(omega0) {
    in_ = ctx.input(signal, 1, span);
    phase_ = ctx.output(name, "phase", 1, true, span);
    omega_ = ctx.output(name, "omega", 1, false, span);
  }
  engine::Stage stage() const override { return engine::Stage::Estimator; }
  // Timer state, the previous flag, completed cycles.
  int state_size() const override { return estimation::HeelStrikeTimer::state_size() + 2; }
  void init(std::span<double> state, std::span<double> signals) const override {
    timer_.init(state);
    state[4] = state[5] = 0.0;
    signals[phase_.offset] = 0.0;
    signals[omega_.offset] = timer_.omega(state);
  }
  StepStatus step(const StepContext& ctx) const override {
    double flag = ctx.in1(in_);
    bool event = flag != 0.0 && std::isfinite(flag) && ctx.state[4] == 0.0;   // rising edge
    ctx.state[4] = flag != 0.0 && std::isfinite(flag) ? 1.0 : 0.0;
    double phase = timer_.update(ctx.state, ctx.t + ctx.dt, event);
    if (event && ctx.state[2] > 1) ctx.state[5] += 1;   // completed cycles (kept unwrapped)
    ctx.signals[phase_.offset] = 2 * std::numbers::pi * ctx.state[5] + phase;
    ctx.signals[omega_.offset] = timer_.omega(ctx.state);
    return StepStatus::fine();
  }

 private:
  estimation::HeelStrikeTimer timer_;
  InputId in_ = -1;
  SignalSlot phase_, omega_;
};

std::unique_ptr<engine::Node> make_heel_strike(const spec::Node& n, BuildContext& ctx) {
  NodeParams p = params(n, ctx);
  std::string signal = p.signal("event");
  double omega0 = p.number("omega", 6.0);
  if (!p.ok()) return nullptr;
  return construct<HeelStrikeNode>(n, ctx, n.name, omega0, ctx, signal, n.span);
}

}  // namespace

void register_estimation_nodes(engine::NodeRegistry& reg) {
  reg.add("style_phase_em", make_style_phase_em);
  reg.add("cop_phase", make_cop_phase);
  reg.add("afo_phase", make_afo);
  reg.add("heel_strike_phase", make_heel_strike);
}

}  // namespace sp::controllers
