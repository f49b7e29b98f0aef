add_library(aff_core
  descriptor.cpp
  error.cpp
  furniture.cpp
  hash.cpp
  mesh_measures.cpp
  names.cpp
  prediction.cpp
  regular_file.cpp
  types.cpp)
target_include_directories(aff_core PUBLIC ${CMAKE_SOURCE_DIR})
# TBB: parallel.h, header-only here.
target_link_libraries(aff_core PUBLIC Eigen3::Eigen TBB::tbb PRIVATE PkgConfig::XXHASH)
