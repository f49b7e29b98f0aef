cmake_minimum_required(VERSION 3.22)
project(affordance_pipeline VERSION 0.1.0 LANGUAGES CXX)

# One target per folder, dependencies only downward:
#   core -> io -> spatial -> engine -> stages -> app (run_pipeline)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(AFF_BUILD_TESTS "Build the unit and integration tests" ON)
option(AFF_BUILD_BENCHMARKS "Build the benchmark programs" ON)

# --- Third-party libraries, all from Debian packages (see scripts/setup.sh).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(embree 3 REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(CGAL REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

# A sanitizer build (scripts/sanitize.sh): "address,undefined" or "thread", for every target. UBSan
# stops at the first report (no recover) so that a test with undefined behaviour fails.
set(AFF_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, address,undefined, or thread")
if(AFF_SANITIZE)
  add_compile_options(-fsanitize=${AFF_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${AFF_SANITIZE})
  if(AFF_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# sqrt and friends may then be inlined and vectorised (nothing here reads errno); results are unchanged.
add_compile_options(-fno-math-errno)

# The git revision is regenerated at every build (not only at configure time) so run.json never
# reports a stale commit.
add_custom_target(aff_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/git_revision.cpp
          -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_revision.cpp
  COMMENT "Recording git revision")

add_subdirectory(pipeline)
add_subdirectory(stages)
add_subdirectory(pipeline/app)

if(AFF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
