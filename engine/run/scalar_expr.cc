#include "engine/run/scalar_expr.h"

namespace sp::run {

expr::CompiledExpr compile_scalar(const spec::Expr& e, RunBuildContext& ctx) {
  expr::Names names;
  names.signal = [&ctx](const std::string& name, const spec::Span& span) -> std::optional<engine::InputId> {
    return ctx.input(name, 1, span);
  };
  names.local = [](const std::string&) -> std::optional<int> { return std::nullopt; };
  return expr::compile(e, names, [&ctx](const spec::Span& s, const std::string& m) { ctx.error(s, m); });
}

double eval_scalar(const expr::CompiledExpr& e, double t, std::span<const double> signals,
                   const std::vector<engine::SignalSlot>& inputs, const double* latches) {
  expr::Env env;
  env.t = t;
  env.signals = signals.data();
  env.inputs = inputs.data();
  env.latches = latches;
  return e.eval(env);
}

}  // namespace sp::run
