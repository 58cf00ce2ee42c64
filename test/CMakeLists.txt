# GoogleTest suite: truths on procedural shapes with known geometry and topology.
find_package(GTest REQUIRED)
include(GoogleTest)

# The procedural depth frame with exact truth (procedural_depth_scene.h), for the
# tests and for bench/depth_frames.sh's helpers (built here, not installed).
add_library(pcl_sgc_depth_scene STATIC procedural_depth_scene.cpp)
target_link_libraries(pcl_sgc_depth_scene PUBLIC pcl_sgc::pcl_sgc) # and through it PCL
target_include_directories(pcl_sgc_depth_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pcl_sgc_set_warnings(pcl_sgc_depth_scene)
add_executable(pcl_sgc_make_depth_scene make_depth_scene.cpp)
target_link_libraries(pcl_sgc_make_depth_scene PRIVATE pcl_sgc_depth_scene)
pcl_sgc_set_warnings(pcl_sgc_make_depth_scene)
add_executable(pcl_sgc_depth_scene_truth depth_scene_truth.cpp)
target_link_libraries(pcl_sgc_depth_scene_truth PRIVATE pcl_sgc_depth_scene pcl_sgc::io)
pcl_sgc_set_warnings(pcl_sgc_depth_scene_truth)
# Procedural shapes as text clouds, for bench/topology_seeds.sh.
add_executable(pcl_sgc_make_shape make_shape.cpp procedural_shapes.cpp procedural_parts.cpp)
target_link_libraries(pcl_sgc_make_shape PRIVATE pcl_sgc::pcl_sgc)
target_include_directories(pcl_sgc_make_shape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
pcl_sgc_set_warnings(pcl_sgc_make_shape)
# The parts' crease score of a mesh, for bench/creases.sh.
add_executable(pcl_sgc_score_part score_part.cpp procedural_shapes.cpp procedural_parts.cpp)
target_link_libraries(pcl_sgc_score_part PRIVATE pcl_sgc::pcl_sgc pcl_sgc::io)
target_include_directories(pcl_sgc_score_part PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
pcl_sgc_set_warnings(pcl_sgc_score_part)

add_executable(pcl_sgc_tests
  procedural_shapes.cpp
  procedural_parts.cpp
  neural_mesh_io.cpp
  mesh_truths.cpp
  mesh_operations.cpp
  test_parameters.cpp
  test_neural_mesh.cpp
  test_signal_counters.cpp
  test_mesh_properties.cpp
  test_winner_index.cpp
  test_cut_out.cpp
  test_coalescing.cpp
  test_trainer.cpp
  test_mesh_metrics.cpp
  test_point_io.cpp
  test_point_stream.cpp
  test_smart_growing_cells.cpp
  test_no_precompile.cpp
  test_incremental.cpp
  test_reliability.cpp
  test_open_surfaces.cpp
  test_density_and_features.cpp
  test_phases.cpp
  test_self_intersections.cpp
  test_depth_image.cpp
  test_untangle.cpp
  test_procedural_depth_scene.cpp
  test_sample_memory.cpp
  test_threads.cpp
  test_creases.cpp
)
target_link_libraries(pcl_sgc_tests PRIVATE pcl_sgc::pcl_sgc pcl_sgc::io pcl_sgc::eval pcl_sgc_depth_scene GTest::gtest GTest::gtest_main)
target_include_directories(pcl_sgc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(pcl_sgc_tests PRIVATE
  PCL_SGC_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus")
pcl_sgc_set_warnings(pcl_sgc_tests)
gtest_discover_tests(pcl_sgc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Long training runs (>= 1M steps per shape), their own executable, label "slow".
add_executable(pcl_sgc_long_tests procedural_shapes.cpp test_long_training.cpp)
target_link_libraries(pcl_sgc_long_tests PRIVATE pcl_sgc::pcl_sgc pcl_sgc::io pcl_sgc::eval GTest::gtest GTest::gtest_main)
target_include_directories(pcl_sgc_long_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(pcl_sgc_long_tests PRIVATE PCL_SGC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
pcl_sgc_set_warnings(pcl_sgc_long_tests)
gtest_discover_tests(pcl_sgc_long_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 1500)

# Topology learning end to end (reconstructions of 10,000 vertices), label
# "topology": minutes each with the expensive checks, so CI runs them in the
# Release job only (the long trainings cover cut-outs and coalescing under the
# expensive checks).
add_executable(pcl_sgc_topology_tests procedural_shapes.cpp test_topology.cpp)
target_link_libraries(pcl_sgc_topology_tests PRIVATE pcl_sgc::pcl_sgc pcl_sgc::io pcl_sgc::eval GTest::gtest GTest::gtest_main)
target_include_directories(pcl_sgc_topology_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
pcl_sgc_set_warnings(pcl_sgc_topology_tests)
gtest_discover_tests(pcl_sgc_topology_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS topology TIMEOUT 1500)

# Eigen's geometry templates (cross, ...) are defined in <Eigen/Geometry>: a
# source that uses them with <Eigen/Core> alone compiles a call to an outside
# copy, which the linker takes from a PCL library, out of line on the hot path
# (adaption ran 2.6 times slower so). No library object may leave one undefined.
find_program(PCL_SGC_NM nm)
if(PCL_SGC_NM)
  add_test(NAME pcl_sgc_no_outlined_eigen
    COMMAND sh -c "! ${PCL_SGC_NM} -C $<TARGET_FILE:pcl_sgc> $<TARGET_FILE:pcl_sgc_io> $<TARGET_FILE:pcl_sgc_eval> | grep ' U Eigen::'")
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/downstream/downstream_test.cmake)

if(PCL_SGC_BUILD_APPS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/tools/tools_tests.cmake)
endif()

# The mesh files: precision, integrity on a full disk, guarded loaders.
target_sources(pcl_sgc_tests PRIVATE test_mesh_io.cpp)
