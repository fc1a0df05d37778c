// Built-in schemas of the estimation area. Owned by that area; see dsl/spec/schema.h and
// docs/estimation.md for the meaning and units of every parameter.
#include "dsl/spec/schema.h"

namespace sp::spec {
namespace {

using K = Value::Kind;

ParamSchema num(std::string name, Dim dim, std::optional<double> fallback, std::string doc,
                std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt) {
  ParamSchema p;
  p.name = std::move(name);
  p.kind = K::Expr;
  p.dim = dim;
  if (fallback) p.fallback = Value::constant(*fallback, dim);
  p.min = min;
  p.max = max;
  p.doc = std::move(doc);
  return p;
}

ParamSchema of_kind(std::string name, K kind, bool required, std::string doc, Dim dim = {}) {
  return make_param(std::move(name), kind, dim, required, std::move(doc));
}

ParamSchema flag(std::string name, bool fallback, std::string doc) {
  ParamSchema p = of_kind(std::move(name), K::Bool, false, std::move(doc));
  p.fallback = Value::boolean(fallback);
  return p;
}

constexpr Dim kPerSecondCubed{0, 0, -3};
constexpr Dim kPerSecondSquared{0, 0, -2};

NodeSchema style_phase_em() {
  NodeSchema s;
  s.kind = "style_phase_em";
  s.category = Node::Category::Estimator;
  s.doc = "Style-phase EM estimator (paper Sec. 3.2, Appendix 3): EKF on (phase, omega) and "
          "forgetting-factor least squares for the style, on a learned pattern model.";
  s.params = {
      of_kind("model", K::String, true, "name of a pattern_model node"),
      of_kind("observe", K::Signal, true, "vector signal of the model's channels, in its order"),
      of_kind("Q", K::Matrix, false,
              "paper form: per-step diag(Q_phi [rad^2], Q_omega [(rad/step)^2]) at `rate`; "
              "converted to q_phi = Q_phi rate, q_omega = Q_omega rate^3"),
      num("q_phi", dims::frequency, std::nullopt, "phase noise density [rad^2/s]", 0.0),
      num("q_omega", kPerSecondCubed, std::nullopt, "phase-velocity noise density [rad^2/s^3]", 0.0),
      num("R", dims::none, std::nullopt,
          "paper form: per-step observation variance [rad^2] at `rate`; r = R / rate", 0.0),
      num("r", dims::time, std::nullopt, "observation noise density [rad^2 s]", 0.0),
      num("error_time", dims::time, 0.08,
          "correlation time of the model error [s]: AR(1) error by measurement differencing; "
          "0 s = white error (the paper's R)", 0.0),
      num("lambda", dims::none, std::nullopt, "forgetting factor per estimator step (Eq. 36)", 0.0, 1.0),
      num("forget_time", dims::time, 0.3, "forgetting time constant [s] when lambda is absent", 0.0),
      num("style_pull", dims::none, 0.1, "pull of the style toward the mean training style", 0.0),
      num("rate", dims::frequency, 150.0, "estimator rate [Hz]; updates run at most this often", 0.0),
      num("initial_phase", dims::none, 0.0, "initial phase [rad]"),
      num("initial_omega", dims::frequency, std::nullopt,
          "initial phase velocity [rad/s]; default: the middle of the model's training frequencies "
          "(6 rad/s for a model file that does not record them)", 0.0),
      num("omega_min", dims::frequency, 1.5, "guard band: lowest omega [rad/s]", 0.0),
      num("omega_max", dims::frequency, 25.0, "guard band: highest omega [rad/s]", 0.0),
      num("prediction", dims::time, 0.0, "prediction horizon of phase_pred and y_pred [s] (Eq. 12)"),
      flag("acquire", true, "global phase search at start and re-lock on phase slips"),
  };
  s.outputs = {
      {"phase", 1, "estimated phase [rad] (phase-valued)"},
      {"omega", 1, "estimated phase velocity [rad/s]"},
      {"phase_pred", 1, "predicted phase phase + omega * prediction [rad] (phase-valued)"},
      {"style", -1, "style estimate, size J of the model"},
      {"y_pred", -1, "predicted joint pattern F(phase_pred) style, size D of the model"},
      {"cov", 3, "covariance (var phase, cov, var omega)"},
      {"converged", 1, "1 once the phase estimate is settled, else 0"},
  };
  return s;
}

NodeSchema cop_phase() {
  NodeSchema s;
  s.kind = "cop_phase";
  s.category = Node::Category::Estimator;
  s.doc = "Phase of a periodic CoP signal (paper Eq. 13, NOTES.md item 5), robust to saturation.";
  s.params = {
      of_kind("signal", K::Signal, true, "scalar signal, e.g. robot.cop[1]"),
      num("omega", dims::frequency, 6.28, "frequency guess [rad/s]", 0.0),
      flag("filter", true, "low-pass and high-pass the CoP"),
      num("cutoff", dims::frequency, 8.0, "low-pass cutoff [Hz]", 0.0),
      num("highpass", dims::frequency, -1.0, "bias-removal cutoff [Hz]; < 0: omega/(2 pi)/10; 0: off"),
      flag("compensate_lag", true, "add back the filters' phase shift"),
      num("lock_gain", dims::frequency, 8.0, "pull of the internal oscillator [1/s]", 0.0),
      num("omega_gain", kPerSecondSquared, 4.0, "frequency adaptation gain [1/s^2]", 0.0),
      num("rate_band", dims::none, 0.5, "output rate within (1 +- band) omega_hat", 0.0, 0.99),
  };
  s.outputs = {
      {"phase", 1, "CoP phase [rad] (phase-valued), increasing with time"},
      {"rate", 1, "its rate [rad/s]"},
      {"amplitude", 1, "CoP amplitude [m]"},
      {"confidence", 1, "0..1, how much the measurement steers the phase"},
  };
  return s;
}

NodeSchema afo_phase() {
  NodeSchema s;
  s.kind = "afo_phase";
  s.category = Node::Category::Estimator;
  s.doc = "Adaptive-frequency-oscillator phase estimator (Righetti 2006, Ronsse 2011), a baseline.";
  s.params = {
      of_kind("signal", K::Signal, true, "scalar periodic signal, e.g. user.r_hip_pitch.angle"),
      of_kind("model", K::String, false, "pattern_model node: align the phase to the model's"),
      of_kind("channel", K::String, false, "the model channel the signal is (with model)"),
      num("omega", dims::frequency, 6.0, "initial frequency [rad/s]", 0.0),
      num("harmonics", dims::none, 4.0, "Fourier terms", 1.0, 20.0),
      num("nu_phi", dims::frequency, 10.0, "phase coupling [1/s]", 0.0),
      num("nu_omega", kPerSecondSquared, 10.0, "frequency coupling [1/s^2]", 0.0),
      num("eta", dims::frequency, 2.0, "learning rate of the Fourier coefficients [1/s]", 0.0),
  };
  s.outputs = {
      {"phase", 1, "phase [rad] (phase-valued)"},
      {"omega", 1, "frequency [rad/s]"},
  };
  return s;
}

NodeSchema heel_strike_phase() {
  NodeSchema s;
  s.kind = "heel_strike_phase";
  s.category = Node::Category::Estimator;
  s.doc = "Time-based phase from the previous events (heel strikes), the clinical standard.";
  s.params = {
      of_kind("event", K::Signal, true, "scalar signal, nonzero at an event sample"),
      num("omega", dims::frequency, 6.0, "rate used until two events were seen [rad/s]", 0.0),
  };
  s.outputs = {
      {"phase", 1, "phase [rad] (phase-valued)"},
      {"omega", 1, "2 pi / previous cycle [rad/s]"},
  };
  return s;
}

}  // namespace

void register_estimation_schemas(SchemaRegistry& reg) {
  reg.add(style_phase_em());
  reg.add(cop_phase());
  reg.add(afo_phase());
  reg.add(heel_strike_phase());
}

}  // namespace sp::spec
