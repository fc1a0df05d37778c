# Examples built in CI (the custom-oscillator plugin lives in custom_oscillator/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/custom_oscillator/CMakeLists.txt)
  add_subdirectory(custom_oscillator)
endif()
