add_library(aff_engine
  config.cpp
  config_node.cpp
  log.cpp
  manifest.cpp
  options.cpp
  progress.cpp
  registry.cpp
  run_lock.cpp
  runner.cpp
  shards.cpp
  stage.cpp)
target_link_libraries(aff_engine
  PUBLIC aff_spatial
  PRIVATE yaml-cpp spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json TBB::tbb)
