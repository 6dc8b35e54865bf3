#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# Installs every Debian package the project needs and builds a LAMMPS with the
# PLUGIN package from Debian's own source package, cached outside the repository.
# Installs a copy of the Python package epicell2d (tools/epicell2d: import epicell2d,
# epicell-analyse, epicell-cells) for /usr/bin/python3, offline, when its sources differ
# from the last copy installed; the repository's own scripts use the checkout instead.
#
# usage: tools/setup/setup.sh [--print-prefix]
#   EPICELL_CACHE  cache folder (default /var/cache/epicell2d); the LAMMPS build goes to
#                  $EPICELL_CACHE/lammps-<debian version>, reused when it is complete.
#   EPICELL_LAMMPS_SUITE  Debian suite whose source package to build (default: this
#                  machine's own, e.g. bookworm; 'trixie' brings LAMMPS 4 Feb 2025).
#                  Its deb-src entry is added next to this machine's own suite.
#   EPICELL_BUILD_JOBS  parallel build jobs (default: nproc); the build runs under nice.
#   EPICELL_KOKKOS  1 (the default): LAMMPS with its KOKKOS package too, against Debian's
#                  Kokkos 3.4.01 (libtrilinos-kokkos-dev, Serial back end), in
#                  $EPICELL_CACHE/lammps-<debian version>-r<recipe>-kokkos; the plugin
#                  built against it has the /kk styles (doc/kokkos.md). 0: without
#                  KOKKOS, in .../lammps-<debian version>-r<recipe>.
set -euo pipefail

cache=${EPICELL_CACHE:-/var/cache/epicell2d}
suite=${EPICELL_LAMMPS_SUITE:-}
print_prefix=0
for a in "$@"; do
  case "$a" in
    --print-prefix) print_prefix=1 ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown argument '$a' (see --help)" >&2; exit 2 ;;
  esac
done

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
log() { echo "[setup] $*" >&2; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

packages=(build-essential cmake dpkg-dev libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev libpng-dev libjpeg-dev zlib1g-dev libfftw3-dev
  python3-numpy python3-scipy python3-matplotlib python3-pytest ffmpeg xz-utils
  python3-pip python3-setuptools python3-wheel python3-venv)
kokkos=${EPICELL_KOKKOS:-1}
case "$kokkos" in 0|1) ;; *) echo "setup.sh: EPICELL_KOKKOS must be 0 or 1, not '$kokkos'" >&2; exit 2 ;; esac
# Debian ships Kokkos inside Trilinos: its KokkosConfig.cmake gives LAMMPS's EXTERNAL_KOKKOS
# the Kokkos::kokkos target (version 3.4.01, the one LAMMPS 29 Sep 2021 update 2 asks for)
[ "$kokkos" = 1 ] && packages+=(libtrilinos-kokkos-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# deb-src entries derived from this machine's own Debian entries: no host name is
# written into the repository, and the snapshot/mirror in use stays the one in use.
# The entries always carry this machine's own suite, plus every other suite asked for
# (now or earlier), so that switching EPICELL_LAMMPS_SUITE back and forth neither
# rewrites the list nor loses the default suite's source package.
src_list=/etc/apt/sources.list.d/epicell2d-src.sources
ensure_deb_src() {
  local want=("$@") have=() s f
  if [ -f "$src_list" ]; then
    mapfile -t have < <(awk '/^Suites:/ {for (i = 2; i <= NF; i++) if ($i !~ /-security$/) print $i}' \
      "$src_list" | sort -u)
  fi
  local suites=() seen=" "
  for s in "${want[@]}" "${have[@]}"; do
    case "$seen" in *" $s "*) continue ;; esac
    suites+=("$s"); seen+="$s "
  done
  local tmp; tmp=$(mktemp)
  # deb822 files: each enabled stanza of a Debian archive becomes a deb-src stanza
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && [ "$f" != "$src_list" ] || continue
    awk -v s="${suites[*]}" 'BEGIN { RS = ""; FS = "\n" }
      function binary(   i, n, w, k) {
        for (i = 1; i <= NF; i++) if ($i ~ /^Types:/) {
          n = split($i, w, " "); for (k = 2; k <= n; k++) if (w[k] == "deb") return 1 }
        return 0 }
      binary() && $0 ~ /(^|\n)URIs:[^\n]*debian/ && $0 !~ /(^|\n)Enabled: *no/ {
        sec = ($0 ~ /(^|\n)Suites:[^\n]*-security/)
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^Types:/) { print "Types: deb-src"; continue }
          if ($i ~ /^Suites:/) {
            n = split(s, a, " "); line = "Suites:"
            for (k = 1; k <= n; k++) line = line " " a[k] (sec ? "-security" : "")
            print line; continue }
          print $i }
        print "" }' "$f" >> "$tmp"
  done
  # one-line sources.list: "deb [options] URI suite components..." to deb822
  if [ -f /etc/apt/sources.list ]; then
    awk -v s="${suites[*]}" '$1 == "deb" && /debian/ {
        i = 2; signed = ""
        if ($i ~ /^\[/) {
          while (1) { if ($i ~ /^\[?signed-by=/) { signed = $i; sub(/^\[?signed-by=/, "", signed); sub(/\]$/, "", signed) }
                      if ($i ~ /\]$/) break; i++ }
          i++ }
        uri = $i; suite0 = $(i + 1); comps = ""
        for (k = i + 2; k <= NF; k++) comps = comps (comps == "" ? "" : " ") $k
        if (suite0 ~ /-updates$/ || seen[uri, suite0 ~ /-security/]++) next
        n = split(s, a, " "); line = "Suites:"
        for (k = 1; k <= n; k++) line = line " " a[k] ((suite0 ~ /-security/) ? "-security" : "")
        print "Types: deb-src"; print "URIs: " uri; print line; print "Components: " comps
        if (signed != "") print "Signed-By: " signed
        print "" }' /etc/apt/sources.list >> "$tmp"
  fi
  if [ -f "$src_list" ] && cmp -s "$tmp" "$src_list"; then rm -f "$tmp"; return; fi
  log "writing deb-src entries for: ${suites[*]} ($src_list)"
  src_backup=$(mktemp)
  if [ -f "$src_list" ]; then cp "$src_list" "$src_backup"; else rm -f "$src_backup"; fi
  as_root install -m 644 "$tmp" "$src_list"
  rm -f "$tmp"
  need_update=1
}
# An entry apt cannot fetch (a misspelt suite) would break every later apt-get update on
# this machine: put the previous entries back and stop.
apt_update() {
  if as_root apt-get update -q >&2; then
    [ -n "$src_backup" ] && rm -f "$src_backup"
    return 0
  fi
  if [ -n "$src_backup" ]; then
    log "apt-get update failed with the new deb-src entries: restoring the previous $src_list"
    if [ -f "$src_backup" ]; then as_root install -m 644 "$src_backup" "$src_list"; rm -f "$src_backup"
    else as_root rm -f "$src_list"; fi
    as_root apt-get update -q >&2 || true
  fi
  echo "setup.sh: apt-get update failed (suite '$suite' unknown to the mirror?)" >&2
  exit 1
}

need_update=0
src_backup=
this_suite=$(. /etc/os-release; echo "${VERSION_CODENAME:-bookworm}")
suite=${suite:-$this_suite}
ensure_deb_src "$this_suite" "$suite"
# a suite's Sources index is missing until apt-get update has fetched it
have_sources_index() {
  ls /var/lib/apt/lists/ 2>/dev/null | grep -q "_dists_$1_.*_source_Sources"
}
if [ ${#missing[@]} -gt 0 ] || [ "$need_update" = 1 ] || ! have_sources_index "$suite"; then
  log "apt-get update"
  apt_update
fi
if [ ${#missing[@]} -gt 0 ]; then
  log "installing: ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
fi

# The Python package for notebooks and the shell (import epicell2d in /usr/bin/python3,
# the commands epicell-analyse and epicell-cells): a regular install of a copy, built
# offline by Debian's setuptools, into /usr/local (pip's place for the system python; it
# needs --break-system-packages). Not an editable install: that would point at whichever
# clone ran setup.sh last, and break when a temporary clone is deleted. The copy is
# reinstalled when the sources differ from the copy's (a checksum in the cache folder).
# Scripts of the repository never use it: they run the checkout through PYTHONPATH.
install_python_package() {
  local stamp=$cache/python-epicell2d.sha256 sum tmp
  sum=$(cd "$root/tools" && find pyproject.toml epicell2d -type f \( -name '*.py' -o -name '*.toml' \) \
    -not -path '*/__pycache__/*' | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -d' ' -f1)
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$sum" ] &&
      (cd / && /usr/bin/python3 -I -c 'import epicell2d' 2> /dev/null); then
    return 0
  fi
  # built from a copy: building in tools/ would leave build/ and an egg-info there
  tmp=$(mktemp -d)
  cp -r "$root/tools/pyproject.toml" "$root/tools/epicell2d" "$tmp/"
  find "$tmp" -name __pycache__ -prune -exec rm -rf {} +
  chmod -R a+rX "$tmp"
  as_root env -u PYTHONPATH /usr/bin/python3 -m pip install --no-build-isolation --no-index --no-deps \
    --break-system-packages --root-user-action=ignore --disable-pip-version-check -q "$tmp" >&2
  rm -rf "$tmp"
  echo "$sum" | as_root tee "$stamp" > /dev/null
  log "installed the Python package epicell2d for /usr/bin/python3 (a copy of $root/tools/epicell2d;" \
    "import epicell2d, epicell-analyse, epicell-cells); the repository's scripts use the checkout"
}
as_root mkdir -p "$cache"
(
  flock 8
  install_python_package
) 8> "$cache/.lock-python"

# The source package version of the asked-for suite (or its -security/-updates
# pocket, when newer): apt-cache madison names the suite of every Sources entry.
version=$(apt-cache madison lammps 2>/dev/null \
  | awk -F'|' -v s="$suite" '$3 ~ / Sources *$/ {
      split($3, w, " "); split(w[2], d, "/")
      if (d[1] == s || d[1] == s "-security" || d[1] == s "-updates") { gsub(/ /, "", $2); print $2 } }' \
  | sort -V | tail -1)
[ -n "$version" ] || { echo "setup.sh: no LAMMPS source package found for suite '$suite'; check the deb-src entry $src_list" >&2; exit 1; }
# Debian's Kokkos (3.4.01, the one LAMMPS 29 Sep 2021 update 2 asks for with
# EXTERNAL_KOKKOS) is too old for later LAMMPS (4 Feb 2025 asks for 4.5.01): without an
# explicit EPICELL_KOKKOS=1, such a LAMMPS is built without KOKKOS, and the set-up says so
lammps_date=${version:0:8}
if [ "$kokkos" = 1 ] && [ -z "${EPICELL_KOKKOS:-}" ] && [[ "$lammps_date" =~ ^[0-9]{8}$ ]] \
    && [ "$lammps_date" -gt 20220107 ]; then
  log "LAMMPS $version needs a newer Kokkos than Debian's 3.4.01 (libtrilinos-kokkos-dev):" \
    "building it without KOKKOS, so the plugin has no /kk styles (EPICELL_KOKKOS=0 says so" \
    "without this message; EPICELL_KOKKOS=1 tries anyway)"
  kokkos=0
fi
# bump when the build recipe below changes, so that stale caches are not reused
recipe=2
variant=
kokkos_flags=()
if [ "$kokkos" = 1 ]; then
  variant=-kokkos
  kokkos_flags=(-D PKG_KOKKOS=on -D EXTERNAL_KOKKOS=on
    -D CMAKE_PROJECT_INCLUDE="$root/tools/setup/debian-kokkos.cmake")
fi
prefix="$cache/lammps-$version-r$recipe$variant"
if [ -f "$prefix/.complete" ]; then
  log "reusing LAMMPS $version in $prefix"
  [ "$print_prefix" = 1 ] && echo "$prefix"
  exit 0
fi

as_root mkdir -p "$cache"
# one build per version at a time: a second setup.sh waits, then reuses the result
exec 9>"$cache/.lock-$version$variant"
if ! flock -n 9; then
  log "another setup.sh is building LAMMPS $version: waiting for it"
  flock 9
fi
if [ -f "$prefix/.complete" ]; then
  log "reusing LAMMPS $version in $prefix"
  [ "$print_prefix" = 1 ] && echo "$prefix"
  exit 0
fi

jobs=${EPICELL_BUILD_JOBS:-$(nproc)}
log "building LAMMPS $version into $prefix (10-20 minutes on 2 cores, niced; KOKKOS: $kokkos)"
work="$cache/src-$version$variant"
rm -rf "$work"; mkdir -p "$work"
# let apt's sandbox user write the download (else apt warns and downloads as root)
if [ "$(id -u)" = 0 ] && getent passwd _apt >/dev/null; then chown _apt "$work"; fi
# For another suite's package apt may fail on one file (e.g. the .dsc) after it has
# fetched, and checked against the Sources index, the orig tarball: that is enough, as
# the build uses the upstream tree only.
if ! ( cd "$work" && apt-get source -q --download-only "lammps=$version" >&2 ); then
  log "apt-get source reported an error; continuing if the orig tarball arrived"
fi
tarball=$(ls "$work"/lammps_*.orig.tar.* 2>/dev/null | grep -v '\.asc$' | head -1 || true)
[ -n "$tarball" ] || { echo "setup.sh: apt-get source fetched no orig tarball of lammps=$version into $work" >&2; exit 1; }
mkdir -p "$work/tree"
tar -xf "$tarball" -C "$work/tree" --strip-components=1
# orig component tarballs (lammps_<v>.orig-<name>.tar.*) unpack to <name>/, as dpkg-source does
for c in "$work"/lammps_*.orig-*.tar.*; do
  [ -f "$c" ] || continue
  case "$c" in *.asc) continue ;; esac
  name=${c##*.orig-}; name=${name%%.tar.*}
  mkdir -p "$work/tree/$name"
  tar -xf "$c" -C "$work/tree/$name" --strip-components=1
done
src="$work/tree"
[ -f "$src/cmake/CMakeLists.txt" ] && [ -f "$src/src/version.h" ] \
  || { echo "setup.sh: $tarball holds no LAMMPS tree (cmake/CMakeLists.txt, src/version.h)" >&2; exit 1; }

nice -n 10 cmake -S "$src/cmake" -B "$work/build" -G "Unix Makefiles" \
  -D CMAKE_BUILD_TYPE=Release \
  -D CMAKE_INSTALL_PREFIX="$prefix" -D CMAKE_INSTALL_RPATH="$prefix/lib" \
  -D BUILD_SHARED_LIBS=on -D BUILD_MPI=on -D BUILD_OMP=on \
  -D LAMMPS_EXCEPTIONS=on -D LAMMPS_SIZES=smallbig \
  -D PKG_PLUGIN=on -D PKG_MOLECULE=on -D PKG_EXTRA-FIX=on -D PKG_OPENMP=on \
  -D WITH_PNG=on -D WITH_JPEG=on -D WITH_GZIP=on -D WITH_FFMPEG=on \
  "${kokkos_flags[@]}" \
  -D CMAKE_CXX_FLAGS="-O2 -g1" >&2
nice -n 10 cmake --build "$work/build" -j"$jobs" >&2
cmake --install "$work/build" >&2
# the plugin build needs the source headers (the LAMMPS plugin convention)
rm -rf "$prefix/src"; cp -r "$src/src" "$prefix/src"
rm -rf "$work"
echo "$version" > "$prefix/.complete"
log "LAMMPS $version ready in $prefix"
[ "$print_prefix" = 1 ] && echo "$prefix"
exit 0
