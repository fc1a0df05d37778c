// SHA-256 of files and strings (OpenSSL), for the manifest's scene-file hashes.
#pragma once

#include <string>

#include "dsl/spec/sha256.h"

namespace sp::io {

using spec::sha256_hex;  ///< lower-case hex SHA-256 of a string (shared with the front end)
/// SHA-256 of a file's bytes; empty string if the file cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace sp::io
