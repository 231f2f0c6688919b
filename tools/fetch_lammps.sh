#!/usr/bin/env bash
# Fetch a LAMMPS source release (a Debian source package) into a cache folder and unpack it.
# The machine's apt configuration is left untouched: apt gets a private sources file and lists
# folder, and the archive URI is taken from the Debian entry the machine already has.
# Usage: tools/fetch_lammps.sh CACHE_DIR [VERSION]   -> prints the unpacked tree's path on stdout
#   VERSION: 4Feb2025 (default; Debian 13 "trixie") or 4Jul2026 (Debian unstable "sid")
set -euo pipefail

cache=${1:?usage: fetch_lammps.sh CACHE_DIR [VERSION]}
release=${2:-4Feb2025}
# release -> Debian suite, source package version, orig tarball, its sha256, top folder inside
case $release in
  4Feb2025)
    suite=trixie version=20250204+dfsg.1-2 tarball=lammps_20250204+dfsg.1.orig.tar.xz
    sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    top=lammps-4Feb2025 ;;
  4Jul2026)
    suite=sid version=20260704+dfsg-2 tarball=lammps_20260704+dfsg.orig.tar.gz
    sha256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    top='' ;; # this tarball has no top folder
  *)
    echo "fetch_lammps: unknown LAMMPS version '$release' (known: 4Feb2025, 4Jul2026)" >&2
    exit 2 ;;
esac
tree="$cache/lammps-$release"

log() { printf 'fetch_lammps: %s\n' "$*" >&2; }

if [ -f "$tree/src/lammps.cpp" ]; then
  echo "$tree"
  exit 0
fi
mkdir -p "$cache"

if [ ! -f "$cache/$tarball" ] || ! echo "$sha256  $cache/$tarball" | sha256sum -c --status; then
  uri=""
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    u=$(awk '/^URIs:/ {print $2; exit}' "$f")
    case "$u" in */debian) uri=$u; break ;; esac
  done
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri=$(awk '$1=="deb" && $2 !~ /^\[/ && $2 ~ /\/debian$/ {print $2; exit}' /etc/apt/sources.list)
  fi
  [ -n "$uri" ] || { log "no Debian archive URI found in the machine's apt sources"; exit 1; }
  apt_dir="$cache/apt-$suite"
  mkdir -p "$apt_dir/parts" "$apt_dir/lists/partial"
  cat > "$apt_dir/parts/$suite-src.sources" <<SRC
Types: deb-src
URIs: $uri
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt_dir/parts"
        -o "Dir::State::Lists=$apt_dir/lists" -o Acquire::Languages=none
        -o APT::Sandbox::User=root)
  apt_log="$cache/fetch-$release.log"
  log "reading the $suite source index from $uri (private apt lists in $apt_dir; log: $apt_log)"
  apt-get -qq "${opts[@]}" update >"$apt_log" 2>&1 || { cat "$apt_log" >&2; exit 1; }
  log "downloading LAMMPS $release: source package lammps=$version ($tarball)"
  # The .dsc may be missing while the tarball is served (apt then reports a 404 for it, in the
  # log): keep going, the tarball's checksum decides.
  (cd "$cache" && apt-get -qq "${opts[@]}" source --download-only "lammps=$version") \
    >>"$apt_log" 2>&1 || true
  [ -f "$cache/$tarball" ] || { tail -20 "$apt_log" >&2; log "download of $tarball failed"; exit 1; }
  echo "$sha256  $cache/$tarball" | sha256sum -c --status \
    || { log "checksum mismatch for $tarball"; rm -f "$cache/$tarball"; exit 1; }
fi

log "unpacking $tarball"
tmp=$(mktemp -d "$cache/unpack.XXXXXX")
tar -xf "$cache/$tarball" -C "$tmp"
if [ -n "$top" ]; then
  mv "$tmp/$top" "$tree"
  rmdir "$tmp"
else
  mv "$tmp" "$tree"
fi
echo "$tree"
