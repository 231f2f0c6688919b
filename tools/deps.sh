#!/usr/bin/env bash
# Install the Debian packages the build and tests need, only those that are missing.
set -euo pipefail

packages=(g++ make cmake git xz-utils ca-certificates libopenmpi-dev openmpi-bin libfftw3-dev
  libgtest-dev libgmock-dev libeigen3-dev libpng-dev libjpeg-dev zlib1g-dev gnuplot-nox time)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} packages present"
else
  echo "deps: installing ${missing[*]} (apt-get, a minute or two)"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  log=$(mktemp -t mps-deps.XXXXXX)
  { $sudo_cmd apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends \
      "${missing[@]}"; } >"$log" 2>&1 || { tail -20 "$log"; echo "deps: apt-get failed (log: $log)"; exit 1; }
  rm -f "$log"
fi
