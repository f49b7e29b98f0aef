# Spatial algorithms over the core types. Header templates for now (voxel merging); the Embree
# nearest-neighbour index and ray caster join this target as .cpp files.
add_library(aff_spatial INTERFACE)
target_link_libraries(aff_spatial INTERFACE aff_io TBB::tbb)
