#!/usr/bin/env bash
# Fetch the LAMMPS 4Feb2025 source (Debian 13 source package) into a cache folder and unpack it.
# The machine's apt configuration is left untouched: apt gets a private sources file and lists
# folder, and the archive URI is taken from the Debian entry the machine already has.
# Usage: tools/fetch_lammps.sh CACHE_DIR     -> prints the unpacked tree's path on stdout
set -euo pipefail

cache=${1:?usage: fetch_lammps.sh CACHE_DIR}
version=20250204+dfsg.1-2
tarball=lammps_20250204+dfsg.1.orig.tar.xz
sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
tree="$cache/lammps-4Feb2025"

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
  apt_dir="$cache/apt"
  mkdir -p "$apt_dir/parts" "$apt_dir/lists/partial"
  cat > "$apt_dir/parts/trixie-src.sources" <<SRC
Types: deb-src
URIs: $uri
Suites: trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt_dir/parts"
        -o "Dir::State::Lists=$apt_dir/lists" -o Acquire::Languages=none)
  log "updating a private apt source list for trixie sources from $uri"
  apt-get "${opts[@]}" update >&2
  log "downloading lammps=$version source"
  # The .dsc may be missing while the tarball is served: keep going, the checksum decides.
  (cd "$cache" && apt-get "${opts[@]}" source --download-only "lammps=$version" >&2) || true
  [ -f "$cache/$tarball" ] || { log "download of $tarball failed"; exit 1; }
  echo "$sha256  $cache/$tarball" | sha256sum -c --status \
    || { log "checksum mismatch for $tarball"; rm -f "$cache/$tarball"; exit 1; }
fi

log "unpacking $tarball"
tmp=$(mktemp -d "$cache/unpack.XXXXXX")
tar -xJf "$cache/$tarball" -C "$tmp"
mv "$tmp/lammps-4Feb2025" "$tree"
rmdir "$tmp"
echo "$tree"
