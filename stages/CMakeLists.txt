# Every stage type; stages reach each other only through core types and files.
add_library(aff_stages
  assets/contact.cpp
  assets/csg.cpp
  assets/csg_mesh.cpp
  assets/object_library.cpp
  assets/objects_stage.cpp
  assets/pair_spec.cpp
  assets/pairs_stage.cpp
  builtin.cpp
  readers/scannet_reader.cpp
  synthesize/rgbd_scan.cpp
  synthesize/scenes.cpp
  agglomerate/agglomerate_stage.cpp
  agglomerate/agglomeration.cpp
  predict/predict_stage.cpp
  predict/predictor.cpp
  predict/test_vectors.cpp
  train/ibs.cpp
  train/interaction_tensor.cpp
  train/train_stage.cpp)
target_link_libraries(aff_stages
  PUBLIC aff_engine aff_spatial
  PRIVATE nlohmann_json::nlohmann_json TBB::tbb OpenVDB::openvdb CGAL::CGAL)
