# One GoogleTest executable per area; tests/<area>/ mirrors the source tree.
sp_add_test_dir(test_dsl dsl stylephase_dsl stylephase_spec)
sp_add_test_dir(test_engine_core engine_core stylephase_engine_core)
sp_add_test_dir(test_world world stylephase_world stylephase_dsl)
sp_add_test_dir(test_network network stylephase_network stylephase_dsl)
if(TARGET test_network AND TARGET sp_custom_oscillator)
  add_dependencies(test_network sp_custom_oscillator)   # tests/network/plugin_test.cc loads it
endif()
# Plugins with a defect each, loaded by tests/network/plugin_test.cc: a misspelt entry point,
# and one compiled with the old std::string ABI (-D_GLIBCXX_USE_CXX11_ABI=0).
if(TARGET test_network)
  foreach(p misspelt_register old_string_abi nan_rate)
    add_library(sp_bad_${p} MODULE bad_plugins/${p}.cc)
    target_include_directories(sp_bad_${p} PRIVATE ${PROJECT_SOURCE_DIR})
    set_target_properties(sp_bad_${p} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bad_plugins)
    add_dependencies(test_network sp_bad_${p})
  endforeach()
  target_compile_definitions(sp_bad_old_string_abi PRIVATE _GLIBCXX_USE_CXX11_ABI=0)
endif()
sp_add_test_dir(test_controllers_common controllers_common stylephase_controllers_common)
sp_add_test_dir(test_pattern pattern stylephase_pattern)
sp_add_test_dir(test_estimation estimation stylephase_estimation)
sp_add_test_dir(test_walking walking stylephase_walking stylephase_dsl)
sp_add_test_dir(test_run run stylephase_engine stylephase_controllers stylephase_dsl)
if(TARGET test_run)   # tests/run/docs_examples_test.cc compiles scenes with the CLI's options
  target_sources(test_run PRIVATE ${PROJECT_SOURCE_DIR}/cli/scene_loading.cc)
endif()
sp_add_test_dir(test_batch batch stylephase_batch)
if(TARGET test_world AND TARGET stylephase_robot_check)   # tests/world/robots_test.cc
  target_link_libraries(test_world PRIVATE stylephase_robot_check)
endif()
if(TARGET mujoco::mujoco AND TARGET test_world)
  target_link_libraries(test_world PRIVATE mujoco::mujoco)
  target_compile_definitions(test_world PRIVATE SP_HAVE_MUJOCO=1)
endif()
# CLI tests run the built program (golden diagnostics, exit codes).
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:stylephase> ${PROJECT_SOURCE_DIR})
endforeach()
set_tests_properties(cli.report_browser PROPERTIES SKIP_RETURN_CODE 77)
# Exit 77: Slurm is not installed (outside CI only; under CI=true the test fails instead).
set_tests_properties(cli.slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
# Python tests (pytest, Debian's python3-pytest) of the module (python/), run with the Python it
# is built for: python.<file> for tests/python/test_<file>.py. They run the built CLI too.
if(TARGET stylephase_python)
  file(GLOB py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t ${py_tests})
    get_filename_component(n ${t} NAME_WE)
    string(REGEX REPLACE "^test_" "" n ${n})
    add_test(NAME python.${n} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${n} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STYLEPHASE_EXE=$<TARGET_FILE:stylephase>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;CMAKE_COMMAND=${CMAKE_COMMAND};SP_BUILD_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endif()
