#!/usr/bin/env bash
# The sanitizer runs of CI (docs/reliability.md):
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer build (build-asan/), whole suite
#   scripts/sanitize.sh tsan   ThreadSanitizer build (build-tsan/), the two-threads test (tests/test_threads.cpp)
# Simbody, LAPACK and the other Debian libraries are not instrumented; what they report is
# suppressed only in scripts/sanitizers/*.supp, each entry with its reason.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
kind=${1:?usage: scripts/sanitize.sh asan|tsan}
jobs=$(nproc)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
case $kind in
  asan)
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
    cmake --build build-asan -j"$jobs"
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:suppressions=$root/scripts/sanitizers/asan.supp"
    export LSAN_OPTIONS="suppressions=$root/scripts/sanitizers/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/scripts/sanitizers/ubsan.supp"
    (cd build-asan && ctest -j"$jobs" --output-on-failure --timeout 1800)
    ;;
  tsan)
    flags="-fsanitize=thread -fno-omit-frame-pointer"
    cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
    cmake --build build-tsan -j"$jobs" --target test_threads
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/scripts/sanitizers/tsan.supp" \
      build-tsan/tests/test_threads
    ;;
  *) echo "usage: scripts/sanitize.sh asan|tsan" >&2; exit 2 ;;
esac
echo "sanitize $kind: passed"
