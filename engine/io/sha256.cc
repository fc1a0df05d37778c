#include "engine/io/sha256.h"

#include "engine/io/atomic_file.h"

namespace sp::io {

std::string sha256_file(const std::string& path) {
  std::string content, err;
  if (!read_file(path, &content, &err)) return {};
  return sha256_hex(content);
}

}  // namespace sp::io
