# Every stage type; stages reach each other only through core types and files.
add_library(aff_stages
  builtin.cpp
  readers/scannet_reader.cpp
  synthesize/scenes.cpp)
target_link_libraries(aff_stages
  PUBLIC aff_engine
  PRIVATE nlohmann_json::nlohmann_json TBB::tbb)
