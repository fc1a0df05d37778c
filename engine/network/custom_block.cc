// An oscillator whose type is written in the scene as equations (`d x / dt = ...`): every
// right-hand side and output is compiled once into a tape over the locals
// [states..., parameters..., inputs...]; the Jacobian comes from forward-mode derivatives
// of the same tapes. Inputs are bound by instance parameters (`u = other.signal`).
#include <algorithm>
#include <cmath>
#include <map>

#include "engine/network/kinds.h"
#include "engine/network/params.h"

namespace sp::network {
namespace {

class CustomBlock : public Block {
 public:
  CustomBlock(const spec::Oscillator& osc, const spec::CustomType& type, engine::BuildContext& ctx)
      : type_(type) {
    ParamReader r(osc, ctx);
    std::vector<std::string> known;
    for (const auto& p : type.params) known.push_back(p.name);
    for (const auto& i : type.inputs) known.push_back(i);
    for (const auto& s : type.states) known.push_back("initial_" + s.name);
    r.reject_unknown(known);
    if (!osc.inputs.empty())
      ctx.error(osc.inputs[0].span, "oscillator '" + osc.name + "' of type '" + type.name +
                                        "' binds its inputs as parameters (e.g. " +
                                        (type.inputs.empty() ? std::string("none declared") : type.inputs[0] + " = a.signal") + ")");
    if (type.rhs.size() != type.states.size())
      ctx.error(type.span, "oscillator type '" + type.name + "' has " + std::to_string(type.states.size()) +
                               " states but " + std::to_string(type.rhs.size()) + " equations");
    int k = 0;
    for (const auto& s : type.states) {
      locals_[s.name] = k++;
      initial_.push_back(r.number("initial_" + s.name, s.initial));
    }
    for (const auto& p : type.params) {
      locals_[p.name] = k++;
      param_exprs_.push_back(r.expr(p.name, p.initial));
    }
    for (const auto& i : type.inputs) {
      locals_[i] = k++;
      input_exprs_.push_back(r.expr(i, 0.0));
    }
    n_locals_ = k;
    size = int(type.states.size());
    for (int i = 0; i < size; ++i) state_signals.push_back({osc.name + "." + type.states[i].name, i, 1});
    // An output that does not read the type's inputs is a function of its states: other blocks
    // read it at the integrator's state, like a state (held over the step, it lagged one step).
    int index = 0;
    for (const auto& [n, e] : type.outputs) {
      if (!reads_any(e, type.inputs)) computed_signals.push_back({osc.name + "." + n, index});
      ++index;
    }
  }

  void connect(Linker& link) override {
    auto local = [this](const std::string& n) -> std::optional<int> {
      auto it = locals_.find(n);
      return it == locals_.end() ? std::nullopt : std::optional<int>(it->second);
    };
    for (const auto& e : param_exprs_) params_.push_back(link.param(e, "parameter"));
    // An input bound to a signal is a Source, as the built-in kinds' inputs are: another
    // block's state is read from the state vector (exact coupling inside the network), any
    // other signal is held over the step. An input bound to an expression is evaluated.
    for (size_t k = 0; k < input_exprs_.size(); ++k) {
      const spec::Expr& e = input_exprs_[k];
      Input in;
      in.local = locals_.at(type_.inputs[k]);
      if (e.op == spec::Expr::Op::Signal) {
        in.source = link.scalar(e.name, e.span);
        in.is_source = true;
      } else {
        in.value = link.param(e, "input");
      }
      inputs_.push_back(std::move(in));
    }
    for (size_t i = 0; i < type_.rhs.size() && int(i) < size; ++i)
      rhs_.push_back(link.param(type_.rhs[i], "d " + type_.states[i].name + " / dt", local));
    for (int i = 0; i < size; ++i) state_out_.push_back(declare(link, *this, type_.states[i].name, 1, false));
    for (const auto& [n, e] : type_.outputs) {
      Output o;
      o.phase = n.find("phase") != std::string::npos;
      o.value = link.param(e, "output " + n, local);
      o.slot = declare(link, *this, n, 1, o.phase);
      if (o.phase) o.unwrap = unwraps_++;
      outputs_.push_back(std::move(o));
    }
  }
  void initial(double* y) const override { std::copy(initial_.begin(), initial_.end(), y + offset); }
  int rhs(const RhsEnv& e, double* ydot, std::string*) const override {
    double* l = locals(e);
    for (int i = 0; i < int(rhs_.size()); ++i) ydot[offset + i] = rhs_[i].value(e, l);
    return 0;
  }
  bool has_jacobian() const override { return true; }
  void jacobian(const RhsEnv& e, const JacobianSink& J) const override {
    double* l = locals(e);
    for (int i = 0; i < int(rhs_.size()); ++i)
      for (int j = 0; j < size; ++j) {
        double d = rhs_[i].derivative(e, l, j);
        if (d != 0.0) J.add(offset + i, offset + j, d);
      }
    // Inputs read from another block's state (or an output computed from it): d rhs / d input
    // times d input / dy.
    for (const Input& in : inputs_) {
      if (!in.is_source || !in.source.internal()) continue;
      for (int i = 0; i < int(rhs_.size()); ++i) in.source.add_jacobian(e, offset + i, rhs_[i].derivative(e, l, in.local), J);
    }
  }
  double computed_value(const RhsEnv& e, int index) const override {
    const Output& o = outputs_[index];
    double v = o.value.value(e, state_locals(e));
    // A phase is continued from its published (unwrapped) value at the step start.
    if (o.phase && e.signals && o.slot.valid()) v = unwrap_next(e.signals[o.slot.offset], v);
    return v;
  }
  void computed_jacobian(const RhsEnv& e, int index, int row, double scale, const JacobianSink& J) const override {
    const Output& o = outputs_[index];
    const double* l = state_locals(e);
    for (int j = 0; j < size; ++j) {
      const double d = o.value.derivative(e, l, j);
      if (d != 0.0) J.add(row, offset + j, scale * d);
    }
  }
  bool stiff() const override { return true; }
  int unwrap_count() const override { return unwraps_; }
  void publish(const RhsEnv& e, double* signals, double* unwrap) const override {
    double* l = locals(e);
    for (int i = 0; i < size; ++i) put(signals, state_out_[i], e.y[offset + i]);
    for (const Output& o : outputs_) {
      double v = o.value.value(e, l);
      if (o.phase) {
        double* u = unwrap + unwrap_offset + 2 * o.unwrap;   // [seen, last unwrapped]
        v = u[0] != 0.0 ? unwrap_next(u[1], v) : v;
        u[0] = 1.0;
        u[1] = v;
      }
      put(signals, o.slot, v);
    }
  }

 private:
  struct Output { Param value; engine::SignalSlot slot; bool phase = false; int unwrap = 0; };
  struct Input { Source source; Param value; bool is_source = false; int local = 0; };   // local: its index in the locals
  // Fills the locals [states, params, inputs] in a per-thread buffer.
  double* locals(const RhsEnv& e) const {
    thread_local std::vector<double> buf;
    buf.resize(n_locals_);
    int k = 0;
    for (int i = 0; i < size; ++i) buf[k++] = e.y[offset + i];
    for (const Param& p : params_) buf[k++] = p.value(e);
    for (const Input& in : inputs_) buf[k++] = in.is_source ? in.source.value(e) : in.value.value(e);
    return buf.data();
  }
  // The locals without the inputs (left 0), for outputs that do not read them; a buffer of its
  // own, as another block may evaluate this while its own locals are being filled.
  double* state_locals(const RhsEnv& e) const {
    thread_local std::vector<double> buf;
    buf.assign(n_locals_, 0.0);
    int k = 0;
    for (int i = 0; i < size; ++i) buf[k++] = e.y[offset + i];
    for (const Param& p : params_) buf[k++] = p.value(e);
    return buf.data();
  }
  static bool reads_any(const spec::Expr& e, const std::vector<std::string>& names) {
    if (e.op == spec::Expr::Op::Local && std::find(names.begin(), names.end(), e.name) != names.end()) return true;
    for (const auto& a : e.args)
      if (reads_any(a, names)) return true;
    return false;
  }
  spec::CustomType type_;
  std::map<std::string, int> locals_;
  int n_locals_ = 0, unwraps_ = 0;
  std::vector<double> initial_;
  std::vector<spec::Expr> param_exprs_, input_exprs_;
  std::vector<Param> params_, rhs_;
  std::vector<Input> inputs_;
  std::vector<engine::SignalSlot> state_out_;
  std::vector<Output> outputs_;
};

}  // namespace

std::unique_ptr<Block> make_custom_block(const spec::Oscillator& osc, const spec::CustomType& type,
                                         engine::BuildContext& ctx) {
  return std::make_unique<CustomBlock>(osc, type, ctx);
}

}  // namespace sp::network
