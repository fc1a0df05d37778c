# An oscillator kind implemented in C++ as a plugin: built against the stylephase headers
# only (engine/plugin/oscillator_plugin.h); loaded by `stylephase run --plugin <this .so>`.
add_library(sp_custom_oscillator MODULE custom_oscillator.cc)
target_include_directories(sp_custom_oscillator PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(sp_custom_oscillator PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(sp_custom_oscillator PROPERTIES PREFIX "lib")
