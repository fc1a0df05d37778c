// A plugin whose registration entry point is misspelt (tests/network/plugin_test.cc): the
// loader must name that symbol only, not the ABI symbol it does export.
#include "engine/plugin/oscillator_plugin.h"

extern "C" int stylephase_plugin_abi() { return sp::plugin::kOscillatorPluginAbi; }
extern "C" void stylephase_plugin_regster(sp::plugin::PluginHost*) {}
