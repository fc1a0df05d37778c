# Controllers, pattern models and estimators: nodes of the controller graph.
# common: what every area's node factories share (the parameter reader, node_params.h).
sp_add_library(stylephase_controllers_common DIRS common DEPS stylephase_engine_core)
sp_add_library(stylephase_pattern DIRS pattern
  DEPS stylephase_controllers_common stylephase_engine_core Eigen3::Eigen NLopt::nlopt nlohmann_json::nlohmann_json)
sp_add_library(stylephase_estimation DIRS estimation DEPS stylephase_pattern stylephase_controllers_common)
sp_add_library(stylephase_walking DIRS walking pd
  DEPS stylephase_pattern stylephase_controllers_common stylephase_engine_core)
file(GLOB reg_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stylephase_controllers STATIC ${reg_srcs})
target_include_directories(stylephase_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylephase_controllers PUBLIC stylephase_estimation stylephase_walking stylephase_pattern stylephase_engine_core)
