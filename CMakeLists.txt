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

# ---------------------------------------------------------------------------
# The library: a non-template engine compiled once, plus explicit
# instantiations of the pcl::SmartGrowingCells facade for common point types.
add_library(pcl_sgc
  src/assert.cpp
  src/parameters.cpp
  src/neural_mesh.cpp
  src/signal_counters.cpp
  src/winner_index.cpp
  src/ring_cache.cpp
  src/sample_index.cpp
  src/alias_table.cpp
  src/cut_out.cpp
  src/coalescing.cpp
  src/seed_surface.cpp
  src/creases.cpp
  src/trainer.cpp
  src/engine.cpp
  src/mesh_metrics.cpp
  src/point_io.cpp
  src/smart_growing_cells.cpp
)
add_library(pcl_sgc::pcl_sgc ALIAS pcl_sgc)
target_compile_features(pcl_sgc PUBLIC cxx_std_17)
set_target_properties(pcl_sgc PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(pcl_sgc PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(pcl_sgc SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(pcl_sgc PUBLIC ${PCL_LIBRARIES})
target_compile_definitions(pcl_sgc PUBLIC ${PCL_DEFINITIONS})
if(PCL_SGC_EXPENSIVE_CHECKS)
  target_compile_definitions(pcl_sgc PUBLIC PCL_SGC_EXPENSIVE_CHECKS=1)
endif()
pcl_sgc_set_warnings(pcl_sgc)
pcl_sgc_apply_sanitizers(pcl_sgc)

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
