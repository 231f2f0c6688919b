#!/usr/bin/env bash
# Resolution convergence of the large-deformation path: the Taylor decks of
# examples/taylor on their defaults (updated reference, update 0.3, hourglass 0.2) at several
# resolutions, each with the step set by fix mps/dt 0.5 (-var adapt 0.5) and, with --fixed, also
# with the fixed 0.08 l0/c_P of the decks before. Cases:
#   strip     in.strip, the plane-strain bilinear strip, 227 m/s, nr 4 8 12 16 (half-width)
#   bilinear  in.taylor case bilinear, the code benchmark (converged FE Lf 21.45 mm, Rf 7.22 mm)
#   wilkins   in.taylor case wilkins, OFHC copper at 210 m/s (measured Lf 14.79 mm, Rf 8.40 mm)
#   fastNNN   in.taylor case fast, OFHC copper bar L0 34.5 mm, D0 7.8 mm at NNN m/s (225, 316,
#             400), no failure strain
# The table gives, per case and resolution: the length and the foot radius (3D) or largest
# half-width (strip) at the material boundary, their change from the next coarser resolution
# in %, the updates, the kinetic energy left and the wall time.
#
# Usage: bench/accuracy/convergence.sh [--lmp PATH] [--np N] [--fixed] [--report]
#                                       [CASE[:NR,NR,...]]...
#   CASE alone runs its default resolutions (strip 4,8,12,16; 3D 4,6,8)
#   --np N     ranks per run (default 1)
#   --fixed    also run each with the fixed step 0.08 l0/c_P
#   --report   no runs: print the table from the logs in out/convergence/
# A run whose log already ends with the deck's result line is not repeated (delete its
# folder to rerun). Environment: MPS_PLUGIN (default build/mpsplugin.so of this clone).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
OUT=$HERE/out/convergence
NP=1
FIXED=0
REPORT=0
LMP_BIN=${LMP:-}
CASES=()
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --np) NP=$2; shift 2 ;;
    --fixed) FIXED=1; shift ;;
    --report) REPORT=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "convergence.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) CASES+=("$1"); shift ;;
  esac
done
[ ${#CASES[@]} -gt 0 ] || CASES=(strip bilinear wilkins fast225 fast316 fast400)

source "$HERE/../lmp_binary.sh"
if [ "$REPORT" = 0 ]; then
  resolve_lmp
  resolve_plugin
fi
mkdir -p "$OUT"
mpi_env

# run CASE NR MODE: one deck run in its own folder
run() {
  local case=$1 nr=$2 mode=$3 dir deck vars=()
  dir=$OUT/${case}_nr${nr}_${mode}_np${NP}
  if [ -f "$dir/log.lammps" ] && grep -q "^MPS \(strip\|taylor\) .*reference updates" "$dir/log.lammps"; then
    return 0
  fi
  mkdir -p "$dir"
  case $case in
    strip) deck=in.strip ;;
    bilinear | wilkins) deck=in.taylor; vars=(-var case "$case") ;;
    fast*) deck=in.taylor; vars=(-var case fast -var speed "${case#fast}") ;;
    *) echo "convergence.sh: unknown case $case" >&2; exit 2 ;;
  esac
  [ "$mode" = adapt ] && vars+=(-var adapt 0.5)
  local start end
  start=$(date +%s.%N)
  # a copy: LAMMPS reads its input as it goes, so an edit of the deck would reach a running run
  cp "$REPO/examples/taylor/$deck" "$dir/$deck"
  (cd "$dir" && mpirun --oversubscribe -np "$NP" "$LMP_BIN" -in "$deck" \
    -var src "$REPO/examples/taylor" -var plugin "$PLUGIN" -var nr "$nr" "${vars[@]}" \
    -log log.lammps > screen.txt 2>&1) || true
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f\n", b - a }' > "$dir/wall.txt"
  echo "  $case nr $nr $mode: $(grep -h "^MPS \(strip\|taylor\) .*reference updates\|^ERROR" "$dir/log.lammps" | head -1)"
}

if [ "$REPORT" = 0 ]; then
  for spec in "${CASES[@]}"; do
    case=${spec%%:*}
    if [ "$spec" != "$case" ]; then nrs=${spec#*:}; nrs=${nrs//,/ }
    elif [ "$case" = strip ]; then nrs="4 8 12 16"
    else nrs="4 6 8"; fi
    for nr in $nrs; do
      run "$case" "$nr" adapt
      [ "$FIXED" = 1 ] && run "$case" "$nr" fixed
    done
  done
fi

# the table, from every log in out/convergence
python3 - "$OUT" <<'EOF'
import glob, os, re, sys
out = sys.argv[1]
rows = []
for log in glob.glob(os.path.join(out, '*', 'log.lammps')):
    name = os.path.basename(os.path.dirname(log))
    m = re.match(r'(\w+?)_nr(\d+)_(adapt|fixed)_np(\d+)$', name)
    if not m:
        continue
    case, nr, mode, np = m.group(1), int(m.group(2)), m.group(3), int(m.group(4))
    text = open(log, errors='replace').read()
    wall = open(os.path.join(os.path.dirname(log), 'wall.txt')).read().strip() \
        if os.path.exists(os.path.join(os.path.dirname(log), 'wall.txt')) else ''
    err = re.search(r'^ERROR.*', text, re.M)
    L = R = ke = ups = None
    s = re.search(r'^MPS strip nr \d+: length ([\d.]+) mm, largest half-width ([\d.]+) mm.*KE left '
                  r'([-\d.e+]+) J/m, reference updates (\d+)', text, re.M)
    t = re.search(r'^MPS taylor \w+ nr \d+ at [\d.]+ m/s: Lf ([\d.]+) mm .*Rf ([\d.]+) mm .*KE left '
                  r'([-\d.e+]+) J, reference updates (\d+)', text, re.M)
    q = re.search(r'^MPS taylor \w+ nr \d+: Lf/L0 ([\d.]+) .*Rf/R0 ([\d.]+) .*KE left '
                  r'([-\d.e+]+) J, reference updates (\d+)', text, re.M)
    if s:
        L, R, ke, ups = float(s.group(1)), float(s.group(2)), s.group(3), s.group(4)
    elif t:
        L, R, ke, ups = float(t.group(1)), float(t.group(2)), t.group(3), t.group(4)
    elif q:  # the reference cases print ratios
        geo = {'bilinear': (32.4, 3.2), 'wilkins': (23.47, 3.81)}[case]
        L, R = float(q.group(1)) * geo[0], float(q.group(2)) * geo[1]
        ke, ups = q.group(3), q.group(4)
    rows.append((case, mode, np, nr, L, R, ke, ups, wall, err.group(0)[:90] if err and L is None else ''))
rows.sort()
print('| case | step | ranks | nr | length (mm) | change | radius (mm) | change | updates | KE left | wall (s) |')
print('|---|---|---|---|---|---|---|---|---|---|---|')
prev = {}
for case, mode, np, nr, L, R, ke, ups, wall, err in rows:
    key = (case, mode, np)
    w = '%.0f' % float(wall) if wall else ''
    if L is None:
        print(f'| {case} | {mode} | {np} | {nr} | {err or "no result"} | | | | | | {w} |')
        continue
    dL = dR = ''
    if key in prev:
        dL = '%+.2f %%' % (100 * (L / prev[key][0] - 1))
        dR = '%+.2f %%' % (100 * (R / prev[key][1] - 1))
    prev[key] = (L, R)
    print(f'| {case} | {mode} | {np} | {nr} | {L:.3f} | {dL} | {R:.3f} | {dR} | {ups} | {ke} | {w} |')
EOF
