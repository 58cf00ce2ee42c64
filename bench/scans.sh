#!/usr/bin/env bash
# Every file of the shared data meshed with the defaults (issue 17's acceptance for
# real scans): `pcl_sgc_reconstruct FILE out.ply`, then `pcl_sgc_evaluate FILE out.ply
# -json`. Prints one Markdown table: points, vertices, components (and those holding
# under 1 % of the faces), boundary loops, self-intersecting face pairs, non-manifold
# edges and the tool's reconstruction time.
#   bash bench/scans.sh [DATA_DIR] [BUILD_DIR]
# DATA_DIR defaults to ../shared/data, BUILD_DIR to build (a Release build with apps).
# ONLY=REGEX runs the inputs whose label matches; ARGS="..." adds options to every run.
# fertility.off is read as the x y z of its vertices (the tools read no .off clouds).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${1:-${repo_root}/../shared/data}"
build="${2:-${repo_root}/build}"
apps="${build}/apps"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

awk 'NR == 2 { n = $1 } NR > 2 && NR <= 2 + n { print $1, $2, $3 }' \
  "${data}/aimshape_fertility/fertility.off" > "${work}/fertility.xyz"
bunny="${data}/stanford_bunny"
abc="${data}/abc_points2surf_scan/00011084_fddd53ce45f640f3ab922328_trimesh_019"
# label|file|one connected surface (yes: issue 17 allows at most 2 small components; the
# reasons for each no are in bench/SCANS.md)
inputs=(
  "room scan|${data}/pcl_room_scan/room_scan1.pcd|yes"
  "outdoor min-cut|${data}/pcl_outdoor_mincut/min_cut_segmentation_tutorial.pcd|no"
  "ISPRS tile|${data}/isprs_terrain_samp11/samp11-utm.pcd|no"
  "ISPRS ground|${data}/isprs_terrain_samp11/samp11-utm-ground.pcd|no"
  "ABC scan|${abc}.xyz|yes"
  "ABC truth vertices|${abc}.gt_mesh.ply|yes"
  "fertility vertices|${work}/fertility.xyz|yes"
  "buddha res3|${data}/stanford_happy_buddha_res3/happy_vrip_res3.ply|yes"
  "lucy 5k|${data}/stanford_lucy_5k/lucy.ply|yes"
  "bunny zipper|${bunny}/reconstruction/bun_zipper.ply|yes"
  "bunny zipper res2|${bunny}/reconstruction/bun_zipper_res2.ply|yes"
  "bunny zipper res3|${bunny}/reconstruction/bun_zipper_res3.ply|yes"
  "bunny zipper res4|${bunny}/reconstruction/bun_zipper_res4.ply|yes"
  "bunny raw scans (bun.conf)|${bunny}/data/bun.conf|yes"
)
for scan in "${bunny}"/data/*.ply; do
  inputs+=("bunny $(basename "${scan}" .ply)|${scan}|not judged")
done
inputs+=(
  "Kinect office (depth frame)|${data}/pcl_kinect_office1/office1.pcd|no"
  "Kinect milk (depth frame)|${data}/pcl_kinect_milk_cartoon/milk_cartoon_all_small_clorox.pcd|no"
  "stereo table (depth frame)|${data}/pcl_stereo_table_mug/table_scene_mug_stereo_textured.pcd|no"
)

# A value from pcl_sgc_reconstruct's summary line "Time: S s, input points: N, ... vertices: V".
summary() {
  sed 's/\x1b\[[0-9;]*m//g' "$1" | sed -n "s/.*$2: \([0-9.]*\).*/\1/p" | head -n 1
}

rows="${work}/rows.txt"
: > "${rows}"
for input in "${inputs[@]}"; do
  IFS='|' read -r label file one_surface <<< "${input}"
  [ -z "${ONLY:-}" ] || [[ "${label}" =~ ${ONLY} ]] || continue
  echo "== ${label}: ${file}" >&2
  mesh="${work}/mesh.ply"
  rm -f "${mesh}"
  # A failing run keeps its row, marked, and the others go on. A .conf (merged range scans) is
  # scored against the mesh's own vertices: pcl_sgc_evaluate reads no .conf.
  points="${file}"
  [[ "${file}" != *.conf ]] || points="${mesh}"
  if ! "${apps}/pcl_sgc_reconstruct" "${file}" "${mesh}" ${ARGS:-} > "${work}/log.txt" 2>&1 ||
     ! "${apps}/pcl_sgc_evaluate" "${points}" "${mesh}" -json > "${work}/eval.json" 2>/dev/null; then
    echo "${label}|${one_surface}|failed: $(tail -n 1 "${work}/log.txt")" >> "${rows}"
    continue
  fi
  echo "${label}|${one_surface}|$(summary "${work}/log.txt" 'input points')|$(summary "${work}/log.txt" Time)|$(cat "${work}/eval.json")" >> "${rows}"
done

echo "Measured with \`bash bench/scans.sh\` on $(date -u +%Y-%m-%d) at $(git -C "${repo_root}" rev-parse --short HEAD)," \
     "$(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), Release build${ARGS:+, options \`${ARGS}\`}."
echo
python3 - "${rows}" <<'EOF'
import json, sys

print("| input | one surface | points | vertices | components | components < 1 % faces"
      " | boundary loops | self-intersecting pairs | non-manifold edges | time [s] |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for line in open(sys.argv[1]):
    fields = line.rstrip("\n").split("|")
    if len(fields) == 3:
        print(f"| {fields[0]} | {fields[1]} | {fields[2]} | | | | | | | |")
        continue
    label, one_surface, points, seconds, evaluation = fields
    e = json.loads(evaluation)
    top = e["topology"]
    vertices = sum(c["vertices"] for c in top["per_component"])
    print(f"| {label} | {one_surface} | {points} | {vertices} | {top['components']}"
          f" | {top['small_components']} | {top['boundary_loops']}"
          f" | {e['self_intersections']['face_pairs']} | {top['non_manifold_edges']} | {seconds} |")
print()
print("Defaults (`pcl_sgc_reconstruct FILE out.ply`), scored by `pcl_sgc_evaluate FILE out.ply -json`"
      " (exact self-intersection test on the saved file). Time: the tool's reconstruction time."
      " One surface: whether the cloud samples one connected surface (issue 17: then at most 2"
      " components under 1 % of the faces).")
EOF
