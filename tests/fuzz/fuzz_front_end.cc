// libFuzzer target for the whole front end: lexer, parser, checker (with overrides taken
// from the input's first line) and formatter. Any crash, hang, sanitizer report or
// exception escaping is a bug; so is a formatted text that does not format to itself.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "dsl/fmt/format.h"
#include "dsl/load.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  sp::dsl::LoadOptions o;
  o.max_expansions = 20000;
  // A first line "#set NAME=VALUE" becomes a command-line override.
  if (text.rfind("#set ", 0) == 0) {
    size_t nl = text.find('\n');
    std::string line = text.substr(5, nl == std::string::npos ? std::string::npos : nl - 5);
    size_t eq = line.find('=');
    if (eq != std::string::npos && eq > 0) o.overrides.emplace_back(line.substr(0, eq), line.substr(eq + 1));
  }
  sp::dsl::LoadResult r = sp::dsl::load_scene_text(text, "fuzz.sps", o);
  if (r.ok() != r.diagnostics.empty()) std::abort();
  (void)r.rendered();
  sp::dsl::Diagnostics d;
  auto once = sp::dsl::format_scene(text, "fuzz.sps", d);
  if (once) {
    sp::dsl::Diagnostics d2;
    auto twice = sp::dsl::format_scene(*once, "fuzz_fmt.sps", d2);
    if (!twice || *twice != *once) std::abort();  // formatting must be idempotent
  }
  return 0;
}
