// Loading oscillator plugins (`stylephase run --plugin lib.so`): dlopen, ABI check, and the
// library's registration entry point. Errors are returned as text, never thrown.
#pragma once

#include <string>

namespace sp::plugin {

/// Loads `path` and registers its kinds; returns an empty string on success, otherwise a
/// message naming the file and what failed (not found, missing symbol, ABI mismatch).
std::string load_plugin(const std::string& path);

}  // namespace sp::plugin
