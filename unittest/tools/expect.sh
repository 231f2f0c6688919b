#!/usr/bin/env bash
# Run a command and check its exit status and output. Negative tests need this rather than
# ctest's WILL_FAIL, which accepts any failure, a crash included.
# Usage: expect.sh STATUS [REGEX]... -- COMMAND [ARG]...
#   passes if COMMAND exits with STATUS and its output (stdout and stderr) matches every
#   extended REGEX.
set -uo pipefail

want=${1:?usage: expect.sh STATUS [REGEX]... -- COMMAND [ARG]...}
shift
regexes=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do
  regexes+=("$1")
  shift
done
[ $# -ge 2 ] || { echo "usage: expect.sh STATUS [REGEX]... -- COMMAND [ARG]..." >&2; exit 2; }
shift

out=$("$@" 2>&1)
got=$?
printf '%s\n' "$out"
if [ "$got" -ne "$want" ]; then
  echo "expect: exit status $got, expected $want"
  exit 1
fi
for re in "${regexes[@]}"; do
  if ! grep -Eq -- "$re" <<<"$out"; then
    echo "expect: output does not match /$re/"
    exit 1
  fi
done
echo "expect: exit status $got and output as expected"
