# Install rules: the `stylephase` program and the plugin SDK (docs/plugins.md).
#   cmake --install build --prefix P
# gives P/bin/stylephase, the public plugin headers under P/include/stylephase (they include
# each other as "engine/plugin/..." and "dsl/spec/...", as in the source tree) and the CMake
# package P/lib/cmake/stylephase: find_package(stylephase) defines
#   stylephase::plugin_sdk   INTERFACE target a plugin links against (headers, C++20)
#   stylephase::stylephase   the installed program (IMPORTED executable, for tests)
#   stylephase_add_plugin(NAME SOURCES...)   a MODULE library lib<NAME>.so linked to the SDK
# Every path is relative to the prefix, so the installed tree may be moved.
# The Python package (component python, when built): P/lib/python3.X/site-packages/stylephase,
# installed by python/CMakeLists.txt (docs/python.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(STYLEPHASE_PLUGIN_HEADERS
  engine/plugin/oscillator_plugin.h
  dsl/spec/schema.h
  dsl/spec/node.h
  dsl/spec/value.h
  dsl/spec/common.h)
set(STYLEPHASE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/stylephase)
set(STYLEPHASE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/stylephase)

# The SDK target: in the build tree (examples/custom_oscillator) and, exported, in the package.
add_library(stylephase_plugin_sdk INTERFACE)
add_library(stylephase::plugin_sdk ALIAS stylephase_plugin_sdk)
set_target_properties(stylephase_plugin_sdk PROPERTIES EXPORT_NAME plugin_sdk)
target_compile_features(stylephase_plugin_sdk INTERFACE cxx_std_20)
target_include_directories(stylephase_plugin_sdk INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${STYLEPHASE_INSTALL_INCLUDEDIR}>)

foreach(h ${STYLEPHASE_PLUGIN_HEADERS})
  get_filename_component(d ${h} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${h} DESTINATION ${STYLEPHASE_INSTALL_INCLUDEDIR}/${d} COMPONENT sdk)
endforeach()
install(TARGETS stylephase_plugin_sdk EXPORT stylephaseTargets)
install(TARGETS stylephase EXPORT stylephaseTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(EXPORT stylephaseTargets NAMESPACE stylephase:: DESTINATION ${STYLEPHASE_INSTALL_CMAKEDIR} COMPONENT sdk)
# The example plugin's sources, to start a plugin from.
install(FILES ${PROJECT_SOURCE_DIR}/examples/custom_oscillator/custom_oscillator.cc
              ${PROJECT_SOURCE_DIR}/examples/custom_oscillator/plugin_scene.sps
              ${PROJECT_SOURCE_DIR}/examples/custom_oscillator/CMakeLists.txt
        DESTINATION ${CMAKE_INSTALL_DATADIR}/stylephase/examples/custom_oscillator COMPONENT sdk)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/stylephaseConfig.cmake.in
  ${PROJECT_BINARY_DIR}/stylephaseConfig.cmake INSTALL_DESTINATION ${STYLEPHASE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/stylephaseConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/stylephaseConfig.cmake ${PROJECT_BINARY_DIR}/stylephaseConfigVersion.cmake
        DESTINATION ${STYLEPHASE_INSTALL_CMAKEDIR} COMPONENT sdk)

# Shell completion (docs/editors.md): the scripts `stylephase completion bash|zsh` prints,
# written by the built program at install time, where bash-completion and zsh look for them:
# P/share/bash-completion/completions/stylephase and P/share/zsh/vendor-completions/_stylephase.
install(CODE "
  set(sp_root \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}\")
  file(MAKE_DIRECTORY \"\${sp_root}/bash-completion/completions\" \"\${sp_root}/zsh/vendor-completions\")
  foreach(sp_shell bash zsh)
    if(sp_shell STREQUAL bash)
      set(sp_out \"\${sp_root}/bash-completion/completions/stylephase\")
    else()
      set(sp_out \"\${sp_root}/zsh/vendor-completions/_stylephase\")
    endif()
    message(STATUS \"Installing: \${sp_out}\")
    execute_process(COMMAND \"$<TARGET_FILE:stylephase>\" completion \${sp_shell}
                    OUTPUT_FILE \"\${sp_out}\" RESULT_VARIABLE sp_rc)
    if(NOT sp_rc EQUAL 0)
      message(FATAL_ERROR \"stylephase completion \${sp_shell} failed: \${sp_rc}\")
    endif()
  endforeach()
" COMPONENT runtime)
