#!/usr/bin/env bash
# README command 2: on a fresh Debian 12 machine, installs what is missing, builds
# pcl_sgc (Release, in build/) and runs the whole test suite with CTest.
# Exits non-zero when anything fails (including when CTest finds no test).
#
# Environment (all optional): PCL_SGC_BUILD_DIR, CMAKE_BUILD_TYPE,
# PCL_SGC_CMAKE_ARGS, PCL_SGC_JOBS (see scripts/build.sh), and
#   PCL_SGC_CTEST_ARGS   extra CTest arguments, space separated, e.g. "-LE slow"
#                        (exclude tests labelled slow), "-R Mesh", "-j2"
# CTest's output is also written to <build dir>/ctest.log.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

build_dir="${PCL_SGC_BUILD_DIR:-build}"
rm -f "${build_dir}/ctest.log" # never report a previous run's results

bash scripts/install_dependencies.sh
bash scripts/build.sh

ctest_args=()
if [[ -n "${PCL_SGC_CTEST_ARGS:-}" ]]; then
  read -r -a ctest_args <<< "${PCL_SGC_CTEST_ARGS}"
fi

echo "== test: ${build_dir} ${ctest_args[*]:-}"
start=${SECONDS}
ctest --test-dir "${build_dir}" --output-on-failure --no-tests=error \
  --parallel "${PCL_SGC_JOBS:-$(nproc)}" "${ctest_args[@]}" 2>&1 \
  | tee "${build_dir}/ctest.log"
echo "== test took $((SECONDS - start)) s"
