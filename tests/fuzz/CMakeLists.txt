# libFuzzer target of the scene front end (clang, ASan+UBSan). Configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DSTYLEPHASE_FUZZ=ON
# then run: build-fuzz/fuzz_front_end -max_total_time=600 tests/fuzz/corpus
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STYLEPHASE_FUZZ needs clang (CXX=clang++)")
endif()
file(GLOB_RECURSE fuzz_dsl_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/dsl/*.cc)
add_executable(fuzz_front_end ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_front_end.cc ${fuzz_dsl_srcs})
target_include_directories(fuzz_front_end PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_front_end PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
target_link_options(fuzz_front_end PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_front_end PRIVATE fmt::fmt OpenSSL::Crypto urdfdom::urdfdom_model)
set_target_properties(fuzz_front_end PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The stages after the front end (compile, a short run): every library of the project is in it,
# so configure the whole build with coverage and sanitizers for it to be guided:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DSTYLEPHASE_FUZZ=ON \
#     -DSTYLEPHASE_TESTS=OFF -DSTYLEPHASE_BENCH=OFF \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
#   cd scenes && ../build-fuzz/fuzz_compile -max_total_time=300 ../tests/fuzz/corpus
add_executable(fuzz_compile ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_compile.cc ${PROJECT_SOURCE_DIR}/cli/scene_loading.cc)
target_include_directories(fuzz_compile PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_compile_options(fuzz_compile PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
target_link_options(fuzz_compile PRIVATE -fsanitize=fuzzer,address,undefined -rdynamic)
target_link_libraries(fuzz_compile PRIVATE stylephase_dsl stylephase_engine stylephase_controllers fmt::fmt)
set_target_properties(fuzz_compile PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
