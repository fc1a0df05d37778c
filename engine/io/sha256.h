// SHA-256 of files and strings (OpenSSL), for the manifest's scene-file hashes.
#pragma once

#include <string>

namespace sp::io {

/// Lower-case hex SHA-256 of `data`.
std::string sha256_hex(const std::string& data);
/// SHA-256 of a file's bytes; empty string if the file cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace sp::io
