#!/usr/bin/env bash
# Run a command with a temporary directory of its own, so that every MPI launch of the test
# suite is independent of every other one.
#
# Open MPI keeps its session directory (ompi.HOST.UID, and PMIx's rendezvous files) under
# TMPDIR; the first launcher on a machine creates it and the last one to exit removes it. Two
# tests that start mpirun (or an MPI singleton) at the same instant can race on that folder
# ("A call to mkdir was unable to create the desired directory ... File exists") and one of
# them dies in orte_init. With a private TMPDIR per test there is nothing shared to race on.
#
# Usage: isolate.sh COMMAND [ARG...]   (exit status: the command's)
# MPS_ISOLATE=0 runs COMMAND unchanged (to reproduce the shared-directory behaviour).
set -uo pipefail
[ $# -gt 0 ] || { echo "usage: isolate.sh COMMAND [ARG...]" >&2; exit 2; }
if [ "${MPS_ISOLATE:-1}" = 0 ]; then
  exec "$@"
fi
# Short paths: PMIx puts unix sockets here, whose names are limited to 108 bytes.
base=${MPS_ISOLATE_BASE:-/tmp}
dir=$(mktemp -d "$base/mps.XXXXXXXX") || { echo "isolate.sh: cannot create a folder in $base" >&2; exit 2; }
trap 'rm -rf -- "$dir"' EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
export TMPDIR=$dir TMP=$dir TEMP=$dir
# Open MPI 4 (orte) and 5 (prrte) read their session-directory base from these too; set them so
# that a site-wide MCA parameter file cannot point every test back at one shared folder.
export OMPI_MCA_orte_tmpdir_base=$dir PRTE_MCA_prte_tmpdir_base=$dir PMIX_SYSTEM_TMPDIR=$dir
"$@"
