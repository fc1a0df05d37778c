// Built-in schemas of the estimation area. Owned by that area; see dsl/spec/schema.h.
#include "dsl/spec/schema.h"

namespace sp::spec {

void register_estimation_schemas(SchemaRegistry& reg) { (void)reg; }

}  // namespace sp::spec
