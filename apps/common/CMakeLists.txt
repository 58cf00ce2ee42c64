# What the command-line tools share: the command line (option tables, strict numbers,
# positional arguments, output-path checks, help, the options of pcl::sgc::Parameters),
# finite-point filtering, loaded clouds as typed PCL clouds in a local frame, Stanford range
# scans, the sample budget of an input file, the voxel-grid leaf check, pcl::OrganizedFastMesh as the tools run it and, for the renderer, a mesh as vtkPolyData.
add_library(pcl_sgc_apps_common STATIC cloud_conversion.cpp command_line.cpp finite_points.cpp
  organized_fast_mesh.cpp parameter_options.cpp range_scans.cpp sampled_input.cpp voxel_leaf.cpp)
target_include_directories(pcl_sgc_apps_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pcl_sgc_apps_common PUBLIC pcl_sgc::pcl_sgc pcl_sgc::io)
pcl_sgc_set_warnings(pcl_sgc_apps_common)

add_library(pcl_sgc_apps_vtk STATIC vtk_mesh.cpp)
target_link_libraries(pcl_sgc_apps_vtk PUBLIC pcl_sgc_apps_common VTK::CommonCore
  VTK::CommonDataModel)
pcl_sgc_set_warnings(pcl_sgc_apps_vtk)
