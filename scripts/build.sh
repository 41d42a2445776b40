#!/usr/bin/env bash
# Configure and build rotorsim in Release (build/), using both cores.
# Simbody: by default the Release library that scripts/build-simbody.sh builds once from Debian's own
# source package into ~/.cache/rotorsim (about 6 min on 2 cores the first time; docs/performance.md
# measures what it gives). ROTORSIM_SIMBODY=system builds against Debian's packaged library instead
# (the fallback: the same results, slower steps).
set -euo pipefail
cd "$(dirname "$0")/.."
case "${ROTORSIM_SIMBODY:-release}" in
  release) sbdir=$(find "$(scripts/build-simbody.sh)" -name SimbodyConfig.cmake -printf '%h\n' | head -1) ;;
  system)  sbdir=$(dpkg -L libsimbody-dev | grep '/SimbodyConfig.cmake$' | xargs dirname) ;;
  *) echo "build.sh: ROTORSIM_SIMBODY must be release or system, not '${ROTORSIM_SIMBODY}'" >&2; exit 2 ;;
esac
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSimbody_DIR="$sbdir" >/dev/null
cmake --build build -j"$(nproc)"
