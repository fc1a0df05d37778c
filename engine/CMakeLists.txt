# The engine: never sees the AST, only the checked Spec (dsl/spec).
# zlib: the report page's data is deflated (the page inflates it with DecompressionStream).
find_package(ZLIB REQUIRED)
sp_add_library(stylephase_engine_core DIRS plugin expr io EXCLUDE "/node_modules/"
  DEPS stylephase_spec fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto ZLIB::ZLIB)
# The report page's assets and JavaScript libraries, embedded as string constants.
set(SP_REPORT_SRC ${CMAKE_CURRENT_SOURCE_DIR}/io/report)
set(SP_REPORT_ASSETS page.html page.js page.css sweep.js replay.js common.js)
set(SP_REPORT_LIBS node_modules/uplot/dist/uPlot.iife.min.js node_modules/uplot/dist/uPlot.min.css
  node_modules/three/build/three.module.min.js)
set(SP_REPORT_HAVE_LIBS ON)
foreach(f ${SP_REPORT_LIBS})
  if(NOT EXISTS ${SP_REPORT_SRC}/${f})
    set(SP_REPORT_HAVE_LIBS OFF)
  endif()
endforeach()
list(TRANSFORM SP_REPORT_ASSETS PREPEND ${SP_REPORT_SRC}/)
if(SP_REPORT_HAVE_LIBS)
  list(TRANSFORM SP_REPORT_LIBS PREPEND ${SP_REPORT_SRC}/)
  list(APPEND SP_REPORT_ASSETS ${SP_REPORT_LIBS})
else()
  message(WARNING "engine/io/report/node_modules is missing (uPlot, three.js): `stylephase report` will "
                  "refuse to write pages. Run tools/setup.sh (it runs `npm ci` there), then configure again.")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SP_REPORT_SRC}/package-lock.json)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/generated/report_assets.cc
  COMMAND ${CMAKE_COMMAND} -DSRC=${SP_REPORT_SRC} -DOUT=${PROJECT_BINARY_DIR}/generated/report_assets.cc
          -DHAVE_LIBS=${SP_REPORT_HAVE_LIBS} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedReportAssets.cmake
  DEPENDS ${SP_REPORT_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/EmbedReportAssets.cmake
  COMMENT "Embedding the report's page and JavaScript libraries")
target_sources(stylephase_engine_core PRIVATE ${PROJECT_BINARY_DIR}/generated/report_assets.cc)
if(HDF5_SERIAL_FOUND)
  target_link_libraries(stylephase_engine_core PRIVATE PkgConfig::HDF5_SERIAL)
  target_compile_definitions(stylephase_engine_core PUBLIC STYLEPHASE_HAVE_HDF5=1)
endif()
sp_add_library(stylephase_world DIRS world sensors
  DEPS stylephase_engine_core stylephase_bullet CGAL::CGAL Eigen3::Eigen)
sp_add_library(stylephase_network DIRS network
  DEPS stylephase_engine_core stylephase_sundials ${CMAKE_DL_LIBS})
sp_add_library(stylephase_run DIRS run
  DEPS stylephase_world stylephase_network stylephase_engine_core)
sp_add_library(stylephase_batch DIRS batch DEPS stylephase_engine_core)
add_library(stylephase_engine INTERFACE)
target_link_libraries(stylephase_engine INTERFACE stylephase_batch stylephase_run stylephase_world stylephase_network stylephase_engine_core)
