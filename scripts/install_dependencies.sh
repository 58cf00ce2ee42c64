#!/usr/bin/env bash
# Installs the Debian 12 packages that pcl_sgc needs to build, test and run.
# Shared by scripts/setup_and_run.sh and scripts/setup_and_test.sh (and so by .ci/run).
#
# Only what dpkg-query reports as missing is installed: on a machine that has
# everything, this script installs nothing and does not touch the network.
# Runs apt-get as root, or through sudo when not root.
#
# Environment:
#   PCL_SGC_EXTRA_PACKAGES  extra Debian packages to install (space separated)
set -euo pipefail

# build-essential: g++ and make;  cmake: CMake + CTest;  libpcl-dev: PCL 1.13 with
# its Boost, Eigen, FLANN and VTK development packages;  libgtest-dev: GoogleTest;
# xvfb + xauth: a virtual X display (xvfb-run) for anything that touches VTK
# rendering;  pkg-config: used by the CMake find modules PCL relies on.
packages=(build-essential cmake pkg-config libpcl-dev libgtest-dev xvfb xauth)
if [[ -n "${PCL_SGC_EXTRA_PACKAGES:-}" ]]; then
  read -r -a extra_packages <<< "${PCL_SGC_EXTRA_PACKAGES}"
  packages+=("${extra_packages[@]}")
fi

is_installed() {
  [[ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null || true)" == "install ok installed" ]]
}

missing=()
for pkg in "${packages[@]}"; do
  if ! is_installed "${pkg}"; then
    missing+=("${pkg}")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_dependencies: all packages present (${packages[*]})"
  exit 0
fi

if [[ "$(id -u)" -eq 0 ]]; then
  as_root=()
elif command -v sudo > /dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install_dependencies: missing ${missing[*]}, and not root and no sudo" >&2
  exit 1
fi

echo "install_dependencies: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -q --no-install-recommends "${missing[@]}"

for pkg in "${missing[@]}"; do
  if ! is_installed "${pkg}"; then
    echo "install_dependencies: ${pkg} is still not installed" >&2
    exit 1
  fi
done
echo "install_dependencies: done"
