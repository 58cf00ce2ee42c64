#!/usr/bin/env bash
# README command 1: on a fresh Debian 12 machine, installs what is missing, builds
# pcl_sgc (Release, in build/) and reconstructs the Stanford bunny:
#   data/bunny.pcd  ->  bunny_mesh.ply   (then prints the mesh's evaluation)
#
# Environment (all optional): PCL_SGC_BUILD_DIR, CMAKE_BUILD_TYPE,
# PCL_SGC_CMAKE_ARGS, PCL_SGC_JOBS (see scripts/build.sh).
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

bash scripts/install_dependencies.sh
bash scripts/build.sh

build_dir="${PCL_SGC_BUILD_DIR:-build}"
echo "== reconstruct: data/bunny.pcd -> bunny_mesh.ply"
"${build_dir}/apps/pcl_sgc_reconstruct" data/bunny.pcd bunny_mesh.ply
echo "== evaluate: bunny_mesh.ply against data/bunny.pcd"
"${build_dir}/apps/pcl_sgc_evaluate" data/bunny.pcd bunny_mesh.ply
