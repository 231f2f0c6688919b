#!/usr/bin/env bash
# Fuzz the material-file parser (src/kernel/material/material_file.h) with libFuzzer for a given time.
#
#   bash tools/fuzz.sh [SECONDS]        (default 600)
#
# Configures build-fuzz/ with clang and -D MPS_FUZZ=ON, builds fuzz_material_file
# (-fsanitize=fuzzer,address,undefined), and runs it on one core from the seed corpus
# unittest/fuzz/corpus with the dictionary unittest/fuzz/mps.dict. The inputs the fuzzer adds
# go to build-fuzz/fuzz-corpus (not to the source tree), crash, timeout and out-of-memory
# inputs to build-fuzz/fuzz-artifacts/. Prints the number of executions, the coverage, and
# whether anything crashed; exits non-zero if it did.
# Environment: CXX (default clang++), MPS_FUZZ_BUILD (default build-fuzz), MPS_FUZZ_MAX_LEN
# (bytes per input, default 4096), MPS_FUZZ_TIMEOUT (seconds per input, default 10),
# LAMMPS_SOURCE_DIR / LAMMPS_BINARY_DIR / MPS_CACHE_DIR as for tools/build.sh (the project's
# configure step needs LAMMPS; only the parser is compiled).
# Replay one input without libFuzzer: build-fuzz/unittest/fuzz/mps_fuzz_replay FILE.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
[[ $seconds =~ ^[0-9]+$ ]] || { echo "usage: $0 [SECONDS]" >&2; exit 2; }
build=${MPS_FUZZ_BUILD:-$here/build-fuzz}
max_len=${MPS_FUZZ_MAX_LEN:-4096}
timeout=${MPS_FUZZ_TIMEOUT:-10}

args=(-D MPS_FUZZ=ON -D "CMAKE_CXX_COMPILER=${CXX:-clang++}")
[ -n "${LAMMPS_SOURCE_DIR:-}" ] && args+=(-D "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR")
[ -n "${LAMMPS_BINARY_DIR:-}" ] && args+=(-D "LAMMPS_BINARY_DIR=$LAMMPS_BINARY_DIR")
[ -n "${MPS_CACHE_DIR:-}" ] && args+=(-D "MPS_CACHE_DIR=$MPS_CACHE_DIR")
mkdir -p "$build"
cmake -S "$here" -B "$build" "${args[@]}" >"$build/configure.log" 2>&1 \
  || { tail -40 "$build/configure.log"; exit 1; }
cmake --build "$build" --target fuzz_material_file mps_fuzz_replay -j 1 >"$build/build.log" 2>&1 \
  || { grep -E "error" "$build/build.log" | head -40; exit 1; }

corpus=$build/fuzz-corpus artifacts=$build/fuzz-artifacts
mkdir -p "$corpus" "$artifacts"
log=$build/fuzz.log
echo "fuzz: $build/fuzz_material_file for ${seconds} s (max_len $max_len, timeout $timeout s)"
status=0
"$build/fuzz_material_file" -max_total_time="$seconds" -max_len="$max_len" -timeout="$timeout" \
  -dict="$here/unittest/fuzz/mps.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
  "$corpus" "$here/unittest/fuzz/corpus" >"$log" 2>&1 || status=$?

execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
found=$(find "$artifacts" -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' \
  -o -name 'leak-*' \) | sort)
echo "fuzz: executions ${execs:-?}, coverage ${cov:-?} edges (${ft:-?} features)," \
  "corpus $(find "$corpus" -type f | wc -l) files, exit status $status"
echo "fuzz: last status line: $last"
if [ "$status" -ne 0 ] || [ -n "$found" ]; then
  echo "fuzz: FAILED; the fuzzer's report is in $log:"
  grep -E "ERROR|runtime error|fuzz_material_file:|SUMMARY|Test unit written" "$log" | head -20
  [ -n "$found" ] && echo "fuzz: inputs: $found"
  exit 1
fi
echo "fuzz: no crash, no timeout, no failed check"

# Line and branch coverage of the parser by the corpus (seeds + found inputs), if llvm-cov is
# there: the target and replay.cpp compiled with clang's source-based coverage.
if command -v llvm-profdata >/dev/null && command -v llvm-cov >/dev/null; then
  cov_bin=$build/fuzz-coverage
  "${CXX:-clang++}" -std=c++17 -O0 -fprofile-instr-generate -fcoverage-mapping -I "$here/src" \
    "$here/unittest/fuzz/replay.cpp" "$here/unittest/fuzz/fuzz_material_file.cpp" -o "$cov_bin"
  LLVM_PROFILE_FILE=$build/fuzz-coverage.profraw "$cov_bin" "$corpus" "$here/unittest/fuzz/corpus" \
    >/dev/null
  llvm-profdata merge -o "$build/fuzz-coverage.profdata" "$build/fuzz-coverage.profraw"
  llvm-cov report "$cov_bin" -instr-profile="$build/fuzz-coverage.profdata" \
    "$here/src/kernel/material/material_file.h" | sed 's/^/fuzz: coverage: /'
fi
