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
  echo "Time is the engine's wall time (training and output, not file loading); peak RSS is the whole process."
  echo "RMS/size: RMS distance samples→mesh over the longest bounding-box edge."
  echo "Within 0.1 s: samples within 0.1 × the mean sample spacing of the mesh."
  echo "Exact winner: steps whose winner was the brute-force nearest vertex (one step in 997 checked, separate run)."
  echo
  echo "| input | samples | vertices | time [s] | peak RSS [MB] | Delaunay | angles ≥ 30° | valence 6 | valence ∉ 5–7 | RMS/size | within 0.1 s | exact winner | components | Euler |"
  echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
} > "${out}"
: > "${log}"
run() {
  "${bench}" "$@" -report "${out}" >> "${log}" 2>/dev/null
}
run -points "${zipper}" -vertices 30000 -label "bunny zipper"
run -conf "${conf}" -vertices 30000 -label "bunny raw scans"
run -conf "${conf}" -vertices 100000 -label "bunny raw scans"
echo >> "${out}"
echo "Full output of each run: \`bench/RESULTS.log\`." >> "${out}"
cat "${out}"
