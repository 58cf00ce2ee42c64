#!/usr/bin/env bash
# The depth-frame benchmark of issue 17: the Kinect office and milk-carton frames, the
# stereo table frame and the procedural frame (test/procedural_depth_scene.h, written here
# by pcl_sgc_make_depth_scene), each meshed by pcl_sgc_reconstruct with its defaults and
# with -vertices 20000 and by pcl::OrganizedFastMesh (timed by pcl_sgc_benchmark beside the
# engine, in the same process), every mesh
# scored by pcl_sgc_evaluate from the frame's sensor and, for the procedural frame, against
# the scene's exact truth (pcl_sgc_depth_scene_truth). Prints one Markdown table.
#   bash bench/depth_frames.sh [DATA_DIR] [BUILD_DIR]
# DATA_DIR defaults to ../shared/data, BUILD_DIR to build (a Release build with apps and
# tests). REPEAT (default 3) sets pcl_sgc_benchmark's timed runs; ONLY=NAME runs one frame
# (office, milk, stereo or procedural). Run on an otherwise idle machine.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${1:-${repo_root}/../shared/data}"
build="${2:-${repo_root}/build}"
repeat="${REPEAT:-3}"
apps="${build}/apps"
tests="${build}/test"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

"${tests}/pcl_sgc_make_depth_scene" "${work}/procedural.pcd" 1
frames=(
  "office|${data}/pcl_kinect_office1/office1.pcd"
  "milk|${data}/pcl_kinect_milk_cartoon/milk_cartoon_all_small_clorox.pcd"
  "stereo|${data}/pcl_stereo_table_mug/table_scene_mug_stereo_textured.pcd"
  "procedural|${work}/procedural.pcd"
)

# Seconds after "Time: " in pcl_sgc_reconstruct's summary (colour codes removed).
reconstruct_seconds() {
  local seconds
  seconds=$(sed 's/\x1b\[[0-9;]*m//g' "$1" | sed -n 's/.*Time: \([0-9.]*\) s.*/\1/p' | head -n 1)
  echo "${seconds:-n/a}"
}

# Median engine wall time of pcl_sgc_benchmark.
benchmark_seconds() {
  local seconds
  seconds=$(sed -n 's/^wall time *\([0-9.]*\) s.*/\1/p' "$1" | head -n 1)
  echo "${seconds:-n/a}"
}

# pcl::OrganizedFastMesh's median time, as pcl_sgc_benchmark measured it beside the engine.
ofm_seconds() {
  local seconds
  seconds=$(sed -n 's/^OrganizedFastMesh \([0-9.]*\) s.*/\1/p' "$1" | head -n 1)
  echo "${seconds:-n/a}"
}

rows="${work}/rows.txt"
: > "${rows}"
for frame in "${frames[@]}"; do
  name="${frame%%|*}"
  input="${frame#*|}"
  [ -z "${ONLY:-}" ] || [ "${ONLY}" = "${name}" ] || continue
  dir="${work}/${name}"
  mkdir -p "${dir}"
  echo "== ${name}: ${input}" >&2
  # A failing run leaves its row out (or its time n/a) and the others go on.
  "${apps}/pcl_sgc_reconstruct" "${input}" "${dir}/default.ply" > "${dir}/default.log" 2>&1 ||
    echo "${name}: pcl_sgc_reconstruct failed: $(tail -n 1 "${dir}/default.log")" >&2
  "${apps}/pcl_sgc_reconstruct" "${input}" "${dir}/20k.ply" -vertices 20000 > "${dir}/20k.log" \
    2>&1 || echo "${name}: pcl_sgc_reconstruct -vertices 20000 failed" >&2
  # The depth-image mode and pcl::OrganizedFastMesh on the same frame, in one process.
  "${apps}/pcl_sgc_benchmark" -points "${input}" -vertices 20000 -repeat "${repeat}" -check 0 \
    -label "${name}" -save_ofm "${dir}/ofm.ply" > "${dir}/benchmark.log" 2>/dev/null ||
    echo "${name}: pcl_sgc_benchmark failed" >&2
  methods=(
    "sgc defaults|${dir}/default.ply|$(reconstruct_seconds "${dir}/default.log") (tool)"
    "sgc -vertices 20000|${dir}/20k.ply|$(benchmark_seconds "${dir}/benchmark.log") (engine)"
    "OrganizedFastMesh|${dir}/ofm.ply|$(ofm_seconds "${dir}/benchmark.log") (same process)"
  )
  for method in "${methods[@]}"; do
    IFS='|' read -r label mesh seconds <<< "${method}"
    if ! "${apps}/pcl_sgc_evaluate" "${input}" "${mesh}" -json -sensor auto \
      > "${dir}/eval.json" 2>/dev/null; then
      echo "${name}: no mesh from ${label} to evaluate" >&2
      continue
    fi
    truth="{}"
    if [ "${name}" = procedural ]; then
      truth="$("${tests}/pcl_sgc_depth_scene_truth" "${mesh}")"
    fi
    echo "${name}|${label}|${seconds}|$(cat "${dir}/eval.json")|${truth}" >> "${rows}"
  done
done

python3 - "${rows}" <<'EOF'
import json, sys

def number(value, digits):
    return "n/a" if value is None else f"{value:.{digits}f}"

print("| input | method | time [s] | vertices | components | components < 1 % faces"
      " | edge-on area % | dihedral median / p90 [°] | largest genus"
      " | self-intersecting pairs | non-manifold edges | faces joining objects"
      " | components per object (floor, wall, box, sphere) | RMS to truth / sigma |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: |")
for line in open(sys.argv[1]):
    name, label, seconds, evaluation, truth = line.rstrip("\n").split("|")
    e, t = json.loads(evaluation), json.loads(truth)
    top, q = e["topology"], e["quality"]
    edge_on = e["view"]["edge_on_area_fraction"]
    vertices = sum(c["vertices"] for c in top["per_component"])
    per_object = t.get("components_per_object")
    print(f"| {name} | {label} | {seconds} | {vertices} | {top['components']}"
          f" | {top['small_components']} | {number(None if edge_on is None else 100 * edge_on, 2)}"
          f" | {number(q['dihedral_median_degrees'], 1)} / {number(q['dihedral_p90_degrees'], 1)}"
          f" | {top['largest_genus']} | {e['self_intersections']['face_pairs']}"
          f" | {top['non_manifold_edges']} | {t.get('faces_joining_objects', '')}"
          f" | {', '.join(str(per_object[k]) for k in ('floor', 'wall', 'box', 'sphere')) if per_object else ''}"
          f" | {number(t.get('rms_distance_over_sigma'), 2) if t else ''} |")
print()
print("Time: sgc defaults, pcl_sgc_reconstruct's reconstruction time; sgc -vertices 20000,"
      " pcl_sgc_benchmark's engine time (median of its runs; the mesh scored is"
      " pcl_sgc_reconstruct's); OrganizedFastMesh, its median time in the same pcl_sgc_benchmark process."
      " Edge-on: faces seen within 10° of edge-on from the frame's VIEWPOINT.")
EOF
