# Spatial algorithms over the core types: voxel merging (a header template) and the Embree
# nearest-neighbour index, the Delaunay-walk nearest-neighbour index (CGAL).
add_library(aff_spatial collision.cpp delaunay_walk.cpp nn_index.cpp point_box_index.cpp ray_caster.cpp renderer.cpp signed_distance.cpp surface_sampling.cpp tsdf_fusion.cpp
  watertight.cpp)
target_link_libraries(aff_spatial PUBLIC aff_io TBB::tbb PRIVATE embree CGAL::CGAL OpenVDB::openvdb)
