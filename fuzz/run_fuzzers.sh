#!/usr/bin/env bash
# pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
# SPDX-License-Identifier: BSD-3-Clause
#
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) in
# build-fuzz/ and runs each one for SECONDS seconds, one after the other, with
# one worker each. Usage: bash fuzz/run_fuzzers.sh SECONDS
#
# Each target starts from its committed seed corpus test/fuzz_corpus/<name>/,
# which is only read: new inputs go to a temporary corpus directory that is
# deleted afterwards, so the committed corpus never grows. Crashing, leaking,
# hanging or out-of-memory inputs are written to build-fuzz/artifacts/<name>/.
# Exits non-zero when a target finds such an input or the build fails. One line per
# target is printed at the end and written to build-fuzz/fuzz_summary.log.
#
# Environment (all optional):
#   PCL_SGC_FUZZ_BUILD_DIR  build directory (default: build-fuzz)
#   PCL_SGC_JOBS            parallel build jobs (default: all cores)
#   PCL_SGC_FUZZ_TARGETS    targets to run (default: "fuzz_reconstruct fuzz_point_file")
#   PCL_SGC_FUZZ_ARGS       extra libFuzzer arguments, space separated
set -euo pipefail

if [[ $# -ne 1 || ! "$1" =~ ^[0-9]+$ || "$1" -lt 1 ]]; then
  echo "usage: $0 SECONDS   (run time of each fuzz target, >= 1)" >&2
  exit 2
fi
run_seconds="$1"

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

build_dir="${PCL_SGC_FUZZ_BUILD_DIR:-build-fuzz}"
jobs="${PCL_SGC_JOBS:-$(nproc 2>/dev/null || echo 2)}"
read -r -a targets <<< "${PCL_SGC_FUZZ_TARGETS:-fuzz_reconstruct fuzz_point_file}"
extra_args=()
if [[ -n "${PCL_SGC_FUZZ_ARGS:-}" ]]; then
  read -r -a extra_args <<< "${PCL_SGC_FUZZ_ARGS}"
fi

# clang and its runtime libraries (libFuzzer, ASan, UBSan) on top of the usual set.
PCL_SGC_EXTRA_PACKAGES="clang libclang-rt-14-dev ${PCL_SGC_EXTRA_PACKAGES:-}" \
  bash scripts/install_dependencies.sh

echo "== configure: ${build_dir} (clang, libFuzzer + ASan + UBSan)"
start=${SECONDS}
cmake -S . -B "${build_dir}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DPCL_SGC_BUILD_FUZZERS=ON -DPCL_SGC_SANITIZE=ON \
  -DPCL_SGC_BUILD_TESTS=OFF -DPCL_SGC_BUILD_APPS=OFF
echo "== build: ${targets[*]} with ${jobs} jobs"
cmake --build "${build_dir}" --parallel "${jobs}" --target "${targets[@]}"
echo "== configure and build took $((SECONDS - start)) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:alloc_dealloc_mismatch=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

rm -f "${build_dir}/fuzz_summary.log" # never report a previous run's results
work="$(mktemp -d "${TMPDIR:-/tmp}/pcl_sgc_fuzz.XXXXXX")"
trap 'rm -rf "${work}"' EXIT

overall=0
summary=()
for target in "${targets[@]}"; do
  corpus_name="${target#fuzz_}"
  seeds="test/fuzz_corpus/${corpus_name}"
  artifacts="${build_dir}/artifacts/${corpus_name}"
  mkdir -p "${artifacts}" "${work}/${corpus_name}"
  [[ -d "${seeds}" ]] || { echo "missing seed corpus ${seeds}" >&2; exit 1; }
  log="${build_dir}/${target}.log"
  echo "== fuzz: ${target} for ${run_seconds} s (log: ${log})"
  rc=0
  # The first corpus directory receives new inputs; the seed corpus is only read.
  # A fixed seed (PCL_SGC_FUZZ_SEED, default 1) makes a bounded CI run repeatable.
  "${build_dir}/fuzz/${target}" -max_total_time="${run_seconds}" -timeout=25 \
    -seed="${PCL_SGC_FUZZ_SEED:-1}" \
    -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="${artifacts}/" "${extra_args[@]}" \
    "${work}/${corpus_name}" "${seeds}" > "${log}" 2>&1 || rc=$?
  runs="$(grep -Eo 'number_of_executed_units: *[0-9]+' "${log}" | grep -Eo '[0-9]+' | tail -n 1 || true)"
  line="${target}: exit ${rc}, ${runs:-?} runs, corpus $(ls "${work}/${corpus_name}" | wc -l) new inputs"
  if [[ ${rc} -ne 0 ]]; then
    overall=1
    line+=" -- FAILED, artifacts in ${artifacts}/:"
    line+=" $(ls "${artifacts}" | tr '\n' ' ')"
    grep -E "^==[0-9]+==ERROR|SUMMARY|runtime error|fuzz_[a-z_]+: " "${log}" | head -n 5 || true
  fi
  summary+=("${line}")
done

echo "== fuzz summary"
printf '%s\n' "${summary[@]}" | tee "${build_dir}/fuzz_summary.log"
exit "${overall}"
