// Built-in schemas of the network area. Owned by that area; see dsl/spec/schema.h.
#include "dsl/spec/schema.h"

namespace sp::spec {

void register_network_schemas(SchemaRegistry& reg) { (void)reg; }

}  // namespace sp::spec
