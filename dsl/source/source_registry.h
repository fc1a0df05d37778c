// Process-wide registry of scene texts (files read and virtual texts), so that a span can be
// rendered with its source line long after loading.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sp::dsl {

/// A scene text with the offsets of its line starts.
struct SourceText {
  std::string path;
  std::string text;
  std::vector<size_t> line_starts;  ///< offset of each line's first byte
  /// The text of 1-based line `line`, without the newline; empty when out of range.
  std::string line(int line) const;
};

/// Registers (or replaces) the text known under `path`; returns the stored copy.
std::shared_ptr<const SourceText> register_source(const std::string& path, std::string text);
/// The text registered under `path`, or, failing that, the file read from disk.
std::shared_ptr<const SourceText> find_source(const std::string& path);

/// Reads a whole file; nullopt (with `error` set) when missing, unreadable or too large.
std::optional<std::string> read_file(const std::string& path, size_t max_bytes, std::string* error);

}  // namespace sp::dsl
