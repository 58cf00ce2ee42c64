# pcl_sgc: surface reconstruction with Smart Growing Cells for the Point Cloud Library.
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
# C is enabled because Debian's VTK config (pulled in by PCL) needs FindMPI's MPI::MPI_C target.
project(pcl_sgc VERSION 0.1.0 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PCL_SGC_TOP_LEVEL ON)
else()
  set(PCL_SGC_TOP_LEVEL OFF)
endif()

option(PCL_SGC_BUILD_APPS "Build the command-line tools and the benchmark" ${PCL_SGC_TOP_LEVEL})
option(PCL_SGC_BUILD_TESTS "Build the GoogleTest suite" ${PCL_SGC_TOP_LEVEL})
option(PCL_SGC_EXPENSIVE_CHECKS "Validate the whole neural mesh after every topological operation (slow)" OFF)
option(PCL_SGC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(PclSgcDependencies)
include(PclSgcWarnings)

# include/pcl_sgc/version.h of this build (installed with the other headers).
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
  ${PROJECT_BINARY_DIR}/include/pcl_sgc/version.h @ONLY)

# ---------------------------------------------------------------------------
# Three libraries, static unless BUILD_SHARED_LIBS is ON (src/README.md maps the folders):
#   pcl_sgc       the engine (mesh kernel, spatial search, the learning loop,
#                 topology and refinement phases) compiled once, plus explicit
#                 instantiations of the pcl::SmartGrowingCells facade;
#   pcl_sgc_io    point-cloud and mesh files (guarded loaders, atomic writers);
#   pcl_sgc_eval  mesh quality, topology and distance metrics.
# Each is exported as pcl_sgc::pcl_sgc, pcl_sgc::io and pcl_sgc::eval.
function(pcl_sgc_add_library name export_name)
  add_library(${name} ${ARGN})
  add_library(pcl_sgc::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  target_compile_features(${name} PUBLIC cxx_std_17)
  set_target_properties(${name} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(${name} SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
  target_link_libraries(${name} PUBLIC ${PCL_LIBRARIES})
  target_compile_definitions(${name} PUBLIC ${PCL_DEFINITIONS})
  if(PCL_SGC_EXPENSIVE_CHECKS)
    target_compile_definitions(${name} PUBLIC PCL_SGC_EXPENSIVE_CHECKS=1)
  endif()
  pcl_sgc_set_warnings(${name})
  pcl_sgc_apply_sanitizers(${name})
endfunction()

pcl_sgc_add_library(pcl_sgc pcl_sgc
  src/assert.cpp
  src/parameters.cpp
  src/sample_budget.cpp
  src/mesh/neural_mesh.cpp
  src/mesh/neural_mesh_validate.cpp
  src/mesh/mesh_observer.cpp
  src/mesh/ring_cache.cpp
  src/mesh/triangle_components.cpp
  src/mesh/delaunay_flips.cpp
  src/mesh/fan_fill.cpp
  src/mesh/self_intersections.cpp
  src/spatial/sample_index.cpp
  src/spatial/winner_index.cpp
  src/spatial/sample_set.cpp
  src/learning/signal_counters.cpp
  src/learning/alias_table.cpp
  src/learning/seed_surface.cpp
  src/learning/network.cpp
  src/learning/seeding.cpp
  src/learning/adaption.cpp
  src/learning/winner_search.cpp
  src/learning/vertex_split_collapse.cpp
  src/learning/trainer.cpp
  src/topology/cut_out.cpp
  src/topology/coalescing.cpp
  src/topology/topology_learning.cpp
  src/topology/cleanup.cpp
  src/topology/small_handles.cpp
  src/refinement/feature_planes.cpp
  src/refinement/discontinuity_vertices.cpp
  src/refinement/sharp_features.cpp
  src/refinement/granularity.cpp
  src/refinement/least_squares_fit.cpp
  src/refinement/untangle.cpp
  src/engine.cpp
  src/depth/camera_model.cpp
  src/depth/depth_field.cpp
  src/depth/depth_regions.cpp
  src/depth/depth_fit.cpp
  src/depth/image_mesh.cpp
  src/depth/depth_mesher.cpp
  src/output_attributes.cpp
  src/smart_growing_cells.cpp
)
pcl_sgc_add_library(pcl_sgc_io io src/io/point_io.cpp src/io/mesh_io.cpp
  src/io/mesh_readers.cpp src/io/mesh_writers.cpp)
target_link_libraries(pcl_sgc_io PUBLIC pcl_sgc) # readPointsSubsampled() keeps a ReservoirSampler's subsample
pcl_sgc_add_library(pcl_sgc_eval eval
  src/eval/edge_table.cpp
  src/eval/statistics.cpp
  src/eval/nearest_points.cpp
  src/eval/topology_metrics.cpp
  src/eval/quality_metrics.cpp
  src/eval/granularity.cpp
  src/eval/distance_metrics.cpp
  src/eval/feature_distances.cpp
  src/eval/view_metrics.cpp
  src/eval/mesh_metrics.cpp
)
target_link_libraries(pcl_sgc_eval PUBLIC pcl_sgc) # evaluateMesh() counts self-intersections

# ---------------------------------------------------------------------------
if(PCL_SGC_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(PCL_SGC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

include(PclSgcInstall)

# ---------------------------------------------------------------------------
# libFuzzer targets (fuzz/; run with fuzz/run_fuzzers.sh). Clang only.
option(PCL_SGC_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(PCL_SGC_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(fuzz)
  else()
    message(WARNING "PCL_SGC_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++); fuzzers not built")
  endif()
endif()
