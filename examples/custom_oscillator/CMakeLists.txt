# An oscillator kind implemented in C++ as a plugin (docs/plugins.md), built against the
# stylephase plugin SDK only: in the stylephase tree, or on its own against an installed
# stylephase:
#   cmake -S <this dir> -B build -DCMAKE_PREFIX_PATH=<stylephase prefix> && cmake --build build
# Loaded by `stylephase run --plugin build/libsp_custom_oscillator.so plugin_scene.sps`.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(custom_oscillator LANGUAGES CXX)
  find_package(stylephase 0.1 REQUIRED)
  stylephase_add_plugin(sp_custom_oscillator custom_oscillator.cc)
else()
  add_library(sp_custom_oscillator MODULE custom_oscillator.cc)
  target_link_libraries(sp_custom_oscillator PRIVATE stylephase::plugin_sdk)
  set_target_properties(sp_custom_oscillator PROPERTIES PREFIX "lib")
endif()
target_compile_options(sp_custom_oscillator PRIVATE -Wall -Wextra -Wno-unused-parameter)
