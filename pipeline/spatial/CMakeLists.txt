# Spatial algorithms over the core types: voxel merging (a header template) and the Embree
# nearest-neighbour index. The ray caster joins this target later.
add_library(aff_spatial nn_index.cpp surface_sampling.cpp)
target_link_libraries(aff_spatial PUBLIC aff_io TBB::tbb PRIVATE embree)
