# Benchmarks print ratios against a baseline measured in the same process.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(b ${bench_srcs})
  get_filename_component(n ${b} NAME_WE)
  if(n STREQUAL "bench_mujoco" AND NOT TARGET mujoco::mujoco)
    message(STATUS "MuJoCo not found: bench_mujoco not built")
    continue()
  endif()
  sp_add_bench(${n} ${b} stylephase_dsl stylephase_engine stylephase_controllers)
endforeach()
if(TARGET bench_mujoco)
  target_link_libraries(bench_mujoco PRIVATE mujoco::mujoco)
endif()
if(TARGET bench_sweep)
  add_dependencies(bench_sweep stylephase)   # it times the program itself
  target_compile_definitions(bench_sweep PRIVATE SP_STYLEPHASE_EXE="$<TARGET_FILE:stylephase>")
endif()
# The closed-loop bench loads scenes as the CLI does (cli/scene_loading.cc).
target_sources(bench_assist PRIVATE ${PROJECT_SOURCE_DIR}/cli/scene_loading.cc)
