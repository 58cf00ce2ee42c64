# Finds pcl_sgc's dependencies, all from Debian 12 packages (libpcl-dev pulls in
# FLANN, Eigen, Boost and VTK).
include(GNUInstallDirs)

# Debian 12's VTK exports targets that reference MPI::MPI_C; the target must
# exist before PCL's config loads VTK, or generation fails.
find_package(MPI QUIET COMPONENTS C)

find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features filters surface)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
