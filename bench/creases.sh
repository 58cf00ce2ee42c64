#!/usr/bin/env bash
# The curved-crease benchmark of issue 21: three machined parts whose creases are
# curved (test/procedural_parts.h: a capped cylinder, a cylinder through a plate, a box
# with one filleted edge), sampled by pcl_sgc_make_shape, meshed by pcl_sgc_reconstruct
# with its defaults at 2,000, 5,000 and 10,000 vertices and scored against the exact
# creases by pcl_sgc_score_part. Prints one Markdown table.
#   bash bench/creases.sh [BUILD_DIR]
# BUILD_DIR defaults to build (a Release build with apps and tests). POINTS (default
# 40000) samples per part; SEEDS (default 3) engine seeds per size; ARGS="..." adds
# options to every run (e.g. ARGS="-sharp_features 0").
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${repo_root}/build}"
points="${POINTS:-40000}"
seeds="${SEEDS:-3}"
read -r -a extra <<< "${ARGS:-}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

echo "Measured with \`bash bench/creases.sh\` on $(date -u +%Y-%m-%d) at $(git -C "${repo_root}" rev-parse --short HEAD), ${points} samples per part, seeds 1-${seeds}${ARGS:+, \`${ARGS}\`}."
echo "Distances in mean edge lengths of the mesh: the largest from a crease point to the mesh, and from a mesh vertex within one edge length of a crease to the surface."
echo "Dihedral: over the crease points (every quarter edge length, none within an edge length of a corner), |the largest dihedral angle of the mesh edges passing within 0.35 edge lengths - the crease's 90 degrees|."
echo
echo "| part | vertices | seed | crease->mesh | mesh->truth | dihedral error max | crease points off by > 15 deg | fillet dihedral max | clean |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | --- |"
for part in capped_cylinder cylinder_through_plate filleted_box; do
  "${build}/test/pcl_sgc_make_shape" "${part}" "${points}" 1 "${work}/${part}.xyz"
  for vertices in 2000 5000 10000; do
    for seed in $(seq 1 "${seeds}"); do
      mesh="${work}/${part}_${vertices}_${seed}.ply"
      topology="$("${build}/apps/pcl_sgc_reconstruct" "${work}/${part}.xyz" "${mesh}" -vertices "${vertices}" \
        -seed "${seed}" "${extra[@]}" 2>&1 | grep '^Topology:' || true)"
      clean="$(sed -n 's/.*clean \(yes\|no\).*/\1/p' <<< "${topology}")"
      score="$("${build}/test/pcl_sgc_score_part" "${part}" "${mesh}")"
      sed -E "s/^creases: ([0-9]+) points, crease->mesh max ([0-9.]+), mesh->truth near creases max ([0-9.]+) \(edge lengths\), dihedral error max ([0-9.]+) deg at \(([^)]*)\), ([0-9]+) points off by > 15 deg; fillet: dihedral max ([0-9.]+) deg.*/| ${part} | ${vertices} | ${seed} | \2 | \3 | \4 | \6 of \1 | \7 | ${clean:-failed} |/" <<< "${score}"
    done
  done
done
