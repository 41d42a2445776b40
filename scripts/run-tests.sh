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
# the first published design's two extensions, built out of tree against the installed package as a
# user builds one, loaded from their model files and checked against their closed forms
rm -rf build/plugins-example
cmake -S examples/plugins -B build/plugins-example -DCMAKE_PREFIX_PATH="$PWD/build/stage" >/dev/null
cmake --build build/plugins-example -j"$(nproc)" >/dev/null
export LD_LIBRARY_PATH="$PWD/build/stage/lib" ROTORSIM_PLUGIN_PATH="$PWD/build/plugins-example"
build/plugins-example/check_two_dof examples/plugins/two_dof/two_dof.xml
build/plugins-example/check_blade_damage examples/plugins/blade_damage/uh60a_stand.xml
echo "examples: 3 passed, 0 failed"
# the host layer against the installed package: C++ host API, C API from C and Python, the FMU
env -u ROTORSIM_PLUGIN_PATH tests/host/run.sh
