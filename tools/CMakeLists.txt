# robots_table: imports every URDF of a folder as a new user would and writes the robots
# table of docs/urdf.md (tools/robot_check.cc; tests/world/robots_test.cc checks the same).
find_package(mujoco QUIET)   # optional: without it the table has no MuJoCo column
add_library(stylephase_robot_check STATIC robot_check.cc)
target_include_directories(stylephase_robot_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stylephase_robot_check PUBLIC stylephase_dsl stylephase_world)
target_compile_options(stylephase_robot_check PRIVATE -Wall -Wextra -Wno-unused-parameter)
if(TARGET mujoco::mujoco)
  target_link_libraries(stylephase_robot_check PRIVATE mujoco::mujoco)
  target_compile_definitions(stylephase_robot_check PRIVATE SP_HAVE_MUJOCO=1)
endif()
add_executable(robots_table robots_table.cc)
target_link_libraries(robots_table PRIVATE stylephase_robot_check)
set_target_properties(robots_table PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
