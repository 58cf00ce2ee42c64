#!/usr/bin/env bash
# Configures and builds pcl_sgc (the library, and by default the apps and tests).
# Called by scripts/setup_and_run.sh and scripts/setup_and_test.sh after
# scripts/install_dependencies.sh; can be run alone on a machine that has the
# dependencies.
#
# Environment (all optional):
#   PCL_SGC_BUILD_DIR    build directory, relative to the repository root or absolute
#                        (default: build)
#   CMAKE_BUILD_TYPE     Release (default), Debug, RelWithDebInfo, ...
#   PCL_SGC_CMAKE_ARGS   extra arguments for the configure step, space separated,
#                        e.g. "-DPCL_SGC_SANITIZE=ON -DPCL_SGC_BUILD_APPS=OFF"
#   PCL_SGC_JOBS         parallel build jobs (default: all cores, from nproc)
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

build_dir="${PCL_SGC_BUILD_DIR:-build}"
build_type="${CMAKE_BUILD_TYPE:-Release}"
jobs="${PCL_SGC_JOBS:-$(nproc 2>/dev/null || echo 2)}"
extra_args=()
if [[ -n "${PCL_SGC_CMAKE_ARGS:-}" ]]; then
  read -r -a extra_args <<< "${PCL_SGC_CMAKE_ARGS}"
fi

echo "== configure: ${build_dir} (${build_type}) ${extra_args[*]:-}"
start=${SECONDS}
cmake -S . -B "${build_dir}" -DCMAKE_BUILD_TYPE="${build_type}" "${extra_args[@]}"
echo "== configure took $((SECONDS - start)) s"

echo "== build: ${build_dir} with ${jobs} jobs"
start=${SECONDS}
cmake --build "${build_dir}" --parallel "${jobs}"
echo "== build took $((SECONDS - start)) s"
