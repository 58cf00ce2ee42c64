# Included from test/CMakeLists.txt. Adds the ctest test "pcl_sgc_downstream_install"
# (label: install): installs this build into a private prefix under the build
# directory, then configures, builds and runs test/downstream/ as a separate
# project that finds the installed package with find_package(pcl_sgc REQUIRED).
# The work is done by run_downstream.cmake, run with `cmake -P`.

set(_pcl_sgc_downstream_work_dir ${CMAKE_CURRENT_BINARY_DIR}/downstream)

add_test(NAME pcl_sgc_downstream_install
  COMMAND ${CMAKE_COMMAND}
    -DPCL_SGC_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_LIST_DIR}
    -DDOWNSTREAM_WORK_DIR=${_pcl_sgc_downstream_work_dir}
    -DDOWNSTREAM_CONFIG=$<CONFIG>
    -DDOWNSTREAM_GENERATOR=${CMAKE_GENERATOR}
    -DDOWNSTREAM_GENERATOR_PLATFORM=${CMAKE_GENERATOR_PLATFORM}
    -DDOWNSTREAM_GENERATOR_TOOLSET=${CMAKE_GENERATOR_TOOLSET}
    -DDOWNSTREAM_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DDOWNSTREAM_C_COMPILER=${CMAKE_C_COMPILER}
    -DDOWNSTREAM_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_LIST_DIR}/run_downstream.cmake)
set_tests_properties(pcl_sgc_downstream_install PROPERTIES
  LABELS install
  TIMEOUT 900
  # Runs `cmake --install` of the whole build: no other test may depend on its outputs.
  RESOURCE_LOCK pcl_sgc_install_prefix)

# The same consumer against a shared-library build of this source tree, configured
# without tests (and with GoogleTest made unfindable), and once more with pkg-config.
# It compiles the library a second time: label shared, which CI's sanitizer job leaves out
# (the release job runs it; the invariants job's "-L slow" does not pick it).
add_test(NAME pcl_sgc_downstream_shared
  COMMAND ${CMAKE_COMMAND}
    -DPCL_SGC_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DDOWNSTREAM_LIBRARY_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_LIST_DIR}
    -DDOWNSTREAM_WORK_DIR=${_pcl_sgc_downstream_work_dir}-shared
    -DDOWNSTREAM_CONFIG=$<CONFIG>
    -DDOWNSTREAM_GENERATOR=${CMAKE_GENERATOR}
    -DDOWNSTREAM_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DDOWNSTREAM_C_COMPILER=${CMAKE_C_COMPILER}
    -DDOWNSTREAM_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_LIST_DIR}/run_downstream.cmake)
set_tests_properties(pcl_sgc_downstream_shared PROPERTIES
  LABELS "install;shared"
  TIMEOUT 1800)

unset(_pcl_sgc_downstream_work_dir)
