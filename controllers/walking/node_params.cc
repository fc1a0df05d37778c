#include "controllers/walking/node_params.h"

#include <cmath>

namespace sp::walking {

const spec::Span& NodeParams::span(const std::string& key) const {
  const spec::Value* v = node_.param(key);
  return v && v->span.valid() ? v->span : node_.span;
}

void NodeParams::error(const std::string& key, const std::string& message) {
  ok_ = false;
  ctx_.error(span(key), node_.kind + " '" + node_.name + "': " + message);
}

double NodeParams::number(const std::string& key, double fallback) {
  const spec::Value* v = node_.param(key);
  if (!v) return fallback;
  if (v->kind == spec::Value::Kind::Vector && v->numbers.size() == 1) return v->numbers[0];
  if (v->kind != spec::Value::Kind::Expr || !std::isfinite(v->number())) {
    error(key, "'" + key + "' must be a constant number");
    return fallback;
  }
  return v->number();
}

std::string NodeParams::text(const std::string& key, const std::string& fallback) {
  const spec::Value* v = node_.param(key);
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

std::vector<double> NodeParams::numbers(const std::string& key, const std::vector<double>& fallback) {
  const spec::Value* v = node_.param(key);
  if (!v) return fallback;
  if (v->kind == spec::Value::Kind::Vector || v->kind == spec::Value::Kind::Matrix) return v->numbers;
  if (v->kind == spec::Value::Kind::Expr && std::isfinite(v->number())) return {v->number()};
  error(key, "'" + key + "' must be a list of constant numbers");
  return fallback;
}

bool body_joints(NodeParams& p, const std::string& key, BodyJoints* out) {
  const std::string name = p.required_text(key);
  if (name.empty()) return false;
  const spec::Body* b = p.ctx().scene().find_body(name);
  if (!b) {
    p.error(key, "no body named '" + name + "'");
    return false;
  }
  *out = BodyJoints{};
  for (size_t i = 1; i < b->links.size(); ++i) {
    const spec::Joint& j = b->links[i].joint;
    if (j.type != spec::Joint::Type::Revolute && j.type != spec::Joint::Type::Prismatic) continue;
    out->names.push_back(j.name.empty() ? b->links[i].name : j.name);
    out->initial.push_back(j.initial);
  }
  if (out->names.empty()) {
    p.error(key, "body '" + name + "' has no revolute or prismatic joints");
    return false;
  }
  return true;
}

}  // namespace sp::walking
