// The oscillator network: phase oscillators with any number of inputs (paper Eq. 6), style
// adaptation (Eq. 7), other built-in kinds and custom types written as equations.
#pragma once

#include "dsl/spec/value.h"

namespace sp::spec {

/// One coupling input of an oscillator: dphi/dt += gain * sin(signal - phi - offset).
struct OscInput {
  std::string signal;   ///< a phase-valued signal: "other.phase", "est.phase_pred", "cop.phase"
  Expr gain;            ///< [1/s]; may vary in time or switch on an event
  Expr offset;          ///< psi_i [rad]
  Span span;
};

struct Oscillator {
  std::string name;
  std::string kind;     ///< "phase", "hopf", "afo", "matsuoka", "kuramoto", a custom type, or a plugin kind
  std::map<std::string, Value> params;  ///< e.g. omega (Expr, 1/s), initial phase
  std::vector<OscInput> inputs;
  Span span;
};

/// One input of a style adapter: dw/dt += K (w_i - w), K scalar or diagonal.
struct StyleInput {
  std::string signal;       ///< vector signal, e.g. "user_motion.style"
  std::vector<Expr> gain;   ///< size 1 (scalar) or the style dimension (diagonal) [1/s]
  Span span;
};

struct Style {
  std::string name;
  std::string model;        ///< name of a pattern-model node that fixes the dimension, or empty
  int dim = 0;              ///< dimension when no model is named
  std::vector<double> initial;  ///< empty: the model's mean training style
  std::vector<StyleInput> inputs;
  Span span;
};

/// An oscillator type written in the scene language: `d x / dt = ...` per state variable.
struct CustomType {
  struct Var { std::string name; double initial = 0.0; Span span; };
  std::string name;
  std::vector<Var> states;
  std::vector<Var> params;      ///< `initial` holds the default value
  std::vector<std::string> inputs;
  std::vector<Expr> rhs;        ///< one per state, in state order; Op::Local names refer to states/params/inputs
  std::map<std::string, Expr> outputs;  ///< extra outputs (e.g. "phase")
  Span span;
};

struct Integrator {
  enum class Method { CvodeBdf, CvodeAdams, ArkodeErk, ArkodeDirk, ArkodeImex, Rk4 };
  /// Default: one classical RK4 step of ARKODE ERK per co-simulation step (fast, and
  /// accurate enough for the paper's network; see docs/network.md).
  Method method = Method::ArkodeErk;
  double rtol = 1e-8;
  double atol = 1e-10;
  /// > 0: fixed internal step [s] (ARKODE, rk4; CVODE: maximum step). 0: arkode_erk and
  /// rk4 step once per co-simulation step, the other methods are adaptive.
  double fixed_step = 0.0;
  bool adaptive = false;     ///< arkode_erk: adaptive steps with rtol/atol instead of fixed
  Span span;
};

struct Network {
  std::vector<Oscillator> oscillators;
  std::vector<Style> styles;
  std::vector<CustomType> types;
  Integrator integrator;
};

}  // namespace sp::spec
