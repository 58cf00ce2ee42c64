#!/usr/bin/env bash
# Runs pcl_sgc_benchmark on the Stanford bunny (zipper vertices and the ten
# registered raw range scans) and writes bench/RESULTS.md.
#   bash bench/run_benchmarks.sh [DATA_DIR] [BUILD_DIR]
# DATA_DIR defaults to ../shared/data (the developers' data folder), BUILD_DIR
# to build (a Release build with apps). Run on an otherwise idle machine.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${1:-${repo_root}/../shared/data}"
build="${2:-${repo_root}/build}"
bench="${build}/apps/pcl_sgc_benchmark"
out="${repo_root}/bench/RESULTS.md"
log="${repo_root}/bench/RESULTS.log"
zipper="${data}/stanford_bunny/reconstruction/bun_zipper.ply"
conf="${data}/stanford_bunny/data/bun.conf"

{
  echo "# Benchmark results"
  echo
  echo "Measured with \`bash bench/run_benchmarks.sh\` on $(date -u +%Y-%m-%d)," \
       "$(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), one thread, Release build."
  echo "Time is the engine's wall time (training and output, not file loading), the median of 3 runs (\`pcl_sgc_benchmark -repeat\`; the log gives the range); peak RSS is the whole process."
  echo "RMS/size: RMS distance samples→mesh over the longest bounding-box edge."
  echo "Within 0.1 s: samples within 0.1 × the mean sample spacing of the mesh."
  echo "Exact winner: steps whose winner was the brute-force nearest vertex (one step in 997 checked, separate run)."
  echo
  echo "Genus: per component, largest first. Expected topology: bunny one component of genus 0 (zipper:"
  echo "5 holes in its base; raw scans: the unscanned openings in the base), fertility one closed component of genus 4,"
  echo "the cube one closed component of genus 0."
  echo "Rows marked \"topology off\" (\"sharp features off\") run with topology learning (sharp features) switched off, for comparison."
  echo
  echo "Flat/curved: mean edge length in the flattest quarter of the surface over that in the most curved quarter (granularity)."
  echo "Rows marked \"granularity on\" run with curvature-driven granularity adaption (off by default)."
  echo
  echo "| input | samples | vertices | time [s] | peak RSS [MB] | Delaunay | angles ≥ 30° | valence 6 | valence ∉ 5–7 | RMS/size | flat/curved | within 0.1 s | exact winner | components | genus | boundary loops |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
} > "${out}"
features="$(mktemp --suffix=.md)"
{
  echo
  echo "## Sharp features against the true surface"
  echo
  echo "Distances in mean edge lengths of the mesh (\`pcl_sgc_benchmark -truth\`, pcl::sgc::computeFeatureDistances):"
  echo "near edges: the largest distance to the truth of the mesh points within one mean edge length of its sharp"
  echo "edges (normals over 30° apart) where the scan has a sample within that distance (at most 1 by construction);"
  echo "edges→mesh: from those edges to the mesh; mesh→truth: RMS over the whole mesh."
  echo
  echo "| input | vertices | mean edge | near edges, max | edges→mesh, max | edges→mesh, RMS | mesh→truth, RMS | time [s] |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
} > "${features}"
: > "${log}"
run() {
  "${bench}" "$@" -report "${out}" >> "${log}" 2>/dev/null
}
fertility_xyz="$(mktemp --suffix=.xyz)"
cube_xyz="$(mktemp --suffix=.xyz)"
cube_obj="$(mktemp --suffix=.obj)"
trap 'rm -f "${fertility_xyz}" "${cube_xyz}" "${cube_obj}" "${features}"' EXIT
abc="${data}/abc_points2surf_scan/00011084_fddd53ce45f640f3ab922328_trimesh_019"
# The unit cube's 12 triangles, faces outwards.
printf 'v %s\n' "-.5 -.5 -.5" ".5 -.5 -.5" ".5 .5 -.5" "-.5 .5 -.5" \
  "-.5 -.5 .5" ".5 -.5 .5" ".5 .5 .5" "-.5 .5 .5" > "${cube_obj}"
printf 'f %s\n' "1 3 2" "1 4 3" "5 6 7" "5 7 8" "1 2 6" "1 6 5" "2 3 7" "2 7 6" \
  "3 4 8" "3 8 7" "4 1 5" "4 5 8" >> "${cube_obj}"
# 60,000 points uniform on the faces of the unit cube (awk's seeded generator).
awk 'BEGIN { srand(1); for (i = 0; i < 60000; ++i) { f = int(rand() * 6); a = rand() - 0.5;
  b = rand() - 0.5; h = (f % 2) ? 0.5 : -0.5; k = int(f / 2);
  if (k == 0) print h, a, b; else if (k == 1) print a, h, b; else print a, b, h } }' > "${cube_xyz}"
# OFF: header line, counts line, then one vertex per line.
awk 'NR == 2 { n = $1 } NR > 2 && NR <= 2 + n { print $1, $2, $3 }' \
  "${data}/aimshape_fertility/fertility.off" > "${fertility_xyz}"
run -points "${zipper}" -vertices 30000 -label "bunny zipper"
run -points "${zipper}" -vertices 30000 -topology 0 -label "bunny zipper, topology off"
run -conf "${conf}" -vertices 30000 -label "bunny raw scans"
run -conf "${conf}" -vertices 30000 -topology 0 -label "bunny raw scans, topology off"
run -conf "${conf}" -vertices 100000 -label "bunny raw scans"
run -points "${fertility_xyz}" -vertices 20000 -label "fertility (vertices)"
run -points "${fertility_xyz}" -vertices 20000 -topology 0 -label "fertility, topology off"
run -points "${zipper}" -vertices 10000 -label "bunny zipper"
run -points "${zipper}" -vertices 10000 -granularity 1 -label "bunny zipper, granularity on"
run -points "${fertility_xyz}" -vertices 10000 -label "fertility (vertices)"
run -points "${fertility_xyz}" -vertices 10000 -granularity 1 -label "fertility, granularity on"
run -points "${fertility_xyz}" -vertices 20000 -granularity 1 -label "fertility, granularity on"
run -points "${zipper}" -vertices 30000 -granularity 1 -label "bunny zipper, granularity on"
cube=(-points "${cube_xyz}" -vertices 5000 -truth "${cube_obj}" -feature_report "${features}")
run "${cube[@]}" -label "cube (60,000 points on its faces)"
run "${cube[@]}" -sharp_features 0 -label "cube, sharp features off"
for n in 3000 10000; do
  scan=(-points "${abc}.xyz" -vertices "${n}" -truth "${abc}.gt_mesh.ply" -feature_report "${features}")
  run "${scan[@]}" -label "ABC CAD scan (noisy)"
  run "${scan[@]}" -sharp_features 0 -label "ABC CAD scan, sharp features off"
done
cat "${features}" >> "${out}"
echo >> "${out}"
echo "Full output of each run: \`bench/RESULTS.log\`." >> "${out}"
cat "${out}"
