# Installs headers, the library and an exported pcl_sgc:: package configuration.
include(CMakePackageConfigHelpers)

install(TARGETS pcl_sgc pcl_sgc_io pcl_sgc_eval EXPORT pcl_sgcTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/pcl_sgc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/pcl_sgc/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcl_sgc)

# pkg-config: <libdir>/pkgconfig/pcl_sgc.pc, its prefix relative to itself.
file(RELATIVE_PATH PCL_SGC_PC_PREFIX_FROM_PCDIR
  ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" PCL_SGC_PC_PREFIX_FROM_PCDIR "${PCL_SGC_PC_PREFIX_FROM_PCDIR}")
# Relative to the prefix also when CMAKE_INSTALL_LIBDIR or _INCLUDEDIR were given absolute.
file(RELATIVE_PATH PCL_SGC_PC_LIBDIR ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH PCL_SGC_PC_INCLUDEDIR ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_INCLUDEDIR})
# A static pcl_sgc_io calls VTK's writers and readers itself, and PCL's .pc files do not
# list VTK: a static build's Libs name the VTK libraries it uses (their files, as Debian
# ships no VTK .pc files).
set(PCL_SGC_PC_LIBS "")
if(NOT BUILD_SHARED_LIBS)
  foreach(module IOLegacy IOGeometry IOCore CommonExecutionModel CommonDataModel CommonMisc CommonCore)
    string(APPEND PCL_SGC_PC_LIBS " $<TARGET_LINKER_FILE:VTK::${module}>")
  endforeach()
endif()
# The targets' public compile and link options (pcl_sgc_apply_sanitizers(), the expensive
# checks' definition) belong to a pkg-config consumer as much as to a CMake one.
set(PCL_SGC_PC_CFLAGS "")
if(PCL_SGC_SANITIZE)
  string(APPEND PCL_SGC_PC_CFLAGS " -fsanitize=address,undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1")
  string(APPEND PCL_SGC_PC_LIBS " -fsanitize=address,undefined")
endif()
if(PCL_SGC_EXPENSIVE_CHECKS)
  string(APPEND PCL_SGC_PC_CFLAGS " -DPCL_SGC_EXPENSIVE_CHECKS=1")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/pcl_sgc.pc.in ${PROJECT_BINARY_DIR}/pcl_sgc.pc.in @ONLY)
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/pcl_sgc.pc INPUT ${PROJECT_BINARY_DIR}/pcl_sgc.pc.in)
install(FILES ${PROJECT_BINARY_DIR}/pcl_sgc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

set(PCL_SGC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_sgc)
install(EXPORT pcl_sgcTargets NAMESPACE pcl_sgc:: DESTINATION ${PCL_SGC_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pcl_sgcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pcl_sgcConfig.cmake INSTALL_DESTINATION ${PCL_SGC_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pcl_sgcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pcl_sgcConfig.cmake ${PROJECT_BINARY_DIR}/pcl_sgcConfigVersion.cmake
  DESTINATION ${PCL_SGC_CMAKE_DIR})
