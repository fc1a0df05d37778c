// A loaded scene: the main file and every imported file, parsed, with the top-level
// statements in order (an import's statements replace the import statement).
#pragma once

#include <memory>
#include <vector>

#include "dsl/parse/ast.h"
#include "dsl/source/diagnostics.h"
#include "dsl/spec/scene.h"

namespace sp::dsl {

struct Program {
  std::vector<std::unique_ptr<ast::File>> files;  ///< main file first
  std::vector<const ast::Stmt*> top;              ///< top-level statements, imports expanded
  std::vector<spec::SourceFile> sources;          ///< path and SHA-256 of each file
};

struct ImportLimits {
  size_t max_file_bytes = size_t(16) << 20;
  int max_import_depth = 16;
  int max_depth = 200;
};

/// Reads and parses `path` and, recursively, its imports (relative to the importing file);
/// reports missing files, cycles and limits.
Program load_program(const std::string& path, const ImportLimits& limits, Diagnostics& diags);
/// The same for an in-memory main text known as `virtual_path` (imports still read files).
Program load_program_text(const std::string& text, const std::string& virtual_path,
                          const ImportLimits& limits, Diagnostics& diags);

}  // namespace sp::dsl
