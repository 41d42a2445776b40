#!/usr/bin/env bash
# libFuzzer runs of the model reader, the CSV table reader and the unit parser (docs/reliability.md).
#   scripts/fuzz.sh [SECONDS] [TARGET...]   (default 60 s each; targets fuzz_model fuzz_table fuzz_units)
# Builds build-fuzz/ with clang-14 (AddressSanitizer + UndefinedBehaviorSanitizer + the fuzzer's
# coverage; plugin loading compiled out), replays the regression corpus fuzz/regressions/TARGET/
# (every input that once broke the contract), then fuzzes each target for SECONDS with one job,
# seeded from models/ and tests/malformed/ (model), the shipped CSV tables (table) and the units
# the shipped models use (units). The corpus grows in build-fuzz/corpus/TARGET; a crash leaves
# build-fuzz/crash-* and fails the script. Extra libFuzzer flags: FUZZ_FLAGS="-runs=1000000".
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
secs=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_model fuzz_table fuzz_units)
san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$san" -DCMAKE_SHARED_LINKER_FLAGS="$san" -DROTORSIM_BUILD_TESTS=OFF -DROTORSIM_FUZZ=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
seed_dir() { # the seed corpus of a target, built from the repository's files
  local t=$1 d=$root/build-fuzz/seeds/$1
  rm -rf "$d" && mkdir -p "$d"
  case $t in
    fuzz_model) cp "$root"/models/*.xml "$root"/tests/malformed/*.xml "$root"/tests/*.xml "$d"/ ;;
    fuzz_table) cp "$root"/models/*.csv "$d"/ ;;
    fuzz_units) grep -rhoE 'unit="[^"]*"' "$root"/models | sort -u | sed -E 's/unit="(.*)"/\1/' |
                  while read -r u; do printf '%s' "$u" > "$d/$(printf '%s' "$u" | md5sum | cut -c1-12)"; done ;;
  esac
  echo "$d"
}
for t in "${targets[@]}"; do
  exe=$root/build-fuzz/fuzz/$t
  reg=$root/fuzz/regressions/$t
  corpus=$root/build-fuzz/corpus/$t
  mkdir -p "$corpus"
  seeds=$(seed_dir "$t")
  # the model reader resolves tables relative to the current directory: run it in models/
  cd "$root/models"
  log=$root/build-fuzz/$t.log
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
    echo "== $t: regression corpus ($(ls "$reg" | wc -l) inputs)"
    "$exe" -runs=0 -artifact_prefix="$root/build-fuzz/" "$reg"/* >"$log" 2>&1 || { tail -30 "$log"; exit 1; }
  fi
  echo "== $t: ${secs} s"
  rc=0
  "$exe" -max_total_time="$secs" -max_len=65536 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$root/build-fuzz/" ${FUZZ_FLAGS:-} "$corpus" "$seeds" >"$log" 2>&1 || rc=$?
  grep -E "^#[0-9]+ *DONE|stat::number_of_executed_units|ERROR|contract break|SUMMARY" "$log" | tail -4 || true
  ((rc == 0)) || { tail -40 "$log"; exit 1; }
  cd "$root"
done
if ls build-fuzz/crash-* build-fuzz/leak-* build-fuzz/timeout-* >/dev/null 2>&1; then
  echo "fuzz: findings in build-fuzz/ (crash-*, leak-*, timeout-*)"; exit 1
fi
echo "fuzz: ${#targets[@]} targets, no finding"
