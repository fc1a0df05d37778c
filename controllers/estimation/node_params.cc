// Parameter reading for estimator node factories; see node_params.h.
#include "controllers/estimation/node_params.h"

#include <cmath>

#include "controllers/pattern/pattern_node.h"

namespace sp::estimation {

void NodeParams::fail(const std::string& key, const std::string& message) {
  const spec::Value* v = n_.param(key);
  ctx_.error(v && v->span.valid() ? v->span : n_.span, n_.kind + " '" + n_.name + "': " + key + ": " + message);
  ok_ = false;
}

double NodeParams::number(const std::string& key, double fallback) {
  const spec::Value* v = n_.param(key);
  if (!v) return fallback;
  if (v->kind != spec::Value::Kind::Expr) {
    fail(key, "expected a number");
    return fallback;
  }
  double x = v->number();
  if (!std::isfinite(x)) {
    fail(key, "must be a constant number");
    return fallback;
  }
  return x;
}

bool NodeParams::flag(const std::string& key, bool fallback) {
  const spec::Value* v = n_.param(key);
  if (!v) return fallback;
  if (v->kind != spec::Value::Kind::Bool) {
    fail(key, "expected true or false");
    return fallback;
  }
  return v->flag;
}

std::string NodeParams::signal(const std::string& key) {
  const spec::Value* v = n_.param(key);
  if (!v || v->str.empty()) {
    ctx_.error(n_.span, n_.kind + " '" + n_.name + "': missing parameter '" + key + "'");
    ok_ = false;
    return {};
  }
  return v->str;
}

std::string NodeParams::string(const std::string& key) {
  const spec::Value* v = n_.param(key);
  return v ? v->str : std::string();
}

std::optional<std::array<double, 2>> NodeParams::diagonal2(const std::string& key) {
  const spec::Value* v = n_.param(key);
  if (!v) return std::nullopt;
  const auto& x = v->numbers;
  if (v->rows == 2 && v->cols == 2 && x.size() == 4) return std::array<double, 2>{x[0], x[3]};
  if (x.size() == 2) return std::array<double, 2>{x[0], x[1]};
  fail(key, "expected diag(q_phi, q_omega) or a 2-vector");
  return std::nullopt;
}

std::shared_ptr<const pattern::ObservationModel> NodeParams::model(const std::string& key) {
  std::string name = signal(key);
  if (name.empty()) return nullptr;
  const spec::Value* v = n_.param(key);
  auto m = pattern::model_of_scene_node(name, v->span.valid() ? v->span : n_.span, ctx_);
  if (!m) ok_ = false;
  return m;
}

}  // namespace sp::estimation
