#!/usr/bin/env bash
# The host layer's acceptance against the installed package (called by scripts/run-tests.sh after it
# stages `cmake --install build --prefix build/stage`): the C++ host API, the C API from C and from
# Python ctypes, and the FMU through an importer of our own.
set -euo pipefail
cd "$(dirname "$0")/../.."
stage="$PWD/build/stage"
work="$PWD/build/host-tests"
rm -rf "$work" && mkdir -p "$work/fmu"
cmake -S tests/host -B "$work/build" -DCMAKE_PREFIX_PATH="$stage" -DFMI2_INCLUDE_DIR="$PWD/fmu" >/dev/null
cmake --build "$work/build" -j"$(nproc)" >/dev/null
models="$stage/share/rotorsim/models"
export LD_LIBRARY_PATH="$stage/lib"
"$work/build/readme_snippet" >/dev/null && echo "PASS: the README's library snippet runs as written on the default model"
"$work/build/host_api" "$models" "$work/reference.csv"
"$work/build/capi_c" "$models" "$work/reference.csv"
/usr/bin/python3 tests/host/capi.py "$stage/lib/librotorsim.so" "$models" "$work/reference.csv"
# the FMU as an importer unpacks it: its own binary and library, no LD_LIBRARY_PATH
(cd "$work/fmu" && cmake -E tar xf "$OLDPWD/build/rotorsim.fmu")
env -u LD_LIBRARY_PATH "$work/build/fmu_driver" "$work/fmu" "$work/reference.csv"
echo "host tests: 5 passed"
