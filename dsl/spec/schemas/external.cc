// The external input: a signal set from outside the run between steps (the Python module's
// Simulation.set_input, docs/python.md). A run that nobody steps from outside holds `initial`.
#include "dsl/spec/schema.h"

namespace sp::spec {

void register_external_schemas(SchemaRegistry& reg) {
  NodeSchema s;
  s.kind = "external_input";
  s.category = Node::Category::Controller;
  s.doc = "a value set from outside between steps (Python: Simulation.set_input); holds `initial` otherwise. "
          "Values in SI units, written without a unit";
  // The value's size is the length of `initial` (no separate size to disagree with it).
  s.params = {make_param("initial", Value::Kind::Vector, dims::none, false,
                         "the value until it is set, one number per element (default [0]: one element)")};
  s.outputs = {{"value", -1, "the value last set (or `initial`)"}};
  reg.add(s);
}

}  // namespace sp::spec
