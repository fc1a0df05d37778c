// Result files are written under a temporary name and renamed when complete, so a reader
// never sees a half-written file under its final name. A SIGTERM, SIGINT or SIGHUP that ends
// the program during a write removes the temporary file (when the program has not installed
// its own handler for that signal), so none is left behind.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace sp::io {

/// Writes `content` to `path` atomically (temporary file in the same folder, flush, rename).
/// Returns false and sets *error (naming the file) on failure.
bool write_file_atomic(const std::string& path, const std::string& content, std::string* error);

/// As above, but the content is produced by `write` on the open temporary file, so a large
/// output need not be held in memory. `write` returns false on failure (it may set *error;
/// otherwise the message says the write failed).
bool write_file_atomic(const std::string& path, const std::function<bool(std::FILE*)>& write,
                       std::string* error);

/// True when `a` and `b` name the same existing file: the same device and inode after
/// following symlinks, so relative spellings, symlinks and hard links all count.
bool same_file(const std::string& a, const std::string& b);

/// The first of `inputs` that is the same file as `output` (same_file), a folder counting
/// by every regular file directly in it; "" if none. Commands refuse such an -o, which would
/// replace an input with their output.
std::string input_named_by(const std::string& output, const std::vector<std::string>& inputs);

/// Creates `dir` and its parents; false and *error on failure.
bool make_dirs(const std::string& dir, std::string* error);

/// Reads a whole file; false and *error (naming the file) on failure.
bool read_file(const std::string& path, std::string* content, std::string* error);

}  // namespace sp::io
