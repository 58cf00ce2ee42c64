# A minimal project that uses an installed pcl_sgc the way a user would:
#   cmake -S test/downstream -B build-downstream -DCMAKE_PREFIX_PATH=<install prefix>
# Built and run by the ctest test pcl_sgc_downstream_install (run_downstream.cmake).
cmake_minimum_required(VERSION 3.16)
# C++ only, as a typical user's project: pcl_sgc's package configuration itself
# enables C when PCL's Debian 12 VTK needs FindMPI's MPI::MPI_C target.
project(pcl_sgc_downstream LANGUAGES CXX)

find_package(pcl_sgc REQUIRED)
message(STATUS "pcl_sgc ${pcl_sgc_VERSION} from ${pcl_sgc_DIR}")

add_executable(pcl_sgc_downstream main.cpp)
target_link_libraries(pcl_sgc_downstream PRIVATE pcl_sgc::pcl_sgc pcl_sgc::io pcl_sgc::eval)
