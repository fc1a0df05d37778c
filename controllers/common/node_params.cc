// Parameter reading for node factories; see node_params.h.
#include "controllers/common/node_params.h"

#include <cmath>

namespace sp::controllers {

const spec::Span& NodeParams::span(const std::string& key) const {
  const spec::Value* v = value(key);
  return v && v->span.valid() ? v->span : node_.span;
}

void NodeParams::error(const std::string& key, const std::string& message) {
  ok_ = false;
  const std::string about = wording_ == Wording::Keyed ? key + ": " + message : message;
  ctx_.error(span(key), node_.kind + " '" + node_.name + "': " + about);
}

double NodeParams::number(const std::string& key, double fallback) {
  const spec::Value* v = value(key);
  if (!v) return fallback;
  const bool keyed = wording_ == Wording::Keyed;
  if (!keyed && v->kind == spec::Value::Kind::Vector && v->numbers.size() == 1) return v->numbers[0];
  const std::string not_constant = keyed ? "must be a constant number" : "'" + key + "' must be a constant number";
  if (v->kind != spec::Value::Kind::Expr) {
    error(key, keyed ? "expected a number" : not_constant);
    return fallback;
  }
  const double x = v->number();
  if (!std::isfinite(x)) {
    error(key, not_constant);
    return fallback;
  }
  return x;
}

std::vector<double> NodeParams::numbers(const std::string& key, const std::vector<double>& fallback) {
  const spec::Value* v = value(key);
  if (!v) return fallback;
  if (v->kind == spec::Value::Kind::Vector || v->kind == spec::Value::Kind::Matrix) return v->numbers;
  if (v->kind == spec::Value::Kind::Expr && std::isfinite(v->number())) return {v->number()};
  error(key, "'" + key + "' must be a list of constant numbers");
  return fallback;
}

std::optional<std::array<double, 2>> NodeParams::diagonal2(const std::string& key) {
  const spec::Value* v = value(key);
  if (!v) return std::nullopt;
  const auto& x = v->numbers;
  if (v->rows == 2 && v->cols == 2 && x.size() == 4) return std::array<double, 2>{x[0], x[3]};
  if (x.size() == 2) return std::array<double, 2>{x[0], x[1]};
  error(key, "expected diag(q_phi, q_omega) or a 2-vector");
  return std::nullopt;
}

bool NodeParams::flag(const std::string& key, bool fallback) {
  const spec::Value* v = value(key);
  if (!v) return fallback;
  if (v->kind != spec::Value::Kind::Bool) {
    error(key, "expected true or false");
    return fallback;
  }
  return v->flag;
}

std::string NodeParams::text(const std::string& key, const std::string& fallback) {
  const spec::Value* v = value(key);
  if (!v) return fallback;
  if (v->kind == spec::Value::Kind::SignalList && v->list.size() == 1) return v->list[0];
  if (v->kind != spec::Value::Kind::String && v->kind != spec::Value::Kind::Signal) {
    error(key, "'" + key + "' must be a name or a string");
    return fallback;
  }
  return v->str;
}

std::string NodeParams::required_text(const std::string& key) {
  std::string s = text(key);
  if (s.empty() && ok_) error(key, "parameter '" + key + "' is required");
  return s;
}

std::string NodeParams::signal(const std::string& key) {
  const spec::Value* v = value(key);
  if (!v || v->str.empty()) {
    ctx_.error(node_.span, node_.kind + " '" + node_.name + "': missing parameter '" + key + "'");
    ok_ = false;
    return {};
  }
  return v->str;
}

std::string NodeParams::string(const std::string& key) const {
  const spec::Value* v = value(key);
  return v ? v->str : std::string();
}

}  // namespace sp::controllers
