// Built-in schemas of the controller area (controllers/walking). Owned by that area; see
// dsl/spec/schema.h. docs/walking.md describes every parameter.
#include "dsl/spec/schema.h"

#include <tuple>

namespace sp::spec {
namespace {

ParamSchema number(const std::string& name, Dim dim, double fallback, const std::string& doc) {
  ParamSchema p;
  p.name = name;
  p.kind = Value::Kind::Expr;
  p.dim = dim;
  p.fallback = Value::constant(fallback, dim);
  p.doc = doc;
  return p;
}

ParamSchema name_param(const std::string& name, Value::Kind kind, bool required, const std::string& doc) {
  return make_param(name, kind, Dim{}, required, doc);
}

ParamSchema bounded(ParamSchema p, double lo, double hi) {
  p.min = lo;
  p.max = hi;
  return p;
}

ParamSchema bool_param(const std::string& name, bool fallback, const std::string& doc) {
  ParamSchema p = make_param(name, Value::Kind::Bool, Dim{}, false, doc);
  p.fallback = Value::boolean(fallback);
  return p;
}

ParamSchema vector_param(const std::string& name, Dim dim, const std::string& doc) {
  return make_param(name, Value::Kind::Vector, dim, false, doc);
}

// The ankle-strategy balance feedback's parameters (controllers/walking/balance.h), shared by
// sine_walker and ankle_balance.
void append_balance_params(NodeSchema* s) {
  for (ParamSchema p : {name_param("base_rpy", Value::Kind::Signal, false, "balance feedback: the body's base.rpy"),
                        name_param("base_angvel", Value::Kind::Signal, false, "balance feedback: the body's base.angvel"),
                        number("balance_roll", dims::none, 0.0, "ankle roll target per rad of base roll [rad/rad]"),
                        number("balance_roll_rate", dims::time, 0.0, "ankle roll target per rad/s of base roll rate [s]"),
                        number("balance_pitch", dims::none, 0.0, "ankle pitch target per rad of base pitch [rad/rad]"),
                        number("balance_pitch_rate", dims::time, 0.0, "ankle pitch target per rad/s of base pitch rate [s]")})
    s->params.push_back(std::move(p));
}

// A walking pattern's phase source (controllers/walking/walker_phase.h), shared by sine_walker
// and lipm_walker; omega's default and meaning are the kind's.
void append_walker_phase_params(NodeSchema* s, double omega, const std::string& omega_doc) {
  for (ParamSchema p : {name_param("phase", Value::Kind::Signal, false, "the controller phase (an oscillator coupled to the CoP phase)"),
                        name_param("cop_phase", Value::Kind::Signal, false, "instead of phase: the CoP phase the node's own oscillator couples to"),
                        number("omega", dims::frequency, omega, omega_doc),
                        number("k_r", dims::frequency, 0.0, "own oscillator: CoP coupling gain [1/s]"),
                        number("cop_offset", dims::none, 0.0, "own oscillator: locked phase difference cop_phase - phase [rad]"),
                        number("initial_phase", dims::none, 0.0, "own oscillator: phase at t = 0 [rad]")})
    s->params.push_back(std::move(p));
}

// The four ramps of a walking pattern (sine_pattern.h's Ramp): posture, sway, step, walk.
void append_walker_ramps(NodeSchema* s) {
  for (auto [what, start, ramp] : {std::tuple{"posture", 0.0, 1.0}, std::tuple{"sway", 5.0, 3.0},
                                   std::tuple{"step", 10.0, 3.0}, std::tuple{"walk", 20.0, 3.0}}) {
    s->params.push_back(number(std::string(what) + "_start", dims::time, start, std::string("when the ") + what + " starts"));
    s->params.push_back(number(std::string(what) + "_ramp", dims::time, ramp, std::string("how long the ") + what + " ramps in"));
  }
}

NodeSchema sine_walker_schema() {
  NodeSchema s;
  s.kind = "sine_walker";
  s.category = Node::Category::Controller;
  s.doc = "Sinusoidal walking pattern (Morimoto et al. 2008) of a phase signal: joint targets y for a pd node";
  s.params = {
      name_param("body", Value::Kind::String, true, "the body whose joints are driven"),
      number("roll_amplitude", dims::none, 0.0, "lateral sway: hip roll +A sin(phi), ankle roll -A sin(phi)"),
      number("lift_amplitude", dims::none, 0.0, "foot lift in the leg's half-wave (hip -A, knee +2A, ankle -A)"),
      number("step_amplitude", dims::none, 0.0, "hip pitch swing +-A cos(phi), the ankle compensating"),
      number("arm_swing", dims::none, 0.0, "shoulder pitch swing against the leg on the same side"),
      number("lift_offset", dims::none, 0.0, "phase of stepping relative to the sway"),
      number("stride_offset", dims::none, 0.0, "phase of the hip swing relative to the lift"),
      number("hip_pitch_bias", dims::none, 0.0, "stance hip pitch (flexion negative)"),
      number("knee_bias", dims::none, 0.0, "stance knee (flexion positive)"),
      number("ankle_pitch_bias", dims::none, 0.0, "stance ankle pitch"),
      number("lean", dims::none, 0.0, "forward shift of the body over the feet (ankle -lean, hip +lean)"),
      number("hip_roll_bias", dims::none, 0.0, "leg spread (abduction positive)"),
      number("torso_pitch_bias", dims::none, 0.0, "torso pitch"),
      number("shoulder_pitch_bias", dims::none, 0.0, "shoulder pitch"),
      number("shoulder_roll_bias", dims::none, 0.0, "arm abduction (positive)"),
      number("elbow_bias", dims::none, 0.0, "elbow angle"),
      number("lift_threshold", dims::none, 0.0, "a leg lifts while +-sin(phi + lift_offset) exceeds it (0: the whole half-wave)"),
  };
  append_walker_phase_params(&s, 2 * 3.141592653589793, "own oscillator: natural frequency [rad/s]");
  append_balance_params(&s);
  append_walker_ramps(&s);
  s.outputs = {{"y", -1, "joint targets, one per 1-DOF joint of the body, in its joint order [rad]"},
               {"pattern", -1, "y without the balance feedback: the pattern of the phase alone [rad]"},
               {"phase", 1, "the controller phase used [rad]"}};
  return s;
}

NodeSchema lipm_walker_schema() {
  NodeSchema s;
  s.kind = "lipm_walker";
  s.category = Node::Category::Controller;
  s.doc = "Stepping pattern (footprints, LIPM centre of mass over a ZMP reference, leg inverse kinematics) of a phase: joint targets y for a pd node";
  s.params = {
      name_param("body", Value::Kind::String, true, "the body whose joints are driven"),
      bounded(number("step_length", dims::length, 0.3, "distance between successive footprints [m]"), 0.0, 2.0),
      bounded(number("step_width", dims::length, 0.17, "lateral distance between the feet's ankles [m]"), 0.0, 2.0),
      number("pelvis_height", dims::length, 0.78, "hip joints above the ground [m]"),
      number("com_height", dims::length, 0.0, "LIPM height; 0: pelvis_height + 0.07 m [m]"),
      bounded(number("max_extension", dims::none, 0.98, "the pelvis comes down so that no hip-ankle distance exceeds this share of the straight leg"), 0.5, 0.9995),
      bounded(number("double_support", dims::none, 0.1, "fraction of the cycle in each double support, [0, 0.4]"), 0.0, 0.4),
      bounded(number("foot_lift", dims::length, 0.05, "swing foot apex above the ground [m]"), 0.0, 0.5),
      bounded(number("swing_end", dims::none, 0.8, "share of the swing after which the foot has stopped moving forward and only comes down"), 0.25, 1.0),
      number("zmp_shift", dims::length, 0.04, "ZMP travel from heel to toe under a stance foot [m]"),
      number("zmp_inset", dims::length, 0.0, "lateral ZMP inset from the foot centre [m]"),
      bounded(number("sway_scale", dims::none, 1.0, "lateral CoM motion multiplied by this"), 0.0, 5.0),
      number("com_offset", dims::length, 0.0, "pelvis = CoM - com_offset along x [m]"),
      number("pelvis_pitch", dims::none, 0.0, "pelvis pitch, forward positive [rad]"),
      number("torso_pitch_bias", dims::none, 0.0, "waist pitch target (trunk lean, forward positive) [rad]"),
      number("toe_off", dims::none, 0.0, "trailing foot plantarflexion at lift-off, pivoting on the toe [rad]"),
      number("heel_strike", dims::none, 0.0, "leading foot dorsiflexion at touch-down, pivoting on the heel [rad]"),
      number("arm_swing", dims::none, 0.0, "shoulder pitch swing against the leg on the same side [rad]"),
      number("elbow_bias", dims::none, 0.0, "elbow angle"),
      number("shoulder_roll_bias", dims::none, 0.0, "arm abduction (positive)"),
      name_param("base_linvel", Value::Kind::Signal, false, "foot placement feedback: the body's base.linvel"),
      number("placement_x", dims::time, 0.0, "foot placement: landing point moves k (v_x - v_ref) forward [s]"),
      number("placement_y", dims::time, 0.0, "foot placement: landing point moves k (v_y - v_ref) to the left [s]"),
      name_param("base_pos", Value::Kind::Signal, false, "lateral position feedback: the body's base.pos"),
      number("placement_py", dims::none, 0.0, "foot placement: landing point moves k (y - y_ref) to the left (y_ref: the pattern's pelvis, world y = 0 the walking line) [m/m]"),
      number("placement_py_filter", dims::time, 1.5, "foot placement: low-pass time constant of the lateral position error (about a cycle) [s]"),
      number("placement_filter", dims::time, 0.1, "foot placement: low-pass time constant of the velocity error [s]"),
      bounded(number("placement_limit", dims::length, 0.1, "foot placement: largest offset per axis [m]"), 0.0, 1.0),
      name_param("left_foot_quat", Value::Kind::Signal, false, "heading feedback: the left foot's .quat"),
      name_param("right_foot_quat", Value::Kind::Signal, false, "heading feedback: the right foot's .quat"),
      bounded(number("heading_gain", dims::none, 0.0, "heading feedback on the hip yaws (1: full; 0: off)"), 0.0, 2.0),
      number("hip_roll_gain", dims::none, 0.0, "hip strategy: a stance leg's hip roll target per rad of base roll [rad/rad]"),
      number("hip_pitch_gain", dims::none, 0.0, "hip strategy: a stance leg's hip pitch target per rad of base pitch [rad/rad]"),
      number("height_damping", dims::time, 0.0, "active damping: the pelvis target moves down k v_z (pelvis vertical velocity, needs base_linvel) [s]"),
      number("hip_roll_rate", dims::time, 0.0, "hip strategy: a stance leg's hip roll target per rad/s of base roll rate [s]"),
      number("hip_pitch_rate", dims::time, 0.0, "hip strategy: a stance leg's hip pitch target per rad/s of base pitch rate [s]"),
      number("swing_level", dims::none, 0.0, "share of the base roll and pitch a swing leg's hips take out of its foot's path (1: all)"),
      bool_param("balance_stance_only", false, "ankle strategy on stance legs only (default false: both ankles, as sine_walker)"),
  };
  append_walker_phase_params(&s, 4.2, "cycle frequency: the own oscillator's and the LIPM solution's [rad/s]");
  append_balance_params(&s);
  append_walker_ramps(&s);
  s.outputs = {{"y", -1, "joint targets, one per 1-DOF joint of the body, in its joint order [rad]"},
               {"pattern", -1, "y without the posture, heading, height and live foot-placement feedback (its footprints keep the offsets held since the last touch-down) [rad]"},
               {"phase", 1, "the controller phase used [rad]"},
               {"speed", 1, "the pattern's mean forward speed at the phase's rate [m/s]"},
               {"offsets", 4, "foot placement offsets left (x, y), right (x, y) [m]"}};
  return s;
}

NodeSchema observed_motion_schema() {
  NodeSchema s;
  s.kind = "observed_motion";
  s.category = Node::Category::Estimator;
  s.doc = "Synthetic observed walker y = g(phi_h, w_h) with styles and speeds switched at given times";
  s.params = {
      name_param("model", Value::Kind::String, true, "the pattern_model node"),
      vector_param("training_rows", dims::none, "styles as rows of the model's training set, one per segment"),
      vector_param("styles", dims::none, "styles as explicit vectors, J numbers per segment"),
      vector_param("omega", dims::frequency, "walking speed per segment (or one for all) [rad/s]"),
      vector_param("switch_at", dims::time, "times of the switches, one fewer than segments [s]"),
      number("blend", dims::time, 0.5, "style blending time after a switch"),
      number("initial_phase", dims::none, 0.0, "observed phase at t = 0"),
  };
  s.outputs = {{"y", -1, "observed joint angles"}, {"phase", 1, "true observed phase"},
               {"omega", 1, "observed speed"}, {"style", -1, "observed style"}};
  return s;
}

NodeSchema tracking_error_schema() {
  NodeSchema s;
  s.kind = "tracking_error";
  s.category = Node::Category::Controller;
  s.doc = "E(t) = |a - b| / D between two joint vectors (Fig. 11)";
  s.params = {name_param("a", Value::Kind::Signal, true, "first joint vector"),
              name_param("b", Value::Kind::Signal, true, "second joint vector, same size")};
  s.outputs = {{"error", 1, "E(t) [rad]"}};
  return s;
}

NodeSchema recorded_pattern_schema() {
  NodeSchema s;
  s.kind = "recorded_pattern";
  s.category = Node::Category::Controller;
  s.doc = "Recorded walks (CSV: time, phase, joint columns) replayed at a phase signal, a sequence of them switched at given times";
  s.params = {name_param("recordings", Value::Kind::String, true, "comma-separated CSV files (e.g. runs' signals.csv), relative to the scene file"),
              name_param("phase", Value::Kind::Signal, true, "the phase to replay them at (e.g. a phase oscillator)"),
              number("phase_offset", dims::none, 0.0, "added to the phase before the look-up [rad]"),
              vector_param("sequence", dims::none, "indices into recordings, one per segment (default [0])"),
              vector_param("switch_at", dims::time, "start of every segment after the first [s]"),
              number("blend", dims::time, 1.0, "half-cosine blend from one segment to the next"),
              name_param("time_column", Value::Kind::String, false, "time column (default t)"),
              name_param("phase_column", Value::Kind::String, false, "phase column (default walker.phase)"),
              name_param("columns", Value::Kind::String, false, "joint columns prefix: prefix[0], prefix[1], ... (default walker.y)"),
              number("from", dims::time, 0.0, "first sample used (the steady part)"),
              number("to", dims::time, 1e300, "last sample used"),
              number("bins", dims::none, 100.0, "phase bins of the cycle")};
  s.outputs = {{"y", -1, "the recorded joint values at the phase [rad]"},
               {"phase", 1, "the phase looked up (input + phase_offset) [rad]"},
               {"segment", 1, "the segment being replayed (fractional while blending)"}};
  return s;
}

NodeSchema ankle_balance_schema() {
  NodeSchema s;
  s.kind = "ankle_balance";
  s.category = Node::Category::Controller;
  s.doc = "Joint targets plus the ankle-strategy balance feedback of the base's roll and pitch (as sine_walker's)";
  s.params = {name_param("body", Value::Kind::String, true, "the body whose ankles balance"),
              name_param("target", Value::Kind::Signal, true, "joint targets, one per 1-DOF joint of the body"),
              number("start", dims::time, 0.0, "the feedback ramps in from here"),
              number("ramp", dims::time, 0.0, "over this long")};
  append_balance_params(&s);
  s.outputs = {{"y", -1, "target plus the feedback [rad]"}};
  return s;
}

NodeSchema signal_blend_schema() {
  NodeSchema s;
  s.kind = "signal_blend";
  s.category = Node::Category::Controller;
  s.doc = "y = (1 - g(t)) a + g(t) b with a smooth ramp g: hands a robot over between two references; "
          "with `weight`, g is that constant (a parameter choosing between two signals)";
  s.params = {name_param("a", Value::Kind::Signal, true, "reference before the ramp"),
              name_param("b", Value::Kind::Signal, true, "reference after the ramp"),
              number("size", dims::none, 0.0, "elements of a, b and y"),
              number("start", dims::time, 0.0, "when the ramp starts"),
              number("ramp", dims::time, 1.0, "how long it takes"),
              number("weight", dims::none, 0.0, "if given: g = weight at all times, in [0, 1] (start and ramp unused)")};
  s.params.back().fallback.reset();   // optional: absent means the ramp
  s.params.back().min = 0.0;
  s.params.back().max = 1.0;
  s.outputs = {{"y", -1, "the blended reference"}};
  return s;
}

NodeSchema signal_sum_schema() {
  NodeSchema s;
  s.kind = "signal_sum";
  s.category = Node::Category::Controller;
  s.doc = "y = a + gain (b - c): a reference plus a correction that another node computes as the difference of two of its "
          "outputs (scenes/step_exo_setup.sps: the exoskeleton's pattern plus its walker's balance feedback)";
  s.params = {name_param("a", Value::Kind::Signal, true, "the reference"),
              name_param("b", Value::Kind::Signal, true, "first term of the correction"),
              name_param("c", Value::Kind::Signal, false, "subtracted from b (absent: 0)"),
              number("size", dims::none, 0.0, "elements of a, b, c and y"),
              number("gain", dims::none, 1.0, "scales the correction b - c")};
  s.outputs = {{"y", -1, "a + gain (b - c)"}};
  return s;
}

}  // namespace

void register_controller_schemas(SchemaRegistry& reg) {
  reg.add(sine_walker_schema());
  reg.add(lipm_walker_schema());
  reg.add(observed_motion_schema());
  reg.add(tracking_error_schema());
  reg.add(signal_blend_schema());
  reg.add(signal_sum_schema());
  reg.add(recorded_pattern_schema());
  reg.add(ankle_balance_schema());
}

}  // namespace sp::spec
