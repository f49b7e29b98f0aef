# libFuzzer harnesses for the readers of outside and cross-stage input, built on their own with
# clang (Debian's clang-14 and libclang-rt-14-dev) and AddressSanitizer + UndefinedBehaviorSanitizer,
# from the few sources they need, so that the Release build stays as it is. scripts/fuzz.sh
# configures, builds and runs them:  cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
cmake_minimum_required(VERSION 3.22)
project(affordance_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz harnesses need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
get_filename_component(SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
add_library(fuzz_readers STATIC
  ${SOURCE_ROOT}/pipeline/core/descriptor.cpp
  ${SOURCE_ROOT}/pipeline/core/error.cpp
  ${SOURCE_ROOT}/pipeline/core/hash.cpp
  ${SOURCE_ROOT}/pipeline/core/names.cpp
  ${SOURCE_ROOT}/pipeline/core/regular_file.cpp
  ${SOURCE_ROOT}/pipeline/core/types.cpp
  ${SOURCE_ROOT}/pipeline/io/atomic_file.cpp
  ${SOURCE_ROOT}/pipeline/io/descriptor_io.cpp
  ${SOURCE_ROOT}/pipeline/io/ply.cpp
  ${SOURCE_ROOT}/pipeline/io/predictions_csv.cpp
  ${SOURCE_ROOT}/pipeline/io/scannet.cpp
  ${SOURCE_ROOT}/pipeline/engine/config.cpp
  ${SOURCE_ROOT}/pipeline/engine/config_node.cpp)
target_include_directories(fuzz_readers PUBLIC ${SOURCE_ROOT})
target_compile_options(fuzz_readers PUBLIC ${sanitize} -fsanitize=fuzzer-no-link)
target_link_options(fuzz_readers PUBLIC -fsanitize=address,undefined)
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen yaml-cpp PkgConfig::XXHASH)

foreach(name ply scannet_txt config descriptor agglomerated predictions_csv)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE fuzz_readers)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()

# The binary seeds, written by the project's writers (scripts/fuzz.sh runs it before fuzzing).
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE fuzz_readers)
