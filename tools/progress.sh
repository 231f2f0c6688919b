# Sourced by build_lammps.sh and build.sh: run a build command with its output in a log, and
# print one line per 10 % of make's progress ("[ 42%]" lines) with the elapsed time and a
# linear estimate of the rest, so a long build says how far it has got without flooding.
# Usage: build_with_progress PREFIX LOG COMMAND [ARG...]    (status: the command's)
build_with_progress() {
  local prefix=$1 log=$2 start=$SECONDS next=10 line pct spent status
  shift 2
  : >"$log"
  while IFS= read -r line; do
    printf '%s\n' "$line" >>"$log"
    if [[ $line =~ ^\[\ *([0-9]+)%\] ]] && [ "${BASH_REMATCH[1]}" -ge "$next" ]; then
      pct=${BASH_REMATCH[1]} spent=$((SECONDS - start))
      if [ "$pct" -lt 100 ]; then
        printf '%s: %3d %% after %d min %02d s (about %d min left)\n' "$prefix" "$pct" \
          $((spent / 60)) $((spent % 60)) $(((spent * (100 - pct) / pct + 59) / 60)) >&2
      else
        printf '%s: 100 %% after %d min %02d s\n' "$prefix" $((spent / 60)) $((spent % 60)) >&2
      fi
      next=$((pct / 10 * 10 + 10))
    fi
  done < <("$@" 2>&1; echo "build_with_progress: exit status $?")
  status=$(tail -1 "$log" | sed -n 's/^build_with_progress: exit status //p')
  return "${status:-1}"
}
