# libFuzzer targets (clang only; enabled with -DPCL_SGC_BUILD_FUZZERS=ON).
# fuzz/run_fuzzers.sh configures build-fuzz/ with them and runs each one.
#
# The library is instrumented for coverage (fuzzer-no-link) so libFuzzer sees
# its branches; each target links the libFuzzer driver. AddressSanitizer and
# UndefinedBehaviorSanitizer are on for the targets; configure with
# -DPCL_SGC_SANITIZE=ON (as run_fuzzers.sh does) to have them in the library too.
foreach(lib pcl_sgc pcl_sgc_io pcl_sgc_eval)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

foreach(name fuzz_reconstruct fuzz_point_file)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pcl_sgc::pcl_sgc pcl_sgc::io pcl_sgc::eval)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  pcl_sgc_set_warnings(${name})
endforeach()
