#!/bin/bash
# Bodies whose spacing changes: the consistency and the wave reflection of a 2:1 (and 3:1) change
# inside one body, with the plugin given and, side by side, with a plugin without the correction
# (--before PATH, optional: a build of an earlier commit). Runs unittest/multires/in.transition
# (its header says what each case measures), one rank each, and prints one table; the logs go to
# bench/multires/out/.
#   bench/multires/run.sh [--lmp PATH] [--plugin PATH] [--before PATH]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
lmp=${LMP:-$(sed -n 's/^LAMMPS_EXECUTABLE:FILEPATH=//p' "$here/build/CMakeCache.txt" 2>/dev/null || true)}
plugin=$here/build/mpsplugin.so
before=''
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) lmp=$2 ;;
    --plugin) plugin=$2 ;;
    --before) before=$2 ;;
    *) echo "usage: $0 [--lmp PATH] [--plugin PATH] [--before PATH]" >&2; exit 2 ;;
  esac
  shift 2
done
[ -x "$lmp" ] || { echo "multires: no lmp (build first, or --lmp PATH)" >&2; exit 2; }
deck=$here/unittest/multires/in.transition
out=$here/bench/multires/out
mkdir -p "$out"
export OMP_NUM_THREADS=1

# name|vars: the cases of the table
cases=(
  "2D patch, periodic across the change|-var mode patch"
  "2D patch, faces meet the change|-var mode patch -var faces yes"
  "3D patch, periodic across the change|-var mode patch -var dim 3"
  "3D patch, faces meet the change|-var mode patch -var faces yes -var dim 3"
  "2D wave 40, re 1.5|"
  "2D wave 40, coarse zone at the fine spacing|-var coarse no"
  "2D wave 20, re 1.5|-var lambda 20"
  "2D wave 80, re 1.5|-var lambda 80"
  "2D wave 40, re 2|-var re 2"
  "2D wave 80, re 2|-var re 2 -var lambda 80"
  "2D wave 160, re 2|-var re 2 -var lambda 160 -var W 400 -var x0 220 -var nf 500"
  "2D wave 40, spacing ratio 3|-var ratio 3"
  "3D wave 40, re 1.5|-var dim 3 -var nf 120 -var x0 60 -var nc 80"
  "2D wave 40, two 2:1 steps (l0, 2 l0, 4 l0)|-var nm 60 -var nf 400 -var x0 200 -var nc 60 -var ny 8"
  "2D wave 80, two 2:1 steps (l0, 2 l0, 4 l0)|-var nm 60 -var nf 500 -var x0 260 -var W 200 -var nc 60 -var ny 8 -var lambda 80"
  "2D energy drift, free faces|-var absorb no"
)

measure() { # plugin log vars... -> the figure of the run
  local p=$1 log=$2
  shift 2
  (cd "$out" && "$lmp" -in "$deck" -var src "$here/unittest/multires" -var plugin "$p" \
    -var tol 1e300 -log none "$@" > "$log" 2>&1) || true
  sed -n -e 's/.*largest force away from the faces \([^ ]*\) .*/\1/p' \
    -e 's/.*(amplitude \([^)]*\)).*/\1/p' -e 's/.*initial - 1 = \([^ ]*\) .*/\1/p' "$log" | head -1
}

printf '| case | with the correction |%s\n' "${before:+ without (--before) |}"
printf '|---|---|%s\n' "${before:+---|}"
k=0
for c in "${cases[@]}"; do
  name=${c%%|*}
  read -r -a vars <<< "${c#*|}"
  k=$((k + 1))
  a=$(measure "$plugin" "$out/case$k.log" ${vars[@]+"${vars[@]}"})
  row="| $name | ${a:-failed (see out/case$k.log)} |"
  if [ -n "$before" ]; then
    b=$(measure "$before" "$out/case$k.before.log" ${vars[@]+"${vars[@]}"})
    row="$row ${b:-failed (see out/case$k.before.log)} |"
  fi
  echo "$row"
done
echo
echo "patch: largest force over E strain l0^(d-1); wave: reflected amplitude; energy: (ke + pe) / initial - 1"
