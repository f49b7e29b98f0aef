find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable (links once; ctest runs each test case on its own, in parallel).
add_executable(unit_tests
  core/furniture_test.cpp
  core/hash_test.cpp
  core/regular_file_test.cpp
  io/atomic_file_test.cpp
  io/descriptor_io_test.cpp
  io/furniture_json_test.cpp
  io/groundtruth_json_test.cpp
  io/image_test.cpp
  io/pair_pose_json_test.cpp
  io/render_summary_json_test.cpp
  io/predictions_csv_test.cpp
  io/process_test.cpp
  io/ply_test.cpp
  io/scannet_test.cpp
  io/vdb_store_test.cpp
  io/verdicts_csv_test.cpp
  spatial/collision_test.cpp
  spatial/delaunay_walk_test.cpp
  spatial/nn_index_test.cpp
  spatial/renderer_test.cpp
  spatial/surface_sampling_test.cpp
  spatial/voxel_downsample_test.cpp
  spatial/watertight_test.cpp
  engine/config_test.cpp
  engine/options_test.cpp
  engine/run_lock_test.cpp
  engine/runner_test.cpp
  engine/shards_test.cpp
  stages/agglomeration_test.cpp
  stages/assignment_test.cpp
  stages/corrupt_descriptor_test.cpp
  stages/assets_test.cpp
  stages/ibs_test.cpp
  stages/oracle_cases_test.cpp
  stages/evaluate_test.cpp
  stages/interaction_tensor_test.cpp
  stages/focus_test.cpp
  stages/pairs_test.cpp
  stages/predict_stage_test.cpp
  stages/predictor_test.cpp
  stages/refine_test.cpp
  stages/render_stages_test.cpp
  stages/test_vectors_test.cpp
  stages/scannet_reader_test.cpp
  stages/synthesize_test.cpp
  stages/unseen_furniture_test.cpp)
target_link_libraries(unit_tests PRIVATE aff_stages GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(unit_tests PRIVATE AFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# The command line as users call it: flags, config errors, exit statuses, the demo.
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.sh $<TARGET_FILE:run_pipeline>
                          ${CMAKE_SOURCE_DIR})

# No layer includes one above it and no stage family includes another (the same check runs at every
# build; this reports it as a test too).
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                               -P ${CMAKE_SOURCE_DIR}/cmake/CheckLayering.cmake)

# Benchmarks: programs that print numbers (scripts/bench.sh), never timed tests.
if(AFF_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(io_bench bench/io_bench.cpp)
  target_link_libraries(io_bench PRIVATE aff_io aff_spatial benchmark::benchmark)
  add_executable(spatial_bench bench/spatial_bench.cpp)
  target_link_libraries(spatial_bench PRIVATE aff_spatial benchmark::benchmark)
  add_executable(predict_bench bench/predict_bench.cpp)
  target_link_libraries(predict_bench PRIVATE aff_stages TBB::tbb)
endif()

# The shipped demo config runs end to end (into a scratch folder, not out/).
add_test(NAME demo COMMAND run_pipeline ${CMAKE_SOURCE_DIR}/configs/demo.yaml
                           --set run.output=${CMAKE_BINARY_DIR}/test-demo-out --force
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(demo PROPERTIES FIXTURES_SETUP demo_output)

# The demo's report.html: its references exist, and a headless Chromium loads every image.
add_test(NAME report_html COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/report_test.sh ${CMAKE_BINARY_DIR}/test-demo-out)
set_tests_properties(report_html PROPERTIES FIXTURES_REQUIRED demo_output SKIP_RETURN_CODE 77)

# configs/scannet.yaml on a ScanNet-layout root of the demo's scenes without ground truth, the root given by --set.
add_test(NAME scannet_config COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/scannet_config_test.sh $<TARGET_FILE:run_pipeline>
                                     ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-demo-out)
set_tests_properties(scannet_config PROPERTIES FIXTURES_REQUIRED demo_output)

# The demo as 3 local shards and the merge equals the one-process run (scripts/run-shards.sh).
add_test(NAME shards_local COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/shards_test.sh $<TARGET_FILE:run_pipeline>
                                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-demo-out)
set_tests_properties(shards_local PROPERTIES FIXTURES_REQUIRED demo_output)

# The demo killed (SIGKILL) five times and resumed, the machine busy with the other tests: the
# uninterrupted run's results byte for byte, no temporary left, no recorded file cut short.
add_test(NAME kill_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/kill_resume_test.sh $<TARGET_FILE:run_pipeline>
                                  ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-demo-out)
set_tests_properties(kill_resume PROPERTIES FIXTURES_REQUIRED demo_output)

# The demo on a real one-node SLURM (installed and started by the test as root; skipped, with the
# reason, where it cannot be): 3 array tasks and the merge, a cancelled task resubmitted.
add_test(NAME slurm_array COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh ${CMAKE_SOURCE_DIR}
                                  ${CMAKE_BINARY_DIR}/test-demo-out)
set_tests_properties(slurm_array PROPERTIES FIXTURES_REQUIRED demo_output SKIP_RETURN_CODE 77
                                            ENVIRONMENT AFF_BIN=$<TARGET_FILE:run_pipeline> TIMEOUT 2400)

# docs/stages.md is generated from the option declarations; this fails when it is out of date
# (regenerate: build/bin/run_pipeline --stage-reference > docs/stages.md).
add_test(NAME stage_reference
         COMMAND sh -c "$<TARGET_FILE:run_pipeline> --stage-reference | diff -u ${CMAKE_SOURCE_DIR}/docs/stages.md -")
