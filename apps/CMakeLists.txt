# Command-line tools (PCL tools/ conventions) and the benchmark.
function(pcl_sgc_add_app name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pcl_sgc::pcl_sgc)
  pcl_sgc_set_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

pcl_sgc_add_app(pcl_sgc_reconstruct pcl_sgc_reconstruct.cpp)
pcl_sgc_add_app(pcl_sgc_evaluate pcl_sgc_evaluate.cpp)
pcl_sgc_add_app(pcl_sgc_benchmark pcl_sgc_benchmark.cpp)
