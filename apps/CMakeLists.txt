# Command-line tools (PCL tools/ conventions) and the benchmark; common/ is what they share.
add_subdirectory(common)

function(pcl_sgc_add_app name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pcl_sgc::pcl_sgc pcl_sgc::io pcl_sgc::eval
    pcl_sgc_apps_common)
  pcl_sgc_set_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

pcl_sgc_add_app(pcl_sgc_reconstruct reconstruct/main.cpp reconstruct/reconstruction.cpp)
pcl_sgc_add_app(pcl_sgc_evaluate pcl_sgc_evaluate.cpp)
pcl_sgc_add_app(pcl_sgc_benchmark pcl_sgc_benchmark.cpp)
pcl_sgc_add_app(pcl_sgc_make_cloud pcl_sgc_make_cloud.cpp)
pcl_sgc_add_app(pcl_sgc_render pcl_sgc_render.cpp)
# Offscreen mesh renderer: VTK comes with PCL's find_package. VTK 9 registers the OpenGL2
# implementations of the rendering classes only through vtk_module_autoinit.
target_link_libraries(pcl_sgc_render PRIVATE pcl_sgc_apps_vtk VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::FiltersCore VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS pcl_sgc_render MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
pcl_sgc_add_app(pcl_sgc_compare pcl_sgc_compare.cpp compare/child_process.cpp
  compare/normals.cpp compare/surface_distance.cpp)
pcl_sgc_add_app(pcl_sgc_example_pipeline example_pipeline.cpp)
# Optional: CGAL's advancing-front reconstruction as pcl_sgc_compare's "afront" method
# (Debian: apt-get install libcgal-dev). After PCL's find, which makes VTK's MPI::MPI_C.
# A library of its own, so that only its translation unit sees CGAL's headers and flags.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_library(pcl_sgc_compare_afront STATIC compare/advancing_front.cpp)
  target_link_libraries(pcl_sgc_compare_afront PUBLIC pcl_sgc_apps_common PRIVATE CGAL::CGAL)
  pcl_sgc_set_warnings(pcl_sgc_compare_afront)
  target_link_libraries(pcl_sgc_compare PRIVATE pcl_sgc_compare_afront)
  target_compile_definitions(pcl_sgc_compare PRIVATE PCL_SGC_HAVE_CGAL=1)
  message(STATUS "CGAL ${CGAL_VERSION}: pcl_sgc_compare runs CGAL's advancing front (afront)")
else()
  message(STATUS "CGAL not found: pcl_sgc_compare without the advancing front (afront)")
endif()
