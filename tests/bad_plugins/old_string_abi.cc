// A plugin compiled with -D_GLIBCXX_USE_CXX11_ABI=0 (tests/CMakeLists.txt): its std::string
// has the old layout. The loader must refuse it by name before registering anything (with
// version 1 of the interface, registration aborted in free() without a message).
#include "engine/plugin/oscillator_plugin.h"

extern "C" int stylephase_plugin_abi() { return sp::plugin::kOscillatorPluginAbi; }
extern "C" void stylephase_plugin_register(sp::plugin::PluginHost*) { __builtin_trap(); }
