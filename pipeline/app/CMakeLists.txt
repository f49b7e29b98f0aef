add_executable(run_pipeline
  main.cpp
  versions.cpp
  ${CMAKE_BINARY_DIR}/generated/git_revision.cpp)
add_dependencies(run_pipeline aff_git_revision)
set_source_files_properties(${CMAKE_BINARY_DIR}/generated/git_revision.cpp PROPERTIES GENERATED TRUE)
target_compile_definitions(run_pipeline PRIVATE
  AFF_VERSION="${PROJECT_VERSION}" AFF_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
target_link_libraries(run_pipeline PRIVATE
  aff_stages CLI11::CLI11 embree OpenVDB::openvdb CGAL::CGAL PkgConfig::OIIO PkgConfig::XXHASH
  TBB::tbb spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
