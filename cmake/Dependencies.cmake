# Every dependency comes from a Debian 12 package (see tools/setup.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)   # SHA-256 of scene files (dsl/spec/sha256.cc)
find_package(urdfdom REQUIRED)   # URDF bodies (dsl/urdf/), Debian liburdfdom-dev
# HDF5 results (signals.h5, engine/io/hdf5_sink.cc): Debian libhdf5-dev, its serial library (the
# plain "hdf5" pkg-config name may be an MPI build's). Without it, --format hdf5 is refused.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(HDF5_SERIAL QUIET IMPORTED_TARGET hdf5-serial)
endif()
if(NOT HDF5_SERIAL_FOUND)
  message(STATUS "HDF5 (libhdf5-dev) not found: runs write signals.csv only")
endif()

# Bullet: the double-precision libraries only. BT_USE_DOUBLE_PRECISION must be defined in
# every translation unit that includes a Bullet header (engine/world/bullet.h checks it).
add_library(stylephase_bullet INTERFACE)
target_include_directories(stylephase_bullet SYSTEM INTERFACE /usr/include/bullet)
target_compile_definitions(stylephase_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(stylephase_bullet INTERFACE
  BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)

add_library(stylephase_sundials INTERFACE)
target_link_libraries(stylephase_sundials INTERFACE
  SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial
  SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense SUNDIALS::sunnonlinsolfixedpoint)

if(STYLEPHASE_TESTS)
  find_package(GTest REQUIRED)
  find_package(mujoco QUIET)   # optional: the independent cross-check test
endif()
if(STYLEPHASE_BENCH)
  find_package(benchmark REQUIRED)
  find_package(mujoco QUIET)   # bench_mujoco: our world against MuJoCo
endif()
