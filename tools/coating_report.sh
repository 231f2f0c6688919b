#!/usr/bin/env bash
# What the coating of examples/deposition/in.deposition is: runs mps_coating on OUT.dump (every
# snapshot, with the spacing, substrate top and particles inserted from OUT.table) and plots
# thickness and porosity against the particles deposited.
#   tools/coating_report.sh [--coating PATH] [--voxel V] OUT
# Writes OUT.series (a line per snapshot), OUT.splats (a line per bonded particle of the last),
# OUT.coating.txt (the summary of every snapshot) and, with gnuplot, OUT.coating.png; prints
# the summary of the last snapshot.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
TOOL=${MPS_COATING:-} VOXEL=()
while [ $# -gt 1 ]; do
  case $1 in
    --coating) TOOL=$2; shift 2 ;;
    --voxel) VOXEL=(--voxel "$2"); shift 2 ;;
    *) echo "coating_report.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ $# -eq 1 ] || { echo "usage: $0 [--coating PATH] [--voxel V] OUT" >&2; exit 2; }
OUT=$1
if [ -z "$TOOL" ]; then
  for t in "$HERE/../build/tools/mps_coating" "$(command -v mps_coating || true)"; do
    [ -n "$t" ] && [ -x "$t" ] && TOOL=$t && break
  done
fi
[ -n "$TOOL" ] || { echo "coating_report.sh: no mps_coating (build it, or --coating PATH)" >&2; exit 2; }
for f in "$OUT.dump" "$OUT.table"; do
  [ -s "$f" ] || { echo "coating_report.sh: ERROR: $f is missing or empty" >&2; exit 2; }
done
read -r l0 top < <(sed -n 's/^# in.deposition: l0 \([^ ]*\) top \([^ ]*\) .*/\1 \2/p' "$OUT.table") || true
[ -n "${l0:-}" ] || { echo "coating_report.sh: ERROR: $OUT.table has no '# in.deposition:' line" >&2; exit 2; }
arrived=$(awk '!/^#/ {n = $3} END {print n + 0}' "$OUT.table")
# every snapshot (its DE column counts the particles present then, not those inserted), then
# the last with the particles inserted over the run (rebounded ones were deleted by the deck)
"$TOOL" --spacing "$l0" --top "$top" --bonded c_st[3] "${VOXEL[@]}" --frame all \
  --series "$OUT.series" "$OUT.dump" > "$OUT.coating.txt"
"$TOOL" --spacing "$l0" --top "$top" --bonded c_st[3] --arrived "$arrived" "${VOXEL[@]}" \
  --splats "$OUT.splats" "$OUT.dump"
if command -v gnuplot > /dev/null; then
  gnuplot -e "in='$OUT.series'; out='$OUT.coating.png'" "$HERE/coating_plot.gp" && echo "plot: $OUT.coating.png"
fi
