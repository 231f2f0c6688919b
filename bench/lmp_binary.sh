# Sourced by the bench scripts: resolve_lmp sets LMP_BIN, unless --lmp set it, to $LMP, else
# $LAMMPS_BINARY_DIR/lmp, else the LAMMPS the build was configured with, else lmp on PATH, as an
# absolute path; it stops the script with a message when there is none.
resolve_lmp() {
  local root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  [ -n "${LMP_BIN:-}" ] || LMP_BIN=${LMP:-}
  if [ -z "$LMP_BIN" ] && [ -n "${LAMMPS_BINARY_DIR:-}" ]; then LMP_BIN=$LAMMPS_BINARY_DIR/lmp; fi
  if [ -z "$LMP_BIN" ] && [ -f "$root/build/CMakeCache.txt" ]; then
    LMP_BIN=$(sed -n 's/^LAMMPS_EXECUTABLE:FILEPATH=//p' "$root/build/CMakeCache.txt")
  fi
  [ -n "$LMP_BIN" ] || LMP_BIN=$(command -v lmp || true)
  if [ -z "$LMP_BIN" ] || [ ! -x "$LMP_BIN" ]; then
    echo "$(basename "$0"): no LAMMPS binary: use --lmp PATH, LMP or LAMMPS_BINARY_DIR" >&2
    exit 2
  fi
  LMP_BIN=$(cd "$(dirname "$LMP_BIN")" && pwd)/$(basename "$LMP_BIN")
}

# absolute_path PATH: PATH made absolute (the runs start in folders of their own).
absolute_path() {
  echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
}

# resolve_plugin: PLUGIN, unless set, from MPS_PLUGIN, else build/mpsplugin.so of this clone,
# made absolute; stops the script with a message when the file is missing.
resolve_plugin() {
  local root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  PLUGIN=${PLUGIN:-${MPS_PLUGIN:-$root/build/mpsplugin.so}}
  [ -f "$PLUGIN" ] || { echo "$(basename "$0"): no plugin $PLUGIN (set MPS_PLUGIN)" >&2; exit 2; }
  PLUGIN=$(absolute_path "$PLUGIN")
}

# mpi_env: one OpenMP thread per rank, and Open MPI allowed to run as root (it refuses unless
# told, and the singleton lmp start-up asks it too).
mpi_env() {
  if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
  export OMP_NUM_THREADS=1
}

# bench_setup "$@": the options of the table scripts (--lmp PATH, --plugin PATH, --only GROUP,
# repeatable, --report, --help: the script's header comment), then, unless --report, the LAMMPS
# binary, the plugin and the MPI environment. Sets LMP_BIN, PLUGIN, ONLY and REPORT.
bench_setup() {
  LMP_BIN=${LMP:-} PLUGIN=${MPS_PLUGIN:-} ONLY=() REPORT=0
  while [ $# -gt 0 ]; do
    case $1 in
      --lmp) LMP_BIN=$2; shift 2 ;;
      --plugin) PLUGIN=$2; shift 2 ;;
      --only) ONLY+=("$2"); shift 2 ;;
      --report) REPORT=1; shift ;;
      -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
      *) echo "$(basename "$(dirname "$0")")/$(basename "$0"): unknown option '$1' (see --help)" >&2
         exit 2 ;;
    esac
  done
  [ "$REPORT" = 1 ] && return 0
  resolve_lmp
  resolve_plugin
  mpi_env
}

# want GROUP: GROUP was asked for with --only, or no --only was given
want() { [ ${#ONLY[@]} -eq 0 ] || [[ " ${ONLY[*]} " == *" $1 "* ]]; }
