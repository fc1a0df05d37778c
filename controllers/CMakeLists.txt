# Controllers, pattern models and estimators: nodes of the controller graph.
sp_add_library(stylephase_pattern DIRS pattern
  DEPS stylephase_engine_core Eigen3::Eigen NLopt::nlopt nlohmann_json::nlohmann_json)
sp_add_library(stylephase_estimation DIRS estimation DEPS stylephase_pattern)
sp_add_library(stylephase_walking DIRS walking pd DEPS stylephase_pattern stylephase_engine_core)
file(GLOB reg_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(stylephase_controllers STATIC ${reg_srcs})
target_include_directories(stylephase_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylephase_controllers PUBLIC stylephase_estimation stylephase_walking stylephase_pattern stylephase_engine_core)
