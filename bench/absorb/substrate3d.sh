#!/usr/bin/env bash
# The 3D cold-spray impact (examples/coldspray/in.coldspray3d, Cu/Cu) on its default substrate
# (3 d x 3 d x 1.2 d, bottom two layers held) against smaller substrates whose sides and bottom
# absorb (fix mps/absorb): particles, steps, loop time and the answer (outcome, restitution,
# flattening, crater, bonded pairs, energy balance) side by side, one rank per run, runs one
# after the other; and graded substrates (fine only in a block under the impact, twice as coarse
# outside: a substrate FACES:SIDE:HEIGHT:FINE_SIDE:FINE_DEPTH, all over d). Logs in
# bench/absorb/out/substrate3d/.
#   bench/absorb/substrate3d.sh [--lmp PATH] [--plugin PATH] [--n "12 16"] [--v 600] [--d 25e-6]
#     [--subs "held:3:1.2 yes:3:1.2 yes:2:0.8 yes:1.5:0.6 yes:3:1.2:1.5:0.6"]
#     [-- extra lmp -var pairs]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
source "$root/bench/lmp_binary.sh"
ns="12"
v=600
d=25e-6
subs="held:3:1.2 yes:3:1.2 yes:2:0.8 yes:1.5:0.6"
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --plugin) PLUGIN=$2; shift 2 ;;
    --n) ns=$2; shift 2 ;;
    --v) v=$2; shift 2 ;;
    --d) d=$2; shift 2 ;;
    --subs) subs=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "substrate3d.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
resolve_lmp
resolve_plugin
mpi_env
lmp=$LMP_BIN
out=$here/out/substrate3d
mkdir -p "$out"
deck=$root/examples/coldspray/in.coldspray3d

field() { # log pattern awk-program
  grep -m1 "$2" "$1" | awk "$3"
}
echo "| n | substrate (side x height / d) | faces | particles | steps | loop (s) | outcome | COR | flattening | crater (um) | bonded pairs | bonded share | balance |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in $ns; do
  for s in $subs; do
    IFS=: read -r faces side height fine_l fine_h <<<"$s"
    fine_l=${fine_l:-0}
    fine_h=${fine_h:-0.6}
    absorb=no
    [ "$faces" = yes ] && absorb=yes
    label="$side x $height"
    tag=$faces.$side.$height
    if [ "$fine_l" != 0 ]; then
      label="$label, fine $fine_l x $fine_h"
      tag=$tag.fine$fine_l.$fine_h
    fi
    # the extra -var pairs name the log too (runs of other settings keep their own)
    [ ${#extra[@]} -gt 0 ] && tag=$tag.$(printf '%s_' "${extra[@]}" | tr -c 'A-Za-z0-9._' '_')
    log=$out/cu_cu.n$n.v$v.$tag.log
    (cd "$root/examples/coldspray" && "$lmp" -in "$deck" -var plugin "$PLUGIN" -var case cu_cu \
      -var d "$d" -var n "$n" -var v "$v" -var absorb "$absorb" -var sub_l "$side" \
      -var sub_h "$height" -var fine_l "$fine_l" -var fine_h "$fine_h" ${extra[@]+"${extra[@]}"} \
      -log "$log" >/dev/null 2>&1) || true
    if ! grep -q "^MPS coldspray3d" "$log"; then
      echo "| $n | $label | $faces | | | | failed: $(grep -m1 ERROR "$log" | cut -c1-80) | | | | | | |"
      continue
    fi
    atoms=$(field "$log" "^Loop time" '{print $(NF-1)}')
    steps=$(field "$log" "^Loop time" '{print $(NF-4)}')
    loop=$(grep "^Loop time" "$log" | awk '{s += $4} END {printf "%.1f", s}')
    outcome=$(field "$log" "^MPS coldspray3d" '{for (i = 1; i <= NF; i++) if ($i ~ /^(adhered|rebounded)/) {print $i; exit}}')
    pairs=$(field "$log" "^MPS coldspray3d" '{for (i = 1; i <= NF; i++) if ($i == "bonded") {print $(i-1); exit}}')
    cor=$(field "$log" "^MPS   coefficient of restitution" '{print $NF}')
    flat=$(field "$log" "^MPS   deposit" '{for (i = 1; i <= NF; i++) if ($i == "ratio") {v = $(i+1); gsub(/[),]/, "", v); print v}}')
    crater=$(field "$log" "^MPS   deposit" '{for (i = 1; i <= NF; i++) if ($i == "depth") print $(i+1)}')
    share=$(field "$log" "^MPS   angle" '{for (i = 1; i <= NF; i++) if ($i == "contact") {print $(i+1); exit}}')
    bal=$(field "$log" "^MPS energy" '{for (i = 1; i <= NF; i++) if ($i == "balance") print $(i+1)}')
    echo "| $n | $label | $faces | $atoms | $steps | $loop | ${outcome%,} | $cor | $flat | $crater | $pairs | $share | $bal |"
  done
done
