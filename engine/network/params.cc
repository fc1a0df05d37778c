#include "engine/network/params.h"

#include <algorithm>

namespace sp::network {

const spec::Value* ParamReader::find(const std::string& key) const {
  auto it = osc_.params.find(key);
  return it == osc_.params.end() ? nullptr : &it->second;
}

void ParamReader::error(const std::string& key, const std::string& message) const {
  const spec::Value* v = find(key);
  ctx_.error(v && v->span.valid() ? v->span : osc_.span,
             "oscillator '" + osc_.name + "': " + message);
}

double ParamReader::number(const std::string& key, double fallback) const {
  const spec::Value* v = find(key);
  if (!v) return fallback;
  if (v->kind == spec::Value::Kind::Vector && v->numbers.size() == 1) return v->numbers[0];
  if (v->kind != spec::Value::Kind::Expr || !v->expr.is_const()) {
    error(key, "'" + key + "' must be a constant number");
    return fallback;
  }
  return v->expr.value;
}

spec::Expr ParamReader::expr(const std::string& key, double fallback) const {
  const spec::Value* v = find(key);
  if (!v) return spec::Expr::constant(fallback, osc_.span);
  if (v->kind == spec::Value::Kind::Vector && v->numbers.size() == 1)
    return spec::Expr::constant(v->numbers[0], v->span);
  if (v->kind == spec::Value::Kind::Signal) {
    spec::Expr e;
    e.op = spec::Expr::Op::Signal;
    e.name = v->str;
    e.span = v->span;
    return e;
  }
  if (v->kind != spec::Value::Kind::Expr) {
    error(key, "'" + key + "' must be a scalar expression");
    return spec::Expr::constant(fallback, osc_.span);
  }
  return v->expr;
}

std::vector<double> ParamReader::vector(const std::string& key, int n) const {
  const spec::Value* v = find(key);
  if (!v) return {};
  if (v->kind == spec::Value::Kind::Expr && v->expr.is_const())
    return std::vector<double>(std::max(n, 1), v->expr.value);
  if (v->kind != spec::Value::Kind::Vector) {
    error(key, "'" + key + "' must be a vector of numbers");
    return {};
  }
  if (n >= 0 && int(v->numbers.size()) != n) {
    error(key, "'" + key + "' has " + std::to_string(v->numbers.size()) + " elements, expected " +
                   std::to_string(n));
    return {};
  }
  return v->numbers;
}

std::vector<double> ParamReader::matrix(const std::string& key, int rows, int cols) const {
  const spec::Value* v = find(key);
  if (!v) return {};
  bool ok = v->kind == spec::Value::Kind::Matrix || v->kind == spec::Value::Kind::Vector;
  int r = v->kind == spec::Value::Kind::Matrix ? v->rows : 1;
  int c = v->kind == spec::Value::Kind::Matrix ? v->cols : int(v->numbers.size());
  if (!ok || int(v->numbers.size()) != rows * cols || (v->kind == spec::Value::Kind::Matrix &&
                                                       (r != rows || c != cols))) {
    error(key, "'" + key + "' must be a " + std::to_string(rows) + "x" + std::to_string(cols) +
                   " matrix, got " + std::to_string(r) + "x" + std::to_string(c));
    return {};
  }
  return v->numbers;
}

std::string ParamReader::signal(const std::string& key) const {
  const spec::Value* v = find(key);
  if (!v) return {};
  if (v->kind == spec::Value::Kind::Signal || v->kind == spec::Value::Kind::String) return v->str;
  if (v->kind == spec::Value::Kind::Expr && v->expr.op == spec::Expr::Op::Signal) return v->expr.name;
  error(key, "'" + key + "' must name a signal");
  return {};
}

void ParamReader::reject_unknown(const std::vector<std::string>& known) const {
  for (const auto& [k, v] : osc_.params)
    if (std::find(known.begin(), known.end(), k) == known.end())
      error(k, "unknown parameter '" + k + "' for kind '" + osc_.kind + "'");
}

}  // namespace sp::network
