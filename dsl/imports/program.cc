#include "dsl/imports/program.h"

#include <filesystem>

#include "dsl/parse/parser.h"
#include "dsl/spec/sha256.h"
#include "dsl/source/source_registry.h"

namespace sp::dsl {

namespace fs = std::filesystem;

namespace {

std::string canonical_key(const std::string& path) {
  std::error_code ec;
  auto p = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::path(path).lexically_normal().string() : p.string();
}

class Loader {
 public:
  Loader(const ImportLimits& limits, Diagnostics& diags) : limits_(limits), diags_(diags) {}

  void add_text(std::string text, const std::string& path, const std::string& key) {
    register_source(path, text);
    prog_.sources.push_back({path, spec::sha256_hex(text)});
    size_t errors_before = diags_.size();
    auto file = std::make_unique<ast::File>(parse_file(text, path, diags_, ParseOptions{limits_.max_depth}));
    bool clean = diags_.size() == errors_before;  // imports of a broken file are not followed
    ast::File* f = file.get();
    prog_.files.push_back(std::move(file));
    seen_.push_back(key);
    stack_.push_back({key, path});
    for (const auto& s : f->stmts) {
      if (s.kind != ast::Stmt::Kind::Import) {
        prog_.top.push_back(&s);
        continue;
      }
      if (clean) import(s, path);
      if (diags_.full()) break;
    }
    stack_.pop_back();
  }

  Program take() { return std::move(prog_); }

 private:
  void import(const ast::Stmt& s, const std::string& from) {
    const std::string& rel = s.value->text;
    fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(from).parent_path() / rel;
    std::string path = p.lexically_normal().string();
    std::string key = canonical_key(path);
    for (size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i].first != key) continue;
      std::string chain;
      for (size_t j = i; j < stack_.size(); ++j) chain += stack_[j].second + " -> ";
      diags_.error(s.span, "import cycle: " + chain + path);
      return;
    }
    for (const auto& k : seen_)
      if (k == key) return;  // already imported elsewhere: definitions are shared
    if (static_cast<int>(stack_.size()) > limits_.max_import_depth) {
      diags_.error(s.span, "imports nested too deeply (limit " + std::to_string(limits_.max_import_depth) + ")");
      return;
    }
    std::string err;
    auto text = read_file(path, limits_.max_file_bytes, &err);
    if (!text) {
      diags_.error(s.value->span, err);
      return;
    }
    add_text(std::move(*text), path, key);
  }

  ImportLimits limits_;
  Diagnostics& diags_;
  Program prog_;
  std::vector<std::string> seen_;
  std::vector<std::pair<std::string, std::string>> stack_;  // (key, path) of files being loaded
};

}  // namespace

Program load_program(const std::string& path, const ImportLimits& limits, Diagnostics& diags) {
  Loader loader(limits, diags);
  std::string err;
  auto text = read_file(path, limits.max_file_bytes, &err);
  if (!text) {
    diags.error(spec::Span{path, 0, 0, 0, 0}, err);
    return {};
  }
  loader.add_text(std::move(*text), path, canonical_key(path));
  return loader.take();
}

Program load_program_text(const std::string& text, const std::string& virtual_path,
                          const ImportLimits& limits, Diagnostics& diags) {
  Loader loader(limits, diags);
  if (text.size() > limits.max_file_bytes) {
    diags.error(spec::Span{virtual_path, 0, 0, 0, 0},
                "'" + virtual_path + "' is too large (limit " + std::to_string(limits.max_file_bytes) + " bytes)");
    return {};
  }
  loader.add_text(text, virtual_path, canonical_key(virtual_path));
  return loader.take();
}

}  // namespace sp::dsl
