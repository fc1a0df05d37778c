// Built-in schemas of the pattern area. Owned by that area; see dsl/spec/schema.h and
// docs/learning.md.
#include "dsl/spec/schema.h"

namespace sp::spec {
namespace {

ParamSchema param(std::string name, Value::Kind kind, bool required, std::string doc) {
  return make_param(std::move(name), kind, Dim{}, required, std::move(doc));
}

}  // namespace

void register_pattern_schemas(SchemaRegistry& reg) {
  NodeSchema model;
  model.kind = "pattern_model";
  model.category = Node::Category::Model;
  model.doc = "A learned style-phase observation model (a file written by `stylephase learn`).";
  model.params = {param("file", Value::Kind::String, true,
                        "model file, relative to the scene file that names it"),
                  param("channels", Value::Kind::String, false,
                        "only the channels named so (prefix of 'prefix[i]'), e.g. the measured angles of a model learned on targets and angles")};
  reg.add(std::move(model));

  NodeSchema pg;
  pg.kind = "pattern";
  pg.category = Node::Category::Controller;
  pg.doc = "Adaptive pattern generator y = g(phi, w) = sum_j w_j f_j(phi) (paper Eq. 2).";
  ParamSchema exact = param("exact", Value::Kind::Bool, false,
                            "evaluate the GP bases exactly instead of the fast table");
  exact.fallback = Value::boolean(false);
  // The learned model's phase origin is where alignment put it, not the origin of the
  // oscillator that drives the pattern: the offset maps one onto the other.
  ParamSchema offset = param("phase_offset", Value::Kind::Expr, false,
                             "added to the phase input before evaluating the model [rad]");
  offset.fallback = Value{};
  pg.params = {
      param("model", Value::Kind::String, true, "name of a pattern_model node"),
      param("phase", Value::Kind::Signal, true, "phase signal phi [rad], e.g. pg.phase"),
      param("style", Value::Kind::Signal, true, "style vector signal w (size J of the model)"),
      param("rate", Value::Kind::Signal, false,
            "phase velocity dphi/dt [1/s]; when given, ydot = dF/dphi w dphi/dt, else ydot = 0"),
      exact,
      offset,
  };
  pg.outputs = {{"y", -1, "joint-angle references [rad], size D of the model"},
                {"ydot", -1, "their time derivatives [rad/s], size D"}};
  reg.add(std::move(pg));
}

}  // namespace sp::spec
