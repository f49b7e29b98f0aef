# Every file format, including each one that crosses a stage boundary (descriptors, predictions,
# ground truth): one reader/writer pair each.
add_library(aff_io
  atomic_file.cpp
  descriptor_io.cpp
  furniture_json.cpp
  groundtruth_json.cpp
  image.cpp
  obj.cpp
  pair_pose_json.cpp
  ply.cpp
  prediction_summary_json.cpp
  render_summary_json.cpp
  predictions_csv.cpp
  process.cpp
  scannet.cpp
  vdb_store.cpp
  verdicts_csv.cpp)
target_link_libraries(aff_io PUBLIC aff_core PRIVATE OpenVDB::openvdb CGAL::CGAL nlohmann_json::nlohmann_json PkgConfig::OIIO)
