#!/usr/bin/env bash
# Run CI N times in a row, each on a fresh clone of HEAD (as CI does: CI=true bash .ci/run),
# and report for each run its exit status, wall time, ctest summary, and whether any Open MPI
# session directory (ompi.*) or isolate.sh folder (mps.*) was in the temporary folder before
# or after it. The LAMMPS build comes from the cache, as on a CI machine that ran before.
# Usage: tools/ci_repeat.sh [N]   (default 3; logs in the printed folder)
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-3}
tmp=${TMPDIR:-/tmp}
work=$(mktemp -d -t mps-ci-repeat.XXXXXX)
echo "ci_repeat: $n runs of $(git -C "$here" log --oneline -1), logs in $work"
failed=0
for k in $(seq "$n"); do
  before=$(find "$tmp" -maxdepth 1 -name 'ompi.*' | wc -l)
  git clone -q "$here" "$work/clone$k"
  start=$(date +%s)
  (cd "$work/clone$k" && CI=true bash .ci/run </dev/null >"$work/run$k.log" 2>&1)
  rc=$?
  [ "$rc" -eq 0 ] || failed=$((failed + 1))
  summary=$(grep -E 'tests passed' "$work/run$k.log" | tail -1)
  echo "ci_repeat: run $k: exit $rc, $(($(date +%s) - start)) s, $summary;" \
    "session directories before $before, after $(find "$tmp" -maxdepth 1 -name 'ompi.*' | wc -l);" \
    "isolate folders left $(find "$tmp" -maxdepth 1 -name 'mps.*' | wc -l)"
  rm -rf "$work/clone$k"
done
echo "ci_repeat: $failed of $n runs failed"
[ "$failed" -eq 0 ]
