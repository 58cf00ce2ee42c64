#!/usr/bin/env bash
# Issue 21's noise-relative crease bound on the noisy ABC scan
# (/work/shared/data/abc_points2surf_scan): meshes it with pcl_sgc_reconstruct at
# the default vertex count and at 3,000 and 10,000, with sharp features on and off,
# and scores each mesh against the ground truth along the truth's sharp edges
# (pcl_sgc_evaluate -truth: pcl::sgc::computeFeatureDistances, 30 degrees, band 1).
# Prints one Markdown table.
#   bash bench/abc_creases.sh [BUILD_DIR]
# BUILD_DIR defaults to build (a Release build with apps). DATA (default
# /work/shared/data) holds abc_points2surf_scan; VERTICES (default "0 3000 10000",
# 0 = the default count) the sizes; SEED (default 1) the engine seed.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${repo_root}/build}"
data="${DATA:-/work/shared/data}"
read -r -a sizes <<< "${VERTICES:-0 3000 10000}"
seed="${SEED:-1}"
abc="${data}/abc_points2surf_scan/00011084_fddd53ce45f640f3ab922328_trimesh_019"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

# The samples' RMS distance from the true surface: samples->mesh of the truth.
sample_rms="$("${build}/apps/pcl_sgc_evaluate" "${abc}.xyz" "${abc}.gt_mesh.ply" 2>/dev/null |
  sed -n 's/^distance: samples->mesh rms \([0-9.e-]*\) .*/\1/p')"

echo "Measured with \`bash bench/abc_creases.sh\` on $(date -u +%Y-%m-%d) at $(git -C "${repo_root}" rev-parse --short HEAD), seed ${seed}; the samples lie ${sample_rms} RMS from the true surface."
echo "Near creases: the mesh points within one mean edge length of the truth's sharp edges (normals over 30 degrees apart) that a sample sees, their distance to the truth (max is at most 1 edge by construction); bound: max(0.5, 3 x sample RMS / mean edge)."
echo
echo "| vertices | sharp features | mean edge | sample RMS (edges) | bound (edges) | near creases max | near creases RMS | creases->mesh RMS | mesh->truth RMS | non-manifold edges | self-intersecting pairs | time (s) |"
echo "| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for vertices in "${sizes[@]}"; do
  for sharp in 1 0; do
    mesh="${work}/abc_${vertices}_${sharp}.ply"
    size_args=()
    [[ "${vertices}" != 0 ]] && size_args=(-vertices "${vertices}")
    log="$("${build}/apps/pcl_sgc_reconstruct" "${abc}.xyz" "${mesh}" -seed "${seed}" \
      -sharp_features "${sharp}" "${size_args[@]}" 2>&1)"
    count="$(sed -n 's/^Time: .* vertices: \([0-9]*\),.*/\1/p' <<< "${log}")"
    seconds="$(sed -n 's/^Time: \([0-9.]*\) s,.*/\1/p' <<< "${log}")"
    non_manifold="$(sed -n 's/^Topology: .*non-manifold edges \([0-9]*\),.*/\1/p' <<< "${log}")"
    intersecting="$(sed -n 's/^Topology: .*self-intersecting face pairs \([0-9]*\),.*/\1/p' <<< "${log}")"
    score="$("${build}/apps/pcl_sgc_evaluate" "${abc}.xyz" "${mesh}" -truth "${abc}.gt_mesh.ply" 2>/dev/null)"
    edge="$(sed -nE 's/^truth: .*; mean edge ([0-9.e-]+)$/\1/p' <<< "${score}")"
    creases="$(sed -nE 's/.*seen features->mesh max .* rms [0-9.e-]+ \(([0-9.]+) edges\);.*/\1/p' <<< "${score}")"
    near_max="$(sed -nE 's/.*points\) max [0-9.e-]+ \(([0-9.]+) edges\), rms.*/\1/p' <<< "${score}")"
    near_rms="$(sed -nE 's/.*points\) max .* rms [0-9.e-]+ \(([0-9.]+) edges\)$/\1/p' <<< "${score}")"
    everywhere="$(sed -nE 's/.*mesh->truth everywhere .* rms [0-9.e-]+ \(([0-9.]+) edges\)$/\1/p' <<< "${score}")"
    awk -v v="${count}" -v sf="${sharp}" -v rms="${sample_rms}" -v h="${edge}" -v nm="${non_manifold}" \
      -v si="${intersecting}" -v t="${seconds}" -v near_max="${near_max}" -v near_rms="${near_rms}" \
      -v creases="${creases}" -v everywhere="${everywhere}" 'BEGIN {
        e = rms / h; bound = (3 * e > 0.5) ? 3 * e : 0.5
        printf "| %s | %s | %.4f | %.2f | %.2f | %s | %s | %s | %s | %s | %s | %s |\n",
          v, (sf == 1 ? "on" : "off"), h, e, bound, near_max, near_rms, creases, everywhere, nm, si, t }'
  done
done
