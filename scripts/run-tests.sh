#!/usr/bin/env bash
# The test job: set up, build, run the whole suite, then build and run the
# example against the installed package as a host simulator would.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh
(cd build && ctest -j"$(nproc)" --output-on-failure)
rm -rf build/stage build/example
cmake --install build --prefix build/stage >/dev/null
cmake -S examples/host_sim -B build/example -DCMAKE_PREFIX_PATH="$PWD/build/stage" >/dev/null
cmake --build build/example -j"$(nproc)" >/dev/null
(cd examples/host_sim && LD_LIBRARY_PATH="$PWD/../../build/stage/lib" ../../build/example/host_sim rotor.xml)
echo "example: 1 passed, 0 failed"
