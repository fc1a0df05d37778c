#include "engine/plugin/plugin_loader.h"

#include <dlfcn.h>

#include <set>

#include "engine/plugin/oscillator_plugin.h"

namespace sp::plugin {

void OscillatorPlugins::add_oscillator(std::unique_ptr<OscillatorKind> kind) {
  if (!kind) return;
  spec::NodeSchema s = kind->schema();
  s.oscillator = true;
  s.from_plugin = true;
  std::string name = s.kind;
  spec::schemas().add(std::move(s));
  for (auto& [k, existing] : kinds_)
    if (k == name) {
      existing = std::move(kind);
      return;
    }
  kinds_.emplace_back(name, std::move(kind));
}

const OscillatorKind* OscillatorPlugins::find(const std::string& kind) const {
  for (const auto& [k, p] : kinds_)
    if (k == kind) return p.get();
  return nullptr;
}

std::vector<std::string> OscillatorPlugins::kinds() const {
  std::vector<std::string> out;
  for (const auto& [k, _] : kinds_) out.push_back(k);
  return out;
}

OscillatorPlugins& oscillator_plugins() {
  static OscillatorPlugins* reg = new OscillatorPlugins;   // outlives plugin kinds' users
  return *reg;
}

std::string load_plugin(const std::string& path) {
  static std::set<std::string> loaded;
  if (loaded.count(path)) return {};
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char* e = dlerror();
    std::string msg = "cannot load plugin '" + path + "': " + (e ? e : "unknown error");
    // dlopen reads a name without '/' as a library name, not as a file in the current directory.
    if (path.find('/') == std::string::npos)
      msg += " (a name without '/' is searched for only on the library path: LD_LIBRARY_PATH, the runpath, "
             "/etc/ld.so.cache, /lib and /usr/lib, not in the current directory; write ./" + path + " for a file here)";
    return msg;
  }
  using AbiFn = int (*)();
  using RegisterFn = void (*)(PluginHost*);
  auto abi = reinterpret_cast<AbiFn>(dlsym(h, "stylephase_plugin_abi"));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(h, "stylephase_plugin_register"));
  if (!abi || !reg) {
    dlclose(h);
    // Name only what is missing: a misspelt registration symbol is not a missing ABI symbol.
    std::string missing = !abi && !reg ? "stylephase_plugin_abi and stylephase_plugin_register"
                          : !abi       ? "stylephase_plugin_abi"
                                       : "stylephase_plugin_register";
    return "plugin '" + path + "' does not export " + missing +
           " (declare " + (!abi && !reg ? "them" : "it") + " extern \"C\", spelt exactly so; see "
           "engine/plugin/oscillator_plugin.h)";
  }
  if (int v = abi(); v != kOscillatorPluginAbi) {
    dlclose(h);
    if (v / 2 == kOscillatorPluginVersion)   // the same interface, the other std::string layout
      return "plugin '" + path + "' was compiled with _GLIBCXX_USE_CXX11_ABI=" + std::to_string(v % 2) +
             ", this stylephase with _GLIBCXX_USE_CXX11_ABI=" + std::to_string(kOscillatorPluginAbi % 2) +
             ": their std::string layouts differ; rebuild the plugin without -D_GLIBCXX_USE_CXX11_ABI=" +
             std::to_string(v % 2) + " (docs/plugins.md)";
    return "plugin '" + path + "' was built for plugin ABI " + std::to_string(v) + " (interface version " +
           std::to_string(v / 2) + "), this stylephase has ABI " + std::to_string(kOscillatorPluginAbi) +
           " (version " + std::to_string(kOscillatorPluginVersion) + "); rebuild it against this version's headers";
  }
  reg(&oscillator_plugins());   // the library stays loaded: its kinds are in use
  loaded.insert(path);
  return {};
}

}  // namespace sp::plugin
