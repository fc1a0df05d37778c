configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in ${PROJECT_BINARY_DIR}/generated/stylephase_version.h @ONLY)
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(stylephase ${cli_srcs})
target_include_directories(stylephase PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(stylephase PRIVATE stylephase_dsl stylephase_engine stylephase_controllers CLI11::CLI11 fmt::fmt)
target_link_options(stylephase PRIVATE -rdynamic)   # plugins resolve stylephase symbols
set_target_properties(stylephase PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
