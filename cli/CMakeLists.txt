configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in ${PROJECT_BINARY_DIR}/generated/stylephase_version.h @ONLY)
# The reusable part of the command line (loading with diagnostics, running into a run directory,
# the sweep machinery): a library the program and the Python module (python/) both call.
set(app_srcs ${CMAKE_CURRENT_SOURCE_DIR}/scene_loading.cc ${CMAKE_CURRENT_SOURCE_DIR}/sweep.cc
             ${CMAKE_CURRENT_SOURCE_DIR}/slurm.cc ${CMAKE_CURRENT_SOURCE_DIR}/estimate_data.cc
             ${CMAKE_CURRENT_SOURCE_DIR}/report_files.cc)
add_library(stylephase_app STATIC ${app_srcs})
target_include_directories(stylephase_app PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(stylephase_app PUBLIC stylephase_dsl stylephase_engine stylephase_controllers CLI11::CLI11 fmt::fmt)
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM cli_srcs ${app_srcs})
add_executable(stylephase ${cli_srcs})
target_include_directories(stylephase PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(stylephase PRIVATE stylephase_app)
target_link_options(stylephase PRIVATE -rdynamic)   # plugins resolve stylephase symbols
set_target_properties(stylephase PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
