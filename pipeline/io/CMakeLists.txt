add_library(aff_io
  atomic_file.cpp
  obj.cpp
  ply.cpp
  scannet.cpp
  vdb_store.cpp)
target_link_libraries(aff_io PUBLIC aff_core PRIVATE OpenVDB::openvdb CGAL::CGAL)
