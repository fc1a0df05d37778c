# The engine: never sees the AST, only the checked Spec (dsl/spec).
sp_add_library(stylephase_engine_core DIRS plugin expr io
  DEPS stylephase_spec fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)
sp_add_library(stylephase_world DIRS world sensors
  DEPS stylephase_engine_core stylephase_bullet CGAL::CGAL Eigen3::Eigen)
sp_add_library(stylephase_network DIRS network
  DEPS stylephase_engine_core stylephase_sundials ${CMAKE_DL_LIBS})
sp_add_library(stylephase_run DIRS run
  DEPS stylephase_world stylephase_network stylephase_engine_core)
sp_add_library(stylephase_batch DIRS batch DEPS stylephase_engine_core)
add_library(stylephase_engine INTERFACE)
target_link_libraries(stylephase_engine INTERFACE stylephase_batch stylephase_run stylephase_world stylephase_network stylephase_engine_core)
