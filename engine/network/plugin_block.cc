// An oscillator whose kind a loaded C++ plugin registered (engine/plugin/oscillator_plugin.h).
// Parameters are read in schema order (required, bounds and defaults checked here too, with
// the parameter's source location); inputs are the instance's `input` lines.
#include <cmath>

#include "engine/network/kinds.h"
#include "engine/network/params.h"
#include "engine/plugin/oscillator_plugin.h"

namespace sp::network {
namespace {

class PluginBlock : public Block {
 public:
  PluginBlock(const spec::Oscillator& osc, const plugin::OscillatorKind& kind, engine::BuildContext& ctx)
      : kind_(kind), schema_(kind.schema()), inputs_spec_(osc.inputs) {
    ParamReader r(osc, ctx);
    std::vector<std::string> known;
    for (const auto& p : schema_.params) {
      known.push_back(p.name);
      double fallback = p.fallback ? p.fallback->number() : 0.0;
      if (p.required && !r.has(p.name))
        ctx.error(osc.span, "oscillator '" + osc.name + "' (" + osc.kind + ") needs parameter '" + p.name + "'");
      spec::Expr e = r.expr(p.name, fallback);
      if (e.is_const()) {
        if (p.min && e.value < *p.min) r.error(p.name, "'" + p.name + "' must be >= " + std::to_string(*p.min));
        if (p.max && e.value > *p.max) r.error(p.name, "'" + p.name + "' must be <= " + std::to_string(*p.max));
      } else if (!p.allow_time_varying) {
        r.error(p.name, "'" + p.name + "' must be a constant");
      }
      exprs_.push_back(e);
      initial_params_.push_back(e.is_const() ? e.value : fallback);
    }
    r.reject_unknown(known);
    size = kind.state_size(initial_params_);
    if (size < 0) {
      ctx.error(osc.span, "oscillator '" + osc.name + "': plugin kind '" + osc.kind + "' refused these parameters");
      size = 0;
    }
    for (const auto& [out, element] : kind.state_outputs()) {
      if (element < 0 || element >= size) {
        ctx.error(osc.span, "plugin kind '" + osc.kind + "' maps output '" + out + "' to state " +
                                std::to_string(element) + " of " + std::to_string(size));
        continue;
      }
      state_signals.push_back({osc.name + "." + out, element, 1});
    }
  }

  void connect(Linker& link) override {
    for (size_t i = 0; i < exprs_.size(); ++i) params_.push_back(link.param(exprs_[i], schema_.params[i].name));
    for (const auto& in : inputs_spec_) {
      sources_.push_back(link.scalar(in.signal, in.span));
      gains_.push_back(link.param(in.gain, "gain of input '" + in.signal + "'"));
      offsets_.push_back(link.param(in.offset, "offset of input '" + in.signal + "'"));
    }
    for (size_t i = 0; i < schema_.outputs.size(); ++i)
      out_.push_back(declare(link, *this, schema_.outputs[i].name, 1, kind_.output_is_phase(int(i))));
  }
  void initial(double* y) const override { kind_.initial_state(initial_params_, {y + offset, size_t(size)}); }
  int rhs(const RhsEnv& e, double* ydot, std::string* error) const override {
    Buffers& b = fill(e);
    int code = kind_.rhs(b.call, {ydot + offset, size_t(size)});
    if (code != 0) {
      *error = "plugin right-hand side returned " + std::to_string(code);
      return code;
    }
    // A NaN or infinite derivative is fatal, named: it would otherwise fill every later
    // output with NaN while the run "completes".
    for (int i = 0; i < size; ++i)
      if (!std::isfinite(ydot[offset + i])) {
        *error = "plugin kind '" + schema_.kind + "' returned a non-finite derivative (" + std::to_string(ydot[offset + i]) +
                 ") for state " + std::to_string(i) + " at t = " + std::to_string(e.t) + " s";
        return -1;
      }
    return 0;
  }
  bool has_jacobian() const override { return kind_.has_jacobian(); }
  void jacobian(const RhsEnv& e, const JacobianSink& J) const override {
    Buffers& b = fill(e);
    b.jac.assign(size_t(size) * size, 0.0);
    if (kind_.jacobian(b.call, b.jac) != 0) return;
    for (int i = 0; i < size; ++i)
      for (int j = 0; j < size; ++j) J.add(offset + i, offset + j, b.jac[size_t(i) * size + j]);
  }
  bool stiff() const override { return true; }
  void publish(const RhsEnv& e, double* signals, double*) const override {
    Buffers& b = fill(e);
    b.out.assign(out_.size(), 0.0);
    kind_.outputs(b.call, b.out);
    for (size_t i = 0; i < out_.size(); ++i) put(signals, out_[i], b.out[i]);
  }

 private:
  struct Buffers {
    std::vector<double> params, inputs, gains, offsets, jac, out;
    plugin::OscillatorCall call;
  };
  Buffers& fill(const RhsEnv& e) const {
    thread_local Buffers b;
    b.params.resize(params_.size());
    for (size_t i = 0; i < params_.size(); ++i) b.params[i] = params_[i].value(e);
    b.inputs.resize(sources_.size());
    b.gains.resize(sources_.size());
    b.offsets.resize(sources_.size());
    for (size_t i = 0; i < sources_.size(); ++i) {
      b.inputs[i] = sources_[i].value(e);
      b.gains[i] = gains_[i].value(e);
      b.offsets[i] = offsets_[i].value(e);
    }
    b.call = plugin::OscillatorCall{e.t, {e.y + offset, size_t(size)}, b.params, b.inputs, b.gains, b.offsets};
    return b;
  }
  const plugin::OscillatorKind& kind_;
  spec::NodeSchema schema_;
  std::vector<spec::OscInput> inputs_spec_;
  std::vector<spec::Expr> exprs_;
  std::vector<double> initial_params_;
  std::vector<Param> params_, gains_, offsets_;
  std::vector<Source> sources_;
  std::vector<engine::SignalSlot> out_;
};

}  // namespace

std::unique_ptr<Block> make_plugin_block(const spec::Oscillator& osc, engine::BuildContext& ctx) {
  const plugin::OscillatorKind* k = plugin::oscillator_plugins().find(osc.kind);
  if (!k) return nullptr;
  return std::make_unique<PluginBlock>(osc, *k, ctx);
}

}  // namespace sp::network
