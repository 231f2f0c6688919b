#!/usr/bin/env bash
# Scaling benchmark: the 3D cold-spray impact (examples/coldspray/in.coldspray3d, copper on
# copper at 600 m/s, Johnson-Cook, contact and adhesion) during its first STEPS steps after
# contact, at several resolutions n (particles across the sphere):
#   growth:  n = 17, 21, 27, 34 (55k to 451k particles) on 1 rank: the cost per particle-step
#            must not grow with the particle count (linear total cost);
#   speedup: n = 27 (220k particles), 1 and 2 ranks alternating, REPS (3) of each, medians.
# Each row is one run; "load" is the 1-minute load average just before it (the machine's other
# jobs), so the wall times are upper bounds when it is above 0. Prints a markdown table and
# writes it to bench/scaling/results.md (a full run) or bench/scaling/out/results.md.
#
# Usage: bench/scaling/run.sh [--lmp PATH] [--quick] [--steps N]
#   --lmp PATH  LAMMPS binary; else $LMP, else $LAMMPS_BINARY_DIR/lmp, else lmp on PATH
#   --quick     n = 8 and 10 only, 20 steps (a smoke test)
#   --steps N   steps per run (default 100)
# Environment: MPS_PLUGIN (default build/mpsplugin.so), MPIRUN (default mpirun).
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
OUT=$HERE/out
STEPS=100
GROWTH=(17 21 27 34)
SPEEDUP_N=27
QUICK=0
LMP_BIN=${LMP:-}
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --quick) QUICK=1; STEPS=20; GROWTH=(8 10); SPEEDUP_N=10; shift ;;
    --steps) STEPS=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
source "$HERE/../lmp_binary.sh"
resolve_lmp
PLUGIN=${MPS_PLUGIN:-$ROOT/build/mpsplugin.so}
[ -f "$PLUGIN" ] || { echo "run.sh: no plugin $PLUGIN (set MPS_PLUGIN)" >&2; exit 2; }
PLUGIN=$(absolute_path "$PLUGIN")
MPIRUN=${MPIRUN:-mpirun}
[ -x /usr/bin/time ] || { echo "run.sh: needs GNU time (apt-get install time)" >&2; exit 2; }
mkdir -p "$OUT"
DECK=$ROOT/examples/coldspray/in.coldspray3d

# one run: n ranks -> "atoms loop_s peak_rss_kB load"
run_one() {
  local n=$1 np=$2 dir=$OUT/n${1}_np${2}
  mkdir -p "$dir"
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  # the run's time span: STEPS steps of 0.3 l0 / c_P (the deck's time step), l0 = 20 um / n
  local time; time=$(awk -v s="$STEPS" -v n="$n" 'BEGIN{printf "%.6e", s*0.3*(20e-6/n)/4615.3*1.0000001}')
  (cd "$dir" && /usr/bin/time -f "%M" -o rss.txt "$MPIRUN" --oversubscribe -np "$np" "$LMP_BIN" \
     -in "$DECK" -var src "$ROOT/examples/coldspray" -var plugin "$PLUGIN" -var n "$n" \
     -var time "$time" -var update 0 -var adapt 0 -log log.lammps > screen.log 2>&1) || {
    echo "run.sh: run n=$n np=$np failed, see $dir/screen.log" >&2; return 1; }
  local atoms loop steps
  # the timed run: the first with steps (the deck ends with a run 0 for its report)
  read -r loop steps atoms < <(awk '/^Loop time of/ && $9 > 0 {print $4, $9, $12}' "$dir/log.lammps" | head -1)
  echo "$atoms $loop $steps $(tail -1 "$dir/rss.txt") $load"
}

table="| n | particles | ranks | steps | loop time (s) | us per particle-step | vs smallest | peak RSS per rank (MB) | load before |
|---|---|---|---|---|---|---|---|---|"
base=""
for n in "${GROWTH[@]}"; do
  read -r atoms loop steps rss load < <(run_one "$n" 1)
  us=$(awk -v t="$loop" -v a="$atoms" -v s="$steps" 'BEGIN{printf "%.3f", 1e6*t/(a*s)}')
  [ -z "$base" ] && base=$us
  ratio=$(awk -v u="$us" -v b="$base" 'BEGIN{printf "%.2f", u/b}')
  table+=$'\n'"| $n | $atoms | 1 | $steps | $loop | $us | $ratio | $((rss / 1024)) | $load |"
  [ "$n" = "$SPEEDUP_N" ] && t1=$loop
done
# The machine's speed drifts by up to 1.7x over minutes (other virtual machines on the host):
# the speedup comes from alternating 1- and 2-rank runs, REPS of each, medians.
REPS=${REPS:-3}
t1s=() t2s=()
for r in $(seq "$REPS"); do
  read -r atoms loop steps rss load < <(run_one "$SPEEDUP_N" 1)
  t1s+=("$loop")
  read -r atoms loop steps rss2 load < <(run_one "$SPEEDUP_N" 2)
  t2s+=("$loop")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
m1=$(median "${t1s[@]}") m2=$(median "${t2s[@]}")
table+=$'\n'"| $SPEEDUP_N | $atoms | 1 (alternating, median of ${t1s[*]}) | $steps | $m1 | | | | |"
table+=$'\n'"| $SPEEDUP_N | $atoms | 2 (alternating, median of ${t2s[*]}) | $steps | $m2 | | | $((rss2 / 1024)) | |"
speedup=$(awk -v a="$m1" -v b="$m2" 'BEGIN{printf "%.2f", a/b}')

report="# Scaling: 3D cold-spray impact (in.coldspray3d, Cu/Cu 600 m/s)

$(date -u '+%d %b %Y'), $(getconf _NPROCESSORS_ONLN) cores, $(uname -m); command: bench/scaling/run.sh$( [ $QUICK = 1 ] && echo ' --quick' || true)

$table

Speedup from 1 to 2 ranks at n = $SPEEDUP_N: $speedup"
echo "$report"
if [ $QUICK = 0 ]; then echo "$report" > "$HERE/results.md"; else echo "$report" > "$OUT/results.md"; fi
