#!/usr/bin/env bash
# Installs every Debian package the project needs and builds a LAMMPS with the
# PLUGIN package from Debian's own source package, cached outside the repository.
#
# usage: tools/build/setup.sh [--print-prefix]
#   EPICELL_CACHE  cache folder (default /var/cache/epicell2d); the LAMMPS build goes to
#                  $EPICELL_CACHE/lammps-<debian version>, reused when it is complete.
#   EPICELL_LAMMPS_SUITE  Debian suite whose source package to build (default: this
#                  machine's own, e.g. bookworm; 'trixie' brings LAMMPS 4 Feb 2025).
set -euo pipefail

cache=${EPICELL_CACHE:-/var/cache/epicell2d}
suite=${EPICELL_LAMMPS_SUITE:-}
print_prefix=0
for a in "$@"; do
  case "$a" in
    --print-prefix) print_prefix=1 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown argument '$a' (see --help)" >&2; exit 2 ;;
  esac
done

log() { echo "[setup] $*" >&2; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

packages=(build-essential cmake dpkg-dev libopenmpi-dev openmpi-bin libeigen3-dev
  libgtest-dev libgmock-dev libpng-dev libjpeg-dev zlib1g-dev libfftw3-dev
  python3-numpy python3-scipy python3-matplotlib python3-pytest ffmpeg xz-utils)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# deb-src entries derived from this machine's own Debian entries: no host name is
# written into the repository, and the snapshot/mirror in use stays the one in use.
src_list=/etc/apt/sources.list.d/epicell2d-src.sources
ensure_deb_src() {
  local want_suite=$1
  if [ -f "$src_list" ] && grep -q "Suites:.*\b$want_suite\b" "$src_list"; then return; fi
  local tmp; tmp=$(mktemp)
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ "$f" = "$src_list" ] && continue
    grep -q '^URIs:.*debian' "$f" || continue
    awk -v s="$want_suite" '
      /^Types:/ {print "Types: deb-src"; next}
      /^Suites:/ {
        if ($0 ~ /security/) { print "Suites: " s "-security" } else { print "Suites: " s }
        next }
      {print}' "$f" >> "$tmp"
    echo >> "$tmp"
  done
  if [ -f /etc/apt/sources.list ]; then
    grep -E '^deb ' /etc/apt/sources.list | grep debian | sed 's/^deb /deb-src /' > "$tmp.list" || true
  fi
  as_root install -m 644 "$tmp" "$src_list"
  rm -f "$tmp" "$tmp.list"
  need_update=1
}

need_update=0
this_suite=$(. /etc/os-release; echo "${VERSION_CODENAME:-bookworm}")
suite=${suite:-$this_suite}
ensure_deb_src "$suite"
if [ ${#missing[@]} -gt 0 ] || [ "$need_update" = 1 ] || [ ! -d /var/lib/apt/lists ] \
   || [ -z "$(ls /var/lib/apt/lists/ 2>/dev/null | grep -i source || true)" ]; then
  log "apt-get update"
  as_root apt-get update -q >&2
fi
if [ ${#missing[@]} -gt 0 ]; then
  log "installing: ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
fi

# showsrc lists every suite it knows: take the oldest (this machine's own suite) or,
# when another suite was asked for, the newest
version=$(apt-cache -o APT::Default-Release="$suite" showsrc lammps 2>/dev/null \
  | awk '/^Version:/ {print $2}' | sort -V | { if [ "$suite" = "$this_suite" ]; then head -1; else tail -1; fi; })
[ -n "$version" ] || { echo "setup.sh: no LAMMPS source package found for suite '$suite'; check the deb-src entry $src_list" >&2; exit 1; }
# bump when the build recipe below changes, so that stale caches are not reused
recipe=2
prefix="$cache/lammps-$version-r$recipe"
if [ -f "$prefix/.complete" ]; then
  log "reusing LAMMPS $version in $prefix"
  [ "$print_prefix" = 1 ] && echo "$prefix"
  exit 0
fi

log "building LAMMPS $version into $prefix (about 5 minutes on 2 cores)"
as_root mkdir -p "$cache"
work="$cache/src-$version"
rm -rf "$work"; mkdir -p "$work"
( cd "$work" && apt-get source -q --download-only "lammps=$version" >&2 )
tarball=$(ls "$work"/lammps_*.orig.tar.* | head -1)
mkdir -p "$work/tree"
tar -xf "$tarball" -C "$work/tree" --strip-components=1
src="$work/tree"

cmake -S "$src/cmake" -B "$work/build" -G "Unix Makefiles" \
  -D CMAKE_BUILD_TYPE=Release \
  -D CMAKE_INSTALL_PREFIX="$prefix" -D CMAKE_INSTALL_RPATH="$prefix/lib" \
  -D BUILD_SHARED_LIBS=on -D BUILD_MPI=on -D BUILD_OMP=on \
  -D LAMMPS_EXCEPTIONS=on -D LAMMPS_SIZES=smallbig \
  -D PKG_PLUGIN=on -D PKG_MOLECULE=on -D PKG_EXTRA-FIX=on -D PKG_OPENMP=on \
  -D WITH_PNG=on -D WITH_JPEG=on -D WITH_GZIP=on -D WITH_FFMPEG=on \
  -D CMAKE_CXX_FLAGS="-O2 -g1" >&2
cmake --build "$work/build" -j"$(nproc)" >&2
cmake --install "$work/build" >&2
# the plugin build needs the source headers (the LAMMPS plugin convention)
rm -rf "$prefix/src"; cp -r "$src/src" "$prefix/src"
rm -rf "$work"
echo "$version" > "$prefix/.complete"
log "LAMMPS $version ready in $prefix"
[ "$print_prefix" = 1 ] && echo "$prefix"
exit 0
