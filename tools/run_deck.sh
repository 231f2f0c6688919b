#!/usr/bin/env bash
# Run one LAMMPS input deck under mpirun in a fresh scratch folder, then check the log and
# compare dumps against references: the command behind mps_add_deck_test
# (cmake/MPSDeckTest.cmake).
# Usage: run_deck.sh --scratch DIR --deck FILE --np N --lmp LMP --mpiexec MPIRUN --plugin SO
#                    --compare-tool MPS_DUMP_COMPARE [--var NAME=VALUE]...
#                    [--compare OUT:REF[:OPTIONS]]... [--check-log REGEX]...
#   lmp gets -var plugin SO -var src <deck folder> and the --var pairs; OUT is relative to the
#   scratch folder, OPTIONS go to mps_dump_compare, REGEX (extended) must match log.lammps.
set -uo pipefail

usage() {
  sed -n '5,9p' "$0" >&2
  exit 2
}

scratch='' deck='' np='' lmp='' mpiexec='' plugin='' tool=''
vars=() compares=() checks=()
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || usage
  case $1 in
    --scratch) scratch=$2 ;;
    --deck) deck=$2 ;;
    --np) np=$2 ;;
    --lmp) lmp=$2 ;;
    --mpiexec) mpiexec=$2 ;;
    --plugin) plugin=$2 ;;
    --compare-tool) tool=$2 ;;
    --var) vars+=("$2") ;;
    --compare) compares+=("$2") ;;
    --check-log) checks+=("$2") ;;
    *) usage ;;
  esac
  shift 2
done
for v in scratch deck np lmp mpiexec plugin tool; do
  [ -n "${!v}" ] || usage
done
[ -f "$deck" ] || { echo "run_deck: no deck $deck" >&2; exit 2; }
deck=$(realpath "$deck")

lmp_args=(-in "$deck" -var plugin "$plugin" -var src "$(dirname "$deck")")
for v in "${vars[@]}"; do
  [[ $v == ?*=* ]] || { echo "run_deck: --var $v: expected NAME=VALUE" >&2; exit 2; }
  lmp_args+=(-var "${v%%=*}" "${v#*=}")
done
lmp_args+=(-log log.lammps -echo screen)

rm -rf -- "$scratch" && mkdir -p -- "$scratch" && cd -- "$scratch" || exit 2

# CI containers often run as root, which Open MPI refuses without these.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# lmp is built with OpenMP; the ranks alone already fill the cores.
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

status=0
fail() {
  echo "run_deck: FAIL: $*"
  status=1
}

echo "run_deck: in $scratch: $mpiexec --oversubscribe -np $np $lmp ${lmp_args[*]}"
# No stdin: mpirun forwards it to rank 0 and would block on a CI runner's terminal. A private
# TMPDIR (isolate.sh): concurrent launchers must not share Open MPI's session directory.
bash "$(dirname "$(realpath "$0")")/isolate.sh" "$mpiexec" --oversubscribe -np "$np" "$lmp" \
  "${lmp_args[@]}" </dev/null 2>&1 | tee screen.log
rc=${PIPESTATUS[0]}
[ "$rc" -eq 0 ] || fail "lmp exited with status $rc"
[ -f log.lammps ] || fail "lmp wrote no log.lammps"
# Errors on ranks other than 0 reach the screen only, not the log.
if grep -Eq '^ERROR( on proc [0-9]+)?:' log.lammps screen.log 2>/dev/null; then
  fail "lmp reported an ERROR"
fi

if [ "$status" -eq 0 ]; then
  set -f # OPTIONS are word-split on purpose but must not be globbed
  for c in "${compares[@]}"; do
    [[ $c == ?*:?* ]] || { echo "run_deck: --compare $c: expected OUT:REF[:OPTIONS]" >&2; exit 2; }
    out=${c%%:*} rest=${c#*:}
    ref=${rest%%:*} opts=''
    [[ $rest == *:* ]] && opts=${rest#*:}
    echo "run_deck: compare $out with $ref $opts"
    # shellcheck disable=SC2086
    "$tool" $opts "$ref" "$out" || fail "$out differs from $ref (mps_dump_compare status $?)"
  done
  set +f
else
  [ ${#compares[@]} -eq 0 ] || echo "run_deck: dumps not compared: the run failed"
fi

for re in "${checks[@]}"; do
  grep -Eq -- "$re" log.lammps 2>/dev/null || fail "log.lammps does not match /$re/"
done

[ "$status" -eq 0 ] && echo "run_deck: PASS" || echo "run_deck: FAIL"
exit "$status"
