# One library per stage family, each linking only pipeline layers: stage families reach each other
# only through pipeline/ formats and core types (cmake/CheckLayering.cmake fails the build on an
# include across families). aff_stages is the one list of stage types (builtin.cpp) over them all.
set(aff_stage_deps PUBLIC aff_engine aff_spatial PRIVATE nlohmann_json::nlohmann_json TBB::tbb)

add_library(aff_stage_assets
  assets/contact.cpp
  assets/csg.cpp
  assets/csg_mesh.cpp
  assets/furniture_spec.cpp
  assets/object_library.cpp
  assets/objects_stage.cpp
  assets/pair_spec.cpp
  assets/pairs_stage.cpp
  assets/training_pose.cpp)
target_link_libraries(aff_stage_assets ${aff_stage_deps} OpenVDB::openvdb)

add_library(aff_stage_readers readers/scannet_reader.cpp)
target_link_libraries(aff_stage_readers ${aff_stage_deps})

add_library(aff_stage_synthesize synthesize/furnish.cpp synthesize/rgbd_scan.cpp synthesize/scenes.cpp)
target_link_libraries(aff_stage_synthesize ${aff_stage_deps})

add_library(aff_stage_train train/ibs.cpp train/interaction_tensor.cpp train/train_stage.cpp)
target_link_libraries(aff_stage_train ${aff_stage_deps} CGAL::CGAL)

add_library(aff_stage_agglomerate agglomerate/agglomerate_stage.cpp agglomerate/agglomeration.cpp)
target_link_libraries(aff_stage_agglomerate ${aff_stage_deps})

add_library(aff_stage_predict predict/collision_filter.cpp predict/predict_stage.cpp predict/predictor.cpp
                              predict/refine.cpp predict/test_vectors.cpp)
target_link_libraries(aff_stage_predict ${aff_stage_deps})

add_library(aff_stage_evaluate evaluate/evaluate_stage.cpp evaluate/metrics.cpp evaluate/oracle.cpp evaluate/oracle_options.cpp evaluate/oracle_library.cpp evaluate/places.cpp evaluate/judging.cpp
                               evaluate/report.cpp)
target_link_libraries(aff_stage_evaluate ${aff_stage_deps})

add_library(aff_stage_scene scene/assign_stage.cpp scene/assignment.cpp)
target_link_libraries(aff_stage_scene ${aff_stage_deps})

add_library(aff_stage_render render/render_audit_stage.cpp render/render_pairs_stage.cpp render/render_scenes_stage.cpp render/render_settings.cpp)
target_link_libraries(aff_stage_render ${aff_stage_deps})

# The plotting script is compiled in (a raw string), so the program needs no file beside it; CMake
# regenerates the .cpp when the script changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS report/figures.py)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report/figures.py AFF_FIGURES_PY)
configure_file(report/figures_script.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/figures_script.cpp @ONLY)
add_library(aff_stage_report report/report_stage.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/figures_script.cpp)
target_link_libraries(aff_stage_report ${aff_stage_deps})

add_library(aff_stages builtin.cpp)
target_link_libraries(aff_stages PUBLIC aff_engine aff_stage_assets aff_stage_readers aff_stage_synthesize
                                        aff_stage_train aff_stage_agglomerate aff_stage_predict aff_stage_evaluate
                                        aff_stage_scene aff_stage_render aff_stage_report)

# The include rules, checked at every build (cheap: it greps the sources).
add_custom_target(aff_layering ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/CheckLayering.cmake
  COMMENT "Checking includes across layers and stage families")
add_dependencies(aff_stages aff_layering)
