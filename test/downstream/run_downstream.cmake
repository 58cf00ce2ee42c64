# Run with `cmake -P` by the ctest test pcl_sgc_downstream_install (see
# downstream_test.cmake), which passes:
#   PCL_SGC_BINARY_DIR     the pcl_sgc build tree to install
#   DOWNSTREAM_SOURCE_DIR  this directory (the consumer project)
#   DOWNSTREAM_WORK_DIR    scratch directory; its prefix/ and build/ are recreated
#   DOWNSTREAM_CONFIG      build configuration ($<CONFIG>) of the pcl_sgc build
#   DOWNSTREAM_GENERATOR, DOWNSTREAM_GENERATOR_PLATFORM, DOWNSTREAM_GENERATOR_TOOLSET,
#   DOWNSTREAM_MAKE_PROGRAM, DOWNSTREAM_C_COMPILER, DOWNSTREAM_CXX_COMPILER
#                          the pcl_sgc build's generator and compilers, reused
# Optional, for the shared-library test:
#   DOWNSTREAM_LIBRARY_SOURCE_DIR  configure this pcl_sgc source tree anew (library only,
#                          BUILD_SHARED_LIBS=ON, tests off and GoogleTest unfindable),
#                          build it in <work>/library and install that instead of
#                          PCL_SGC_BINARY_DIR; the consumer must then load libpcl_sgc.so,
#                          (the pkg-config consumer below runs for both builds).
# Steps: cmake --install into <work>/prefix; configure the consumer with
# CMAKE_PREFIX_PATH=<work>/prefix; check that it found pcl_sgc in the prefix (not
# the build tree); build it; run it. Any failure is a FATAL_ERROR (exit code 1).
cmake_minimum_required(VERSION 3.16)

foreach(var PCL_SGC_BINARY_DIR DOWNSTREAM_SOURCE_DIR DOWNSTREAM_WORK_DIR
            DOWNSTREAM_GENERATOR DOWNSTREAM_CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_downstream.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix ${DOWNSTREAM_WORK_DIR}/prefix)
set(build ${DOWNSTREAM_WORK_DIR}/build)
file(REMOVE_RECURSE ${prefix} ${build})
file(MAKE_DIRECTORY ${prefix} ${build})

# A multi-config generator gives a real configuration; a single-config build
# without CMAKE_BUILD_TYPE gives an empty one.
set(config_args)
if(DOWNSTREAM_CONFIG)
  set(config_args --config ${DOWNSTREAM_CONFIG})
endif()

function(run_step name)
  message(STATUS "downstream: ${name}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "downstream: ${name} failed (${rc})")
  endif()
endfunction()

set(installed_build ${PCL_SGC_BINARY_DIR})
if(DOWNSTREAM_LIBRARY_SOURCE_DIR)
  set(installed_build ${DOWNSTREAM_WORK_DIR}/library)
  file(REMOVE_RECURSE ${installed_build})
  run_step("configure the shared library"
    ${CMAKE_COMMAND} -S ${DOWNSTREAM_LIBRARY_SOURCE_DIR} -B ${installed_build}
    -G ${DOWNSTREAM_GENERATOR} -DCMAKE_CXX_COMPILER=${DOWNSTREAM_CXX_COMPILER}
    -DCMAKE_C_COMPILER=${DOWNSTREAM_C_COMPILER} -DCMAKE_BUILD_TYPE=${DOWNSTREAM_CONFIG}
    -DBUILD_SHARED_LIBS=ON -DPCL_SGC_BUILD_APPS=OFF -DPCL_SGC_BUILD_TESTS=OFF
    -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON)
  run_step("build the shared library" ${CMAKE_COMMAND} --build ${installed_build} ${config_args})
endif()
run_step("install pcl_sgc into ${prefix}"
  ${CMAKE_COMMAND} --install ${installed_build} --prefix ${prefix} ${config_args})

set(configure_args
  -S ${DOWNSTREAM_SOURCE_DIR} -B ${build}
  -G ${DOWNSTREAM_GENERATOR}
  -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_CXX_COMPILER=${DOWNSTREAM_CXX_COMPILER}
  # Only the prefix may provide pcl_sgc: no user or system package registry.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
if(DOWNSTREAM_C_COMPILER)
  list(APPEND configure_args -DCMAKE_C_COMPILER=${DOWNSTREAM_C_COMPILER})
endif()
if(DOWNSTREAM_GENERATOR_PLATFORM)
  list(APPEND configure_args -A ${DOWNSTREAM_GENERATOR_PLATFORM})
endif()
if(DOWNSTREAM_GENERATOR_TOOLSET)
  list(APPEND configure_args -T ${DOWNSTREAM_GENERATOR_TOOLSET})
endif()
if(DOWNSTREAM_MAKE_PROGRAM)
  list(APPEND configure_args -DCMAKE_MAKE_PROGRAM=${DOWNSTREAM_MAKE_PROGRAM})
endif()
if(DOWNSTREAM_CONFIG)
  list(APPEND configure_args -DCMAKE_BUILD_TYPE=${DOWNSTREAM_CONFIG})
endif()
run_step("configure ${DOWNSTREAM_SOURCE_DIR}" ${CMAKE_COMMAND} ${configure_args})

# The consumer must have used the installed package, not this build tree.
file(STRINGS ${build}/CMakeCache.txt found_dir REGEX "^pcl_sgc_DIR:")
string(REGEX REPLACE "^pcl_sgc_DIR:[A-Z]+=" "" found_dir "${found_dir}")
get_filename_component(found_dir "${found_dir}" REALPATH)
get_filename_component(real_prefix "${prefix}" REALPATH)
string(FIND "${found_dir}/" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "downstream: found pcl_sgc in '${found_dir}', not under '${real_prefix}'")
endif()
message(STATUS "downstream: pcl_sgc_DIR=${found_dir}")

run_step("build" ${CMAKE_COMMAND} --build ${build} ${config_args})

set(exe)
foreach(candidate ${build}/pcl_sgc_downstream ${build}/${DOWNSTREAM_CONFIG}/pcl_sgc_downstream
                  ${build}/pcl_sgc_downstream.exe ${build}/${DOWNSTREAM_CONFIG}/pcl_sgc_downstream.exe)
  if(NOT exe AND EXISTS ${candidate} AND NOT IS_DIRECTORY ${candidate})
    set(exe ${candidate})
  endif()
endforeach()
if(NOT exe)
  message(FATAL_ERROR "downstream: built, but no pcl_sgc_downstream executable in ${build}")
endif()
run_step("run ${exe}" ${exe})

if(DOWNSTREAM_LIBRARY_SOURCE_DIR)
  # The executable must use the installed shared library, not a static copy.
  execute_process(COMMAND ldd ${exe} OUTPUT_VARIABLE linked RESULT_VARIABLE rc)
  string(REGEX MATCH "libpcl_sgc\\.so[^ ]* => ${real_prefix}/" uses_shared "${linked}")
  if(NOT rc EQUAL 0 OR NOT uses_shared)
    message(FATAL_ERROR "downstream: ${exe} does not load libpcl_sgc.so from ${real_prefix}:\n${linked}")
  endif()
endif()

# pkg-config alone, as a Makefile user would: pkg-config --cflags --libs pcl_sgc (the
# static build, and the shared one in the shared-library test).
find_program(PKG_CONFIG_EXECUTABLE pkg-config)
if(NOT PKG_CONFIG_EXECUTABLE)
  message(FATAL_ERROR "downstream: pkg-config is not installed")
endif()
file(GLOB_RECURSE pc_file ${prefix}/pcl_sgc.pc)
if(NOT pc_file)
  message(FATAL_ERROR "downstream: no pcl_sgc.pc installed under ${prefix}")
endif()
get_filename_component(pc_dir "${pc_file}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --cflags --libs pcl_sgc
  OUTPUT_VARIABLE pc_flags OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "downstream: pkg-config --cflags --libs pcl_sgc failed")
endif()
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
get_filename_component(libdir "${pc_dir}" DIRECTORY)
run_step("compile with pkg-config"
  ${DOWNSTREAM_CXX_COMPILER} -std=c++17 -O1 ${DOWNSTREAM_SOURCE_DIR}/main.cpp
  -o ${build}/pcl_sgc_downstream_pkgconfig ${pc_flags} -Wl,-rpath,${libdir})
run_step("run the pkg-config build" ${build}/pcl_sgc_downstream_pkgconfig)
message(STATUS "downstream: passed")
