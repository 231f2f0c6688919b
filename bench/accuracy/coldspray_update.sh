#!/usr/bin/env bash
# The cold-spray decks on the total-Lagrangian and on the updated-reference path:
# examples/coldspray/in.coldspray (2D, the paper's scaled scenes) and in.coldspray3d
# (3D, real size), each with -var update 0 (the decks' fixed step) and with -var update U
# (default 0.3) -var adapt 0.5 (fix mps/dt), at two resolutions, side by side: outcome,
# coefficient of restitution, flattening ratio, jet length, crater depth, the particle's and
# the substrate's largest plastic strain and temperature, the energy balance (the decks' "MPS
# energy" line) and the wall time.
#
# Usage: bench/accuracy/coldspray_update.sh [--lmp PATH] [--np N] [--update U] [--report]
#                                            [SCENE]...
#   SCENE  2d:CASE:V:L0 (in.coldspray, L0 the spacing in m) or 3d:CASE:V:N (in.coldspray3d,
#          N particles across the sphere); default: 2d:ti_ti:100 and 2d:ti_ti:600 at 0.8 and
#          0.4 mm, 2d:cu_steel:350 at 0.8 and 0.4 mm, 3d:cu_cu:600 and 3d:ti_ti:600 at 8 and 12
#   --np N   ranks per run (default 2)
# A run whose log has the deck's result lines is not repeated (delete its folder to rerun).
# Environment: MPS_PLUGIN (default build/mpsplugin.so of this clone).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
OUT=$HERE/out/coldspray_update
NP=2
U=0.3
REPORT=0
LMP_BIN=${LMP:-}
SCENES=()
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --np) NP=$2; shift 2 ;;
    --update) U=$2; shift 2 ;;
    --report) REPORT=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "coldspray_update.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) SCENES+=("$1"); shift ;;
  esac
done
[ ${#SCENES[@]} -gt 0 ] || SCENES=(2d:ti_ti:100:0.8e-3 2d:ti_ti:100:0.4e-3 2d:ti_ti:600:0.8e-3
  2d:ti_ti:600:0.4e-3 2d:cu_steel:350:0.8e-3 2d:cu_steel:350:0.4e-3 3d:cu_cu:600:8
  3d:cu_cu:600:12 3d:ti_ti:600:8 3d:ti_ti:600:12)

source "$HERE/../lmp_binary.sh"
if [ "$REPORT" = 0 ]; then
  resolve_lmp
  resolve_plugin
fi
mkdir -p "$OUT"
mpi_env

run() {
  local dim=$1 case=$2 v=$3 res=$4 update=$5 deck vars dir
  dir=$OUT/${dim}_${case}_${v}_${res}_u${update}
  if [ -f "$dir/log.lammps" ] && grep -q "^MPS   max plastic strain" "$dir/log.lammps"; then return 0; fi
  mkdir -p "$dir"
  if [ "$dim" = 2d ]; then deck=in.coldspray; vars=(-var l0 "$res")
  else deck=in.coldspray3d; vars=(-var n "$res"); fi
  # the updated reference compresses particles far below l0: it runs with fix mps/dt 0.5 (at
  # most the decks' fixed step); the total-Lagrangian runs keep the decks' fixed step
  local adapt=()
  [ "$update" != 0 ] && adapt=(-var adapt 0.5)
  # a copy: LAMMPS reads its input as it goes
  cp "$REPO/examples/coldspray/$deck" "$dir/$deck"
  local start end
  start=$(date +%s.%N)
  (cd "$dir" && mpirun --oversubscribe -np "$NP" "$LMP_BIN" -in "$deck" \
    -var src "$REPO/examples/coldspray" -var plugin "$PLUGIN" -var case "$case" -var v "$v" \
    -var update "$update" "${adapt[@]}" "${vars[@]}" -log log.lammps > screen.txt 2>&1) || true
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f\n", b - a }' > "$dir/wall.txt"
  echo "  $dim $case $v m/s res $res update $update: $(grep -h "^MPS coldspray\|^ERROR" "$dir/log.lammps" | head -1)"
}

if [ "$REPORT" = 0 ]; then
  for scene in "${SCENES[@]}"; do
    IFS=: read -r dim case v res <<< "$scene"
    run "$dim" "$case" "$v" "$res" 0
    run "$dim" "$case" "$v" "$res" "$U"
  done
fi

python3 - "$OUT" <<'EOF'
import glob, os, re, sys
rows = []
for log in sorted(glob.glob(os.path.join(sys.argv[1], '*', 'log.lammps'))):
    d = os.path.dirname(log)
    dim, case, v, res, u = re.match(r'(2d|3d)_(\w+?)_(\d+)_([\de.-]+)_u([\d.]+)$', os.path.basename(d)).groups()
    t = open(log, errors='replace').read()
    wall = open(os.path.join(d, 'wall.txt')).read().strip() if os.path.exists(os.path.join(d, 'wall.txt')) else ''
    g = lambda pat: (re.search(pat, t, re.M) or [None, ''])[1]
    out = g(r'^MPS coldspray\S* .*?: (adhered|rebounded)')
    if not out:
        err = g(r'^(ERROR.*)')
        rows.append((dim, case, int(v), res, u, (err or 'no result')[:80], '', '', '', '', '', '', '', '', '', wall, ''))
        continue
    unit = 'mm' if dim == '2d' else 'um'
    rows.append((dim, case, int(v), res, u, out, g(r'coefficient of restitution ([-\d.]+)'),
                 g(r'flattening ratio ([\d.]+)'), g(r'jet length ([-\d.]+) ' + unit),
                 g(r'crater depth ([-\d.]+) ' + unit),
                 g(r'max plastic strain particle ([\d.]+)'), g(r'substrate ([\d.]+); max temperature'),
                 g(r'max temperature particle ([\d.]+) K'), g(r'K substrate ([\d.]+) K'),
                 g(r'reference updates (\d+)') or g(r'^\s*\d+\s.*\s(\d+)\s*$'), wall,
                 g(r'balance ([\d.]+) of the initial')))
rows.sort(key=lambda r: (r[0], r[1], r[2], float(r[3]) if r[0] == '2d' else -float(r[3]), float(r[4])))
print('| scene | resolution | update | outcome | restitution | flattening | jet | crater | eps_p particle | eps_p substrate | T particle (K) | T substrate (K) | energy balance | wall (s) |')
print('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
for r in rows:
    dim, case, v, res, u = r[:5]
    unit = 'mm' if dim == '2d' else 'um'
    resl = f'l0 {float(res)*1e3:g} mm' if dim == '2d' else f'{res} across'
    print(f'| {dim} {case} {v} m/s | {resl} | {u} | {r[5]} | {r[6]} | {r[7]} | {r[8]} {unit if r[8] else ""} | {r[9]} {unit if r[9] else ""} | {r[10]} | {r[11]} | {r[12]} | {r[13]} | {r[16]} | {r[15]} |')
EOF
