#include "dsl/source/source_registry.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <sys/stat.h>

namespace sp::dsl {

namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::shared_ptr<const SourceText>>& registry() {
  static auto* r = new std::map<std::string, std::shared_ptr<const SourceText>>;
  return *r;
}
}  // namespace

std::string SourceText::line(int l) const {
  if (l < 1 || static_cast<size_t>(l) > line_starts.size()) return {};
  size_t b = line_starts[l - 1];
  size_t e = text.find('\n', b);
  if (e == std::string::npos) e = text.size();
  if (e > b && text[e - 1] == '\r') --e;
  return text.substr(b, e - b);
}

std::shared_ptr<const SourceText> register_source(const std::string& path, std::string text) {
  auto s = std::make_shared<SourceText>();
  s->path = path;
  s->text = std::move(text);
  s->line_starts.push_back(0);
  for (size_t i = 0; i < s->text.size(); ++i)
    if (s->text[i] == '\n') s->line_starts.push_back(i + 1);
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[path] = s;
  return s;
}

std::shared_ptr<const SourceText> find_source(const std::string& path) {
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    auto it = registry().find(path);
    if (it != registry().end()) return it->second;
  }
  std::string err;
  auto text = read_file(path, size_t(64) << 20, &err);
  if (!text) return nullptr;
  return register_source(path, std::move(*text));
}

std::optional<std::string> read_file(const std::string& path, size_t max_bytes, std::string* error) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    *error = std::string("cannot open '") + path + "': " + std::strerror(errno);
    return std::nullopt;
  }
  if (S_ISDIR(st.st_mode)) {
    *error = "'" + path + "' is a directory, not a scene file";
    return std::nullopt;
  }
  if (static_cast<size_t>(st.st_size) > max_bytes) {
    *error = "'" + path + "' is too large (" + std::to_string(st.st_size) + " bytes; limit " +
             std::to_string(max_bytes) + ")";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = std::string("cannot open '") + path + "': " + std::strerror(errno);
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() > max_bytes) {
    *error = "'" + path + "' is too large (limit " + std::to_string(max_bytes) + " bytes)";
    return std::nullopt;
  }
  return s;
}

}  // namespace sp::dsl
