// SHA-256 of a text, as lower-case hex: the scene's source file hashes (Scene::sources) and the
// run directory's manifest use the same function.
#pragma once

#include <string>

namespace sp::spec {

/// The SHA-256 digest of data in hex; empty if OpenSSL fails.
std::string sha256_hex(const std::string& data);

}  // namespace sp::spec
