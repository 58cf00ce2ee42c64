#!/usr/bin/env bash
# The topology-over-seeds harness (issue 21): how often the engine reaches the
# known topology when only the seed changes. Writes bench/TOPOLOGY.md.
#   bash bench/topology_seeds.sh [DATA_DIR] [BUILD_DIR]
# DATA_DIR defaults to ../shared/data, BUILD_DIR to build (a Release build with
# apps and tests). SEEDS=N runs seeds 1..N of each case (default: the counts in
# the table below); JOBS=N runs N reconstructions at a time (default 2);
# ARGS="..." adds options to every run (e.g. ARGS="-steps_per_split 50"); ONLY=REGEX runs
# the rows whose "label vertices" matches (e.g. ONLY="sphere.* 30000|fertility.* 20000").
# A run counts as a success when pcl_sgc_reconstruct reports exactly the
# expected components, genus and boundary loops, 0 non-manifold edges and
# 0 self-intersecting face pairs.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${1:-${repo_root}/../shared/data}"
build="${2:-${repo_root}/build}"
reconstruct="${build}/apps/pcl_sgc_reconstruct"
make_shape="${build}/test/pcl_sgc_make_shape"
out="${OUT:-${repo_root}/bench/TOPOLOGY.md}"
jobs="${JOBS:-2}"
work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

awk 'NR == 2 { n = $1 } NR > 2 && NR <= 2 + n { print $1, $2, $3 }' \
  "${data}/aimshape_fertility/fertility.off" > "${work}/fertility.xyz"
"${make_shape}" double_torus 30000 8 "${work}/double_torus.xyz"
"${make_shape}" lopsided_sphere 40000 1 "${work}/lopsided_sphere.xyz"
"${make_shape}" torus 20000 1 "${work}/torus.xyz"
"${make_shape}" thin_torus 20000 1 "${work}/thin_torus.xyz"
"${make_shape}" sphere_with_handle 40000 1 "${work}/sphere_with_handle.xyz"

# One reconstruction: prints "1" when the topology is the expected one, else "0 <what it got>".
# Arguments: input, vertices, seed, expected "components genus loops".
one() {
  local input="$1" vertices="$2" seed="$3" expected="$4"
  local line
  line="$("${reconstruct}" "${input}" "${work}/mesh_$$_${seed}_${vertices}.ply" -vertices "${vertices}" \
          -seed "${seed}" -threads 1 ${ARGS:-} 2>&1 | grep '^Topology:')" || line="Topology: failed"
  rm -f "${work}/mesh_$$_${seed}_${vertices}.ply"
  local got
  got="$(sed -E 's/.*components ([0-9]+), boundary loops ([0-9]+), genus ([0-9 ,/]+), non-manifold edges ([0-9]+), self-intersecting face pairs ([0-9]+).*/\1 \3 \2 \4 \5/' <<< "${line}")"
  if [[ "${got}" == "${expected} 0 0" ]]; then echo "1"; else echo "0 ${seed}: ${got}"; fi
}
export -f one
export reconstruct work ARGS

# Arguments: label, input, vertices, seeds, expected "components genus loops", target.
row() {
  local label="$1" input="$2" vertices="$3" seeds="${SEEDS:-$4}" expected="$5" target="$6"
  local results ok misses
  [[ -z "${ONLY:-}" || "${label} ${vertices}" =~ ${ONLY} ]] || return 0
  results="$(seq 1 "${seeds}" | xargs -P "${jobs}" -I{} bash -c "one '${input}' ${vertices} {} '${expected}'")"
  ok="$(grep -c '^1$' <<< "${results}" || true)"
  misses="$(grep -v '^1$' <<< "${results}" | sed -E 's/^0 //' | sort -n | paste -sd ';' - | sed 's/;/; /g' || true)"
  echo "| ${label} | ${vertices} | ${ok} of ${seeds} | ${target} | ${misses:-none} |" >> "${out}"
  echo "${label} ${vertices}: ${ok} of ${seeds}" >&2
}

{
  echo "# Topology over seeds"
  echo
  echo "Measured with \`bash bench/topology_seeds.sh\` on $(date -u +%Y-%m-%d) at $(git -C "${repo_root}" rev-parse --short HEAD)," \
       "$(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), Release build, \`pcl_sgc_reconstruct IN OUT -vertices N -seed S -threads 1\`, other options default${ARGS:+ except \`${ARGS}\`}."
  echo "A success: exactly the expected components, genus and boundary loops, 0 non-manifold edges, 0 self-intersecting face pairs."
  echo "Misses: seed: components, genus per component, boundary loops, non-manifold edges, self-intersecting pairs."
  echo
  echo "| input | vertices | closed, right genus | issue 21's target | misses |"
  echo "| --- | ---: | ---: | ---: | --- |"
} > "${out}"
row "fertility (23,188 vertices of the AIM@SHAPE mesh), genus 4" "${work}/fertility.xyz" 20000 40 "1 4 0" ">= 38 of 40"
row "fertility, genus 4" "${work}/fertility.xyz" 10000 40 "1 4 0" ">= 36 of 40"
row "double torus (test sampler, 26,129 points), genus 2" "${work}/double_torus.xyz" 10000 30 "1 2 0" ">= 29 of 30"
# Arguments: label, input, "vertex counts", then as row() from seeds on.
rows() {
  local v
  for v in $3; do row "$1" "$2" "${v}" "${@:4}"; done
}
rows "sphere 20:1 between halves (40,000 points), genus 0" "${work}/lopsided_sphere.xyz" "2000 10000 30000" 10 "1 0 0" "all"
# Thin handles (issue 21): the vertex counts where the tube is 3, 4 and 6 mean edge lengths across.
rows "torus R 1, tube radius 0.35 (20,000 points), genus 1" "${work}/torus.xyz" "300 520 1200" 10 "1 1 0" "all"
rows "torus R 1, tube radius 0.1 (20,000 points), genus 1" "${work}/thin_torus.xyz" "1000 1800 4100" 10 "1 1 0" "all"
rows "unit sphere with a handle of tube radius 0.1 (37,540 points), genus 1" "${work}/sphere_with_handle.xyz" \
  "3500 6300 14100" 10 "1 1 0" "all"
echo "Wrote ${out}" >&2
