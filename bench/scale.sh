#!/usr/bin/env bash
# The scale benchmark of issue 18: large inputs made by pcl_sgc_make_cloud, each meshed by
# pcl_sgc_reconstruct with its defaults, timed as a whole process by /usr/bin/time -v. The
# 362K to 14.1M rows are the ten raw bunny scans (the scans, then repeated with Gaussian
# noise of 0.3 sample spacings); the 200M row is points uniform over the bunny's zipper
# reconstruction (noise of 0.3 of their spacing): one surface at any resolution, where ten
# overlapping scans repeated 550 times show their registration errors at 1,000,000 vertices. Prints one Markdown table: samples, vertices, threads, wall, peak RSS,
# bytes per sample (peak RSS over the input's points) and the summary's quality figures.
#   bash bench/scale.sh [DATA_DIR] [BUILD_DIR] [WORK_DIR]
# DATA_DIR defaults to ../shared/data, BUILD_DIR to build (a Release build with apps),
# WORK_DIR (where the inputs are made; removed at the end unless given) to a temporary one.
# LARGE=1 adds the 200-million-point row (2.4 GB of disk, deleted after its run);
# ONLY="3.6M 14.1M" runs those rows only (names: 362K, 3.6M, 14.1M, 200M);
# EXTRA="-max_samples N" is passed to every run; THREADS="1 2" (the default) the thread
# counts. Run on an otherwise idle machine.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${1:-${repo_root}/../shared/data}"
build="${2:-${repo_root}/build}"
apps="${build}/apps"
conf="${data}/stanford_bunny/data/bun.conf"
zipper="${data}/stanford_bunny/reconstruction/bun_zipper.ply"
if [[ -n "${3:-}" ]]; then
  work="$3"
  mkdir -p "${work}"
else
  work="$(mktemp -d)"
  trap 'rm -rf "${work}"' EXIT
fi
only="${ONLY:-362K 3.6M 14.1M}"
[[ "${LARGE:-0}" == 1 ]] && only="${only} 200M"
read -r -a extra <<< "${EXTRA:-}"
read -r -a thread_counts <<< "${THREADS:-1 2}"

# name|points|vertices|source (362,272 points are the scans themselves)
rows=(
  "362K|362272|100000|-conf ${conf}"
  "3.6M|3622720|100000|-conf ${conf}"
  "14.1M|14128608|320000|-conf ${conf}"
  "200M|200000000|1000000|-mesh ${zipper}"
)

strip() { sed 's/\x1b\[[0-9;]*m//g' "$1"; }

echo "| input | samples | kept | vertices | threads | wall s | peak RSS MB | bytes/sample | components | genus | non-manifold edges | self-intersections | Delaunay |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for row in "${rows[@]}"; do
  IFS='|' read -r name points vertices source <<< "${row}"
  read -r -a source <<< "${source}"
  [[ " ${only} " == *" ${name} "* ]] || continue
  input="${work}/bunny_${name}.pcd"
  [[ -f "${input}" ]] || "${apps}/pcl_sgc_make_cloud" -q "${source[@]}" -points "${points}" "${input}"
  for threads in "${thread_counts[@]}"; do
    log="${work}/${name}_${threads}.log"
    /usr/bin/time -v "${apps}/pcl_sgc_reconstruct" "${input}" "${work}/mesh.ply" \
      -vertices "${vertices}" -threads "${threads}" "${extra[@]}" > "${log}" 2>&1
    wall=$(strip "${log}" | sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' |
      awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; printf "%.1f", s }')
    rss_kb=$(strip "${log}" | sed -n 's/.*Maximum resident set size (kbytes): //p')
    kept=$(strip "${log}" | sed -n 's/.*samples: \([0-9]*\),.*/\1/p')
    topology=$(strip "${log}" | sed -n 's/^Topology: components \([0-9]*\), boundary loops [0-9]*, genus \(-*[0-9]*\), non-manifold edges \([0-9]*\), self-intersecting face pairs \([0-9]*\).*/\1 | \2 | \3 | \4/p')
    delaunay=$(strip "${log}" | sed -n 's/^Quality: Delaunay \([0-9.]*%\).*/\1/p')
    made=$(strip "${log}" | sed -n 's/.*vertices: \([0-9]*\),.*/\1/p')
    printf '| %s | %s | %s | %s | %s | %s | %.0f | %.0f | %s | %s |\n' "${name}" "${points}" \
      "${kept}" "${made}" "${threads}" "${wall}" "$(echo "${rss_kb} / 1024" | bc -l)" \
      "$(echo "${rss_kb} * 1024 / ${points}" | bc -l)" "${topology}" "${delaunay}"
  done
  # The 200M input (2.4 GB) never stays; the others stay only in a given WORK_DIR.
  if [[ "${name}" == 200M || -z "${3:-}" ]]; then
    rm -f "${input}"
  fi
done
