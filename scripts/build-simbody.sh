#!/usr/bin/env bash
# Build Simbody in Release (NDEBUG, -O3) from Debian's source package of
# the installed libsimbody-dev version, into a prefix outside the repository, and print the prefix.
# Debian's binary package is built without NDEBUG (index checks and dynamic_cast checks on in every
# cache access) and with the hardening flags; docs/performance.md measures the difference.
#
#   scripts/build-simbody.sh [PREFIX]
#
# PREFIX defaults to $ROTORSIM_SIMBODY_PREFIX, else ~/.cache/rotorsim/simbody-VERSION-release (with
# the flags in the name when ROTORSIM_SIMBODY_OPT is not the default). Nothing is rebuilt when PREFIX
# already holds this version and these flags (the stamp file .rotorsim-simbody); about 6 min on 2
# cores otherwise. ROTORSIM_SIMBODY_OPT replaces the optimisation flag: default -O3 (Simbody's own
# Release flag is -O2; docs/performance.md measured both; the whole test suite passes with either). Needs a deb-src entry for Debian's archive: added (as
# /etc/apt/sources.list.d/rotorsim-deb-src.sources, from debian.sources) when apt has none.
set -euo pipefail
version=$(dpkg-query -W -f='${Version}' libsimbody-dev 2>/dev/null) || {
  echo "build-simbody.sh: libsimbody-dev is not installed (run scripts/setup-debian.sh first)" >&2; exit 1; }
opt=${ROTORSIM_SIMBODY_OPT:--O3}
tag=""; [ "$opt" != "-O3" ] && tag="$(printf '%s' "$opt" | tr -c 'A-Za-z0-9=' '_')"
prefix=${1:-${ROTORSIM_SIMBODY_PREFIX:-${XDG_CACHE_HOME:-$HOME/.cache}/rotorsim/simbody-${version}-release${tag}}}
stamp="$prefix/.rotorsim-simbody"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version release $opt" ]; then echo "$prefix"; exit 0; fi

SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
need=()
for p in dpkg-dev cmake g++ liblapack-dev libblas-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if ! apt-get source --print-uris "simbody=$version" >/dev/null 2>&1; then
  src=/etc/apt/sources.list.d/debian.sources
  [ -f "$src" ] || { echo "build-simbody.sh: no deb-src entry and no $src to derive one from" >&2; exit 1; }
  sed 's/^Types: deb$/Types: deb-src/' "$src" | $SUDO tee /etc/apt/sources.list.d/rotorsim-deb-src.sources >/dev/null
  $SUDO apt-get update -qq
fi
if ((${#need[@]})); then DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need[@]}"; fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq "simbody=$version" >/dev/null 2>&1) || {
  echo "build-simbody.sh: apt-get source simbody=$version failed" >&2; exit 1; }
srcdir=$(find "$work" -maxdepth 1 -type d -name 'simbody-*' | head -1)
# Simbody forces its Release flags into the cache ("-DNDEBUG -O2 ..."): the optimisation level is set there
sed -i "s|\"-DNDEBUG -O2 |\"-DNDEBUG $opt |g" "$srcdir/CMakeLists.txt"
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
echo "build-simbody.sh: building Simbody $version (Release, $opt) into $prefix" >&2
cmake -S "$srcdir" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DBUILD_TESTING=OFF -DBUILD_EXAMPLES=OFF -DBUILD_VISUALIZER=OFF -DBUILD_TESTS_AND_EXAMPLES_STATIC=OFF \
  -DBUILD_TESTS_AND_EXAMPLES_SHARED=OFF -DINSTALL_DOCS=OFF -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec/simbody" "${launcher[@]}" >/dev/null
cmake --build "$work/build" -j"$(nproc)" >/dev/null
cmake --install "$work/build" >/dev/null
echo "$version release $opt" > "$stamp"
echo "$prefix"
