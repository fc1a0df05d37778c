// Stop rules and metrics are scalar expressions of signals: compiled once with the run's
// BuildContext (unknown signals become errors at their spans), evaluated every step.
#pragma once

#include <span>
#include <vector>

#include "engine/expr/expr.h"
#include "engine/run/build_context.h"

namespace sp::run {

/// Compiles `e`, requesting every signal it reads as a size-1 input of `ctx`.
expr::CompiledExpr compile_scalar(const spec::Expr& e, RunBuildContext& ctx);

/// Evaluates `e` at time t; `latches` holds its event states (latch_count() entries).
double eval_scalar(const expr::CompiledExpr& e, double t, std::span<const double> signals,
                   const std::vector<engine::SignalSlot>& inputs, const double* latches = nullptr);

}  // namespace sp::run
