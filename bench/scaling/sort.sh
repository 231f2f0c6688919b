#!/usr/bin/env bash
# What LAMMPS's spatial atom sort does to the 3D cold-spray scaling run (examples/coldspray/
# in.coldspray3d at n = 27, 220k particles, STEPS steps after contact): sorting off, bins of
# 0.65 l0 (the bin LAMMPS took from the contact cutoff before the pair style gave it one), and
# the pair style's bin (half of re + skin), on 1 and 2 ranks, REPS runs of each alternating,
# medians of the loop time. Verlet sorts at every run's setup, so the measured steps run on
# sorted atoms. Prints a markdown table and writes it to bench/scaling/sort.md.
# Usage: bench/scaling/sort.sh [--lmp PATH] [--n N] [--steps S] [--reps R]
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
N=27 STEPS=100 REPS=3 LMP_BIN=${LMP:-}
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --n) N=$2; shift 2 ;;
    --steps) STEPS=$2; shift 2 ;;
    --reps) REPS=$2; shift 2 ;;
    *) echo "sort.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
source "$HERE/../lmp_binary.sh"
resolve_lmp
PLUGIN=$(absolute_path "${MPS_PLUGIN:-$ROOT/build/mpsplugin.so}")
MPIRUN=${MPIRUN:-mpirun}
cores=$(nproc --all) # (nproc alone honours OMP_NUM_THREADS, set below)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
OUT=$HERE/out/sort
mkdir -p "$OUT"
time=$(awk -v s="$STEPS" -v n="$N" 'BEGIN{printf "%.6e", s*0.3*(20e-6/n)/4615.3*1.0000001}')

# one run -> "loop_s atoms"
run_one() {
  local label=$1 np=$2 dir=$OUT/$1_np$2
  shift 2
  mkdir -p "$dir"
  (cd "$dir" && "$MPIRUN" --oversubscribe -np "$np" "$LMP_BIN" -in "$ROOT/examples/coldspray/in.coldspray3d" \
     -var src "$ROOT/examples/coldspray" -var plugin "$PLUGIN" -var n "$N" -var time "$time" -var update 0 -var adapt 0 "$@" \
     -log log.lammps >screen.log 2>&1 </dev/null) || { echo "sort.sh: $label np $np failed ($dir)" >&2; return 1; }
  awk '/^Loop time of/{print $4, $12}' "$dir/log.lammps" | tail -1
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }

labels=(off bin0.65 style)
declare -A args=([off]="-var sort no" [bin0.65]="-var sortbin 0.65" [style]="")
table="| sorting | ranks | loop time (s), median | runs | us per particle-step | vs off |
|---|---|---|---|---|---|"
for np in 1 2; do
  declare -A times=()
  for r in $(seq "$REPS"); do
    for l in "${labels[@]}"; do
      # shellcheck disable=SC2086
      read -r loop atoms < <(run_one "$l" "$np" ${args[$l]})
      times[$l]="${times[$l]:-} $loop"
    done
  done
  # shellcheck disable=SC2086
  off=$(median ${times[off]})
  for l in "${labels[@]}"; do
    # shellcheck disable=SC2086
    m=$(median ${times[$l]})
    us=$(awk -v t="$m" -v a="$atoms" -v s="$STEPS" -v p="$np" 'BEGIN{printf "%.3f", 1e6*t*p/(a*s)}')
    table+=$'\n'"| $l | $np | $m | ${times[$l]# } | $us | $(awk -v a="$m" -v b="$off" 'BEGIN{printf "%.3f", a/b}') |"
  done
  unset times
done
bin=$(grep -o 'sorted in space every [0-9]* steps with bins of [0-9.e+-]*' \
  "$OUT/style_np1/log.lammps" | sed 's/.*bins of //' | head -1)
report="# Atom sorting on the 3D cold-spray scaling run (n = $N, $atoms particles, $STEPS steps)

$(date -u '+%d %b %Y'), $cores cores; command: bench/scaling/sort.sh; the style's bins: $bin m.
us per particle-step counts core time (loop time x ranks).

$table"
echo "$report"
echo "$report" >"$HERE/sort.md"
