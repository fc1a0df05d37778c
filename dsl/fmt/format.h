// Canonical formatting of scene text: one statement per line, two-space indentation of
// blocks, normalized spacing; comments, blank-line separation and the line breaks inside
// lists are kept. Idempotent: formatting formatted text changes nothing.
#pragma once

#include <optional>
#include <string>

#include "dsl/source/diagnostics.h"

namespace sp::dsl {

/// The formatted text, or nullopt when the text has syntax errors (reported to `diags`).
std::optional<std::string> format_scene(const std::string& text, const std::string& path, Diagnostics& diags);

}  // namespace sp::dsl
