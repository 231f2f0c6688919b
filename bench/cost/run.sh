#!/usr/bin/env bash
# Cost benchmark of elastic-plastic particle styles on one shared scene
# (scene.inc: 30^3 simple-cubic copper block, range 3.0001 l0, 200 steps).
#
# For every row of STYLES below it measures, in one invocation:
#   partners      average partner count (separate 0-step run with -var count 1)
#   us/p-step     median over REPS 1-rank runs of loop time / (steps * atoms)
#   B/particle    (peak RSS at N - peak RSS at N=4) / (atoms difference)
#   speedup       median 1-rank loop time / one 2-rank loop time
# and writes a markdown table (stdout and results.md) and a bar chart.
#
# Usage: bench/cost/run.sh [--lmp PATH] [--quick] [--styles a,b,...]
#   --lmp PATH   LAMMPS binary; else $LMP, else $LAMMPS_BINARY_DIR/lmp,
#                else lmp on PATH
#   --quick      smoke test: N=12, 1 repeat, no waiting for a quiet machine
#   --styles     run only these rows (deck names, comma separated)
# Environment:
#   MPS_PLUGIN   path of mpsplugin.so, passed to every deck as -var plugin
#   MPIRUN       MPI launcher (default: mpirun)
#   MAX_OTHERS   cores other processes may use during a timed run (0.1)
#   RETRIES      repeats of a timed run that exceeded MAX_OTHERS (3)
#   QUIET_WAIT   seconds to wait for a quiet machine before a timed run (300)
#   WAIT_TOTAL   seconds of waiting in all, then no more waits or repeats (1800)
#
# Only a full run of all rows overwrites bench/cost/results.md and cost.png;
# --quick or --styles write them into the output folder (bench/cost/out/).
#
# Adding a row: write bench/cost/in.<name> (start from a peer deck: include
# scene.inc, keep the velocity/neighbor/run block, print "PARTNERS avg max"
# after the run when count=1, see in.lj_cut) and add one line to STYLES.
# A plugin deck loads it with `plugin load ${plugin}`.
set -euo pipefail

# deck name | label | brief's value: us/p-step / ratio / B/particle / speedup | extra lmp args
# The first row is the yardstick of the "ratio" column.
STYLES=(
  "lj_cut       | lj/cut (yardstick)       | 0.299 / 1.0 / 392 / 1.78  |"
  "peri_lps     | peri/lps                 | 3.64 / 12.2 / 2447 / 1.91 |"
  "peri_eps     | peri/eps                 | 5.63 / 18.8 / 4442 / 1.97 |"
  "tlsph_linear | smd/tlsph linear elastic | 8.95 / 29.9 / 3837 / 1.96 |"
  "tlsph_jc     | smd/tlsph Johnson-Cook   | 9.23 / 30.8 / 3851 / 1.98 |"
  "mps_tensor   | mps tensor elastic       | target 0.9 / 3.0 / <1024 / 1.9 |"
  "mps_tensor_jc | mps tensor J2 Johnson-Cook | target +30% over elastic |"
  "mps_pairwise | mps pairwise elastic     | - |"
  "mps_tensor_yield    | mps tensor elastic, 2000/s periodic | - |"
  "mps_tensor_jc_yield | mps tensor J2 Johnson-Cook, every particle yielding | target +30% over elastic 2000/s |"
)

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
OUT=$HERE/out
N=30
NMEM=4          # baseline block for the memory difference
STEPS=200
REPS=3
MAX_OTHERS=${MAX_OTHERS:-0.1}
RETRIES=${RETRIES:-3}
QUIET_WAIT=${QUIET_WAIT:-300}
WAIT_TOTAL=${WAIT_TOTAL:-1800}
ONLY=""
LMP_BIN=${LMP:-}

while [ $# -gt 0 ]; do
  case $1 in
    --lmp)    LMP_BIN=$2; shift 2 ;;
    --quick)  N=12; REPS=1; RETRIES=0; WAIT_TOTAL=0; shift ;;
    --styles) ONLY=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

source "$HERE/../lmp_binary.sh"
resolve_lmp
# GNU time: the shell keyword has no peak-RSS format
[ -x /usr/bin/time ] || { echo "run.sh: needs GNU time (apt-get install time)" >&2; exit 2; }
command -v gnuplot >/dev/null || echo "run.sh: no gnuplot, skipping the chart" >&2

MPIRUN=${MPIRUN:-mpirun}
MPIFLAGS=()
# Open MPI pins rank 0 to core 0 in every job; next to other jobs that stacks
# them on one core while the other idles: let the kernel place the ranks
if "$MPIRUN" --version 2>/dev/null | grep -q 'Open MPI'; then MPIFLAGS=(--bind-to none); fi
# Open MPI refuses root unless told; CI and our machines run as root
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
# the OPENMP package is built in: keep each rank on one thread
export OMP_NUM_THREADS=1

PLUGIN_ARGS=()
[ -n "${MPS_PLUGIN:-}" ] && PLUGIN_ARGS=(-var plugin "$(absolute_path "$MPS_PLUGIN")")

trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; echo "${s%"${s##*[![:space:]]}"}"; }

# parse the rows
NAMES=()
declare -A LABEL=() BRIEF=() EXTRA=()
for row in "${STYLES[@]}"; do
  IFS='|' read -r f1 f2 f3 f4 <<<"$row"
  name=$(trim "$f1")
  if [ -n "$ONLY" ] && [[ ",$ONLY," != *",$name,"* ]]; then continue; fi
  [ -f "$HERE/in.$name" ] || { echo "run.sh: missing deck $HERE/in.$name" >&2; exit 2; }
  NAMES+=("$name")
  LABEL[$name]=$(trim "$f2"); BRIEF[$name]=$(trim "$f3"); EXTRA[$name]=$(trim "$f4")
done
[ ${#NAMES[@]} -gt 0 ] || { echo "run.sh: no style selected" >&2; exit 2; }
YARD=$(trim "${STYLES[0]%%|*}")

mkdir -p "$OUT"
rm -f "$OUT"/log.* "$OUT"/*.rss "$OUT"/*.cpu "$OUT"/*.stdout "$OUT"/*.best
T0=$SECONDS
HZ=$(getconf CLK_TCK)
declare -A FAILED=() OTHERS=()

# The machine may be shared (a developer building and testing next to the
# benchmark); its vCPUs share the hardware, so even a run that kept its own
# core at ~99% CPU use comes out 30-50% slower. Hence: count all busy CPU
# time of the machine during a run, subtract the run's own, and repeat runs
# during which others used more than MAX_OTHERS cores.
busy_s() { awk -v hz="$HZ" '/^cpu / {print ($2 + $3 + $4 + $7 + $8 + $9) / hz}' /proc/stat; }

# cores used by others over the next 5 s
others_now() {
  local b0; b0=$(busy_s); sleep 5
  awk -v b0="$b0" -v b1="$(busy_s)" 'BEGIN {printf "%.2f", (b1 - b0) / 5}'
}

# WAITED: total seconds spent waiting; past WAIT_TOTAL the benchmark stops
# waiting and repeating, so that a machine that stays busy still gets a result
WAITED=0
wait_quiet() {
  local waited=0 o
  while [ "$waited" -lt "$QUIET_WAIT" ] && [ "$WAITED" -lt "$WAIT_TOTAL" ]; do
    o=$(others_now)
    awk -v o="$o" -v m="$MAX_OTHERS" 'BEGIN {exit !(o <= m)}' && return 0
    [ "$waited" = 0 ] && echo "run.sh: others use $o cores, waiting for a quiet machine" >&2
    waited=$((waited + 5)); WAITED=$((WAITED + 5))
  done
  [ "$waited" -gt 0 ] && echo "run.sh: machine still busy after ${waited} s, running anyway" >&2
  return 0
}

# run_lmp TAG NAME NP NSIDE STEPS [extra -var ...]
# Runs from $HERE (decks include scene.inc by relative path). The inner GNU
# time of 1-rank runs gives the peak RSS of lmp itself, not of the launcher;
# the outer one the CPU time of the whole job, for OTHERS[TAG].
run_lmp() {
  local tag=$1 name=$2 np=$3 nside=$4 steps=$5; shift 5
  local wrap=() extra=() b0 b1
  [ "$np" = 1 ] && wrap=(/usr/bin/time -f %M -o "$OUT/$tag.rss")
  read -r -a extra <<<"${EXTRA[$name]}"
  printf '[%4ds] %-14s %-16s np=%s N=%s\n' $((SECONDS - T0)) "$name" "$tag" "$np" "$nside" >&2
  b0=$(busy_s)
  if ! (cd "$HERE" && /usr/bin/time -f '%e %U %S' -o "$OUT/$tag.cpu" \
          "$MPIRUN" "${MPIFLAGS[@]}" -np "$np" "${wrap[@]}" "$LMP_BIN" -in "in.$name" \
          -var N "$nside" -var steps "$steps" "$@" "${PLUGIN_ARGS[@]}" "${extra[@]}" \
          -log "$OUT/log.$tag" -screen none) >"$OUT/$tag.stdout" 2>&1; then
    echo "run.sh: $name failed, see $OUT/log.$tag and $OUT/$tag.stdout" >&2
    grep -h 'ERROR' "$OUT/log.$tag" "$OUT/$tag.stdout" 2>/dev/null | head -3 >&2 || true
    FAILED[$name]=1
    return 1
  fi
  b1=$(busy_s)
  OTHERS[$tag]=$(tail -n 1 "$OUT/$tag.cpu" | awk -v b="$(awk -v a="$b0" -v c="$b1" 'BEGIN {print c - a}')" \
                   '{o = (b - $2 - $3) / $1; printf "%.2f", o < 0 ? 0 : o}')
}

# timed TAG NAME NP NSIDE: a timed run, repeated while others disturbed it;
# the least disturbed try is kept
timed() {
  local tag=$1 try best="" f
  local files=("$OUT/log.$tag" "$OUT/$tag.cpu" "$OUT/$tag.rss")
  for try in $(seq 0 "$RETRIES"); do
    wait_quiet
    run_lmp "$@" "$STEPS" || return 1
    if [ -z "$best" ] || awk -v o="${OTHERS[$tag]}" -v b="$best" 'BEGIN {exit !(o < b)}'; then
      best=${OTHERS[$tag]}
      for f in "${files[@]}"; do [ -f "$f" ] && cp "$f" "$f.best"; done
    fi
    awk -v o="${OTHERS[$tag]}" -v m="$MAX_OTHERS" 'BEGIN {exit !(o <= m)}' && break
    [ "$WAITED" -ge "$WAIT_TOTAL" ] && break
    echo "run.sh: others used ${OTHERS[$tag]} cores during $tag$([ "$try" -lt "$RETRIES" ] && echo ', repeating')" >&2
  done
  for f in "${files[@]}"; do [ -f "$f.best" ] && mv "$f.best" "$f"; done
  OTHERS[$tag]=$best
}

# "seconds atoms steps" from the timed run of a log
loop_of() { awk '/^Loop time of/ {t=$4; s=$9; a=$12} END {if (t != "") print t, a, s}' "$1"; }
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {
  if (NR == 0) exit; print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2 }'; }

# 1. partner counts: also a smoke test of every deck before the long runs
declare -A PARTNERS=()
for name in "${NAMES[@]}"; do
  run_lmp "$name.count" "$name" 1 "$N" 0 -var count 1 || continue
  PARTNERS[$name]=$(awk '/^PARTNERS/ {printf "%s (max %s)", $2, $3}' "$OUT/log.$name.count")
done

# 2. memory baseline, 3. timed 1-rank repeats (interleaved, so that drift of
# the machine hits every style alike), 4. one 2-rank run each
for name in "${NAMES[@]}"; do
  [ -z "${FAILED[$name]:-}" ] && run_lmp "$name.n$NMEM" "$name" 1 "$NMEM" "$STEPS" || true
done
for rep in $(seq 1 "$REPS"); do
  for name in "${NAMES[@]}"; do
    [ -z "${FAILED[$name]:-}" ] && timed "$name.r$rep" "$name" 1 "$N" || true
  done
done
for name in "${NAMES[@]}"; do
  [ -z "${FAILED[$name]:-}" ] && timed "$name.np2" "$name" 2 "$N" || true
done
WALL=$((SECONDS - T0))

# reduce
declare -A COST=() MEM=() SPEED=() RAW=()
for name in "${NAMES[@]}"; do
  [ -n "${FAILED[$name]:-}" ] && continue
  times=() rss=() costs=() raw=()
  for rep in $(seq 1 "$REPS"); do
    read -r t a s < <(loop_of "$OUT/log.$name.r$rep")
    times+=("$t"); rss+=("$(tail -n 1 "$OUT/$name.r$rep.rss")")
    raw+=("$t (${OTHERS[$name.r$rep]})")
    costs+=("$(awk -v t="$t" -v a="$a" -v s="$s" 'BEGIN {print t / (s * a) * 1e6}')")
  done
  atoms=$a
  COST[$name]=$(median "${costs[@]}")
  read -r _ a0 _ < <(loop_of "$OUT/log.$name.n$NMEM")
  MEM[$name]=$(awk -v r1="$(median "${rss[@]}")" -v r0="$(tail -n 1 "$OUT/$name.n$NMEM.rss")" \
                   -v a1="$atoms" -v a0="$a0" 'BEGIN {printf "%.0f", (r1 - r0) * 1024 / (a1 - a0)}')
  read -r t2 _ _ < <(loop_of "$OUT/log.$name.np2")
  RAW[$name]="${raw[*]}; 2 ranks: $t2 (${OTHERS[$name.np2]})"
  SPEED[$name]=$(awk -v a="$(median "${times[@]}")" -v b="$t2" 'BEGIN {printf "%.2f", a / b}')
done
# a number that was measured next to other work is marked, not hidden
DISTURBED=0
for tag in "${!OTHERS[@]}"; do
  case $tag in *.r[0-9]*|*.np2)
    awk -v o="${OTHERS[$tag]}" -v m="$MAX_OTHERS" 'BEGIN {exit !(o > m)}' && DISTURBED=$((DISTURBED + 1)) ;;
  esac
done

# report
if [ -z "$ONLY" ] && [ "$N" = 30 ]; then RES=$HERE/results.md; PNG=$HERE/cost.png
else RES=$OUT/results.md; PNG=$OUT/cost.png; fi
LMPVER=unknown
for f in "$OUT"/log.*; do [ -f "$f" ] && LMPVER=$(head -n 1 "$f"); break; done
CPU=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
MPIVER=$("$MPIRUN" --version 2>/dev/null | head -n 1 || true)
ATOMS=$((N * N * N))

table() {
  echo "| style | partners | us/particle-step | ratio to lj/cut | B/particle | speedup 1->2 | brief's value |"
  echo "|---|---|---|---|---|---|---|"
  for name in "${NAMES[@]}"; do
    if [ -n "${FAILED[$name]:-}" ]; then
      echo "| ${LABEL[$name]} | failed | | | | | ${BRIEF[$name]} |"; continue
    fi
    ratio=-
    [ -n "${COST[$YARD]:-}" ] && ratio=$(awk -v a="${COST[$name]}" -v b="${COST[$YARD]}" 'BEGIN {printf "%.1f", a / b}')
    printf '| %s | %s | %.3g | %s | %s | %s | %s |\n' "${LABEL[$name]}" "${PARTNERS[$name]:-?}" \
      "${COST[$name]}" "$ratio" "${MEM[$name]}" "${SPEED[$name]}" "${BRIEF[$name]}"
  done
}

{
  echo "# Cost benchmark (bench/cost)"
  echo
  echo "Simple-cubic copper block of ${N}^3 = $ATOMS particles, l0 = 0.5 mm, range 3.0001 l0,"
  echo "gentle uniaxial compression, dt = 2e-8 s, $STEPS steps, skin 0.1 l0 (see scene.inc)."
  echo "us/particle-step: median of $REPS 1-rank runs of the LAMMPS loop time / (steps x particles)."
  echo "B/particle: (peak RSS of the ${N}^3 run - peak RSS of the ${NMEM}^3 run) / particle difference."
  echo "Speedup: median 1-rank loop time / loop time of one 2-rank run."
  echo "Brief's value: us/particle-step / ratio / B/particle / speedup measured in the design brief."
  echo
  table
  echo
  echo "Loop times (s) of the 1-rank runs, then of the 2-rank run; in brackets the"
  echo "cores that other processes used meanwhile (limit $MAX_OTHERS; a run above it was"
  echo "repeated up to $RETRIES times and the least disturbed try kept):"
  echo
  for name in "${NAMES[@]}"; do
    [ -z "${FAILED[$name]:-}" ] && echo "- ${LABEL[$name]}: ${RAW[$name]}"
  done
  if [ "$DISTURBED" -gt 0 ]; then
    echo
    echo "**Warning:** $DISTURBED timed runs shared the machine with other work; their numbers are high."
  fi
  echo
  echo "Machine: $CPU, $(getconf _NPROCESSORS_ONLN) cores; $(uname -sr)"
  echo "Software: $LMPVER; $MPIVER"
  echo "Date: $(date -u '+%Y-%m-%d %H:%M UTC'); whole benchmark: ${WALL} s"
  echo
  echo "Reproduce: \`bench/cost/run.sh --lmp PATH/lmp\`"
} >"$RES"

table
echo
echo "whole benchmark: ${WALL} s; written: $RES"

if command -v gnuplot >/dev/null; then
  dat=$OUT/cost.dat
  for name in "${NAMES[@]}"; do
    [ -n "${FAILED[$name]:-}" ] && continue
    brief=${BRIEF[$name]%%/*}; brief=$(trim "$brief")
    [[ $brief =~ ^[0-9.eE+-]+$ ]] || brief="?"
    printf '"%s" %s %s\n' "${LABEL[$name]}" "${COST[$name]}" "$brief"
  done >"$dat"
  # log axis: bars start at the decade below the cheapest row
  ymin=$(awk '{for (i = 2; i <= 3; i++) if ($i != "?" && (m == "" || $i < m)) m = $i}
              END {l = log(0.999 * m) / log(10); f = int(l); if (f > l) f--; print 10 ^ f}' "$dat")
  gnuplot <<EOF
set terminal pngcairo size 900,520 font ",10"
set output "$PNG"
set title "Cost per particle-step, ${N}^3 particles, 1 rank (lower is better)"
set ylabel "us per particle-step"
set logscale y
set yrange [$ymin:*]
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set grid ytics
set key top left
set xtics rotate by -20 noenhanced
set datafile missing "?"
plot "$dat" using 2:xtic(1) title "measured", "" using 3 title "design brief"
EOF
  echo "chart: $PNG"
fi

[ ${#FAILED[@]} -eq 0 ]
