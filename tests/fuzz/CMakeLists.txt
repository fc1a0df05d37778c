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
target_link_libraries(fuzz_front_end PRIVATE fmt::fmt OpenSSL::Crypto)
set_target_properties(fuzz_front_end PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
