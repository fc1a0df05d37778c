// Result files are written under a temporary name and renamed when complete, so a reader
// never sees a half-written file under its final name.
#pragma once

#include <string>

namespace sp::io {

/// Writes `content` to `path` atomically (temporary file in the same folder, flush, rename).
/// Returns false and sets *error (naming the file) on failure.
bool write_file_atomic(const std::string& path, const std::string& content, std::string* error);

/// Creates `dir` and its parents; false and *error on failure.
bool make_dirs(const std::string& dir, std::string* error);

/// Reads a whole file; false and *error (naming the file) on failure.
bool read_file(const std::string& path, std::string* content, std::string* error);

}  // namespace sp::io
