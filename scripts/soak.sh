#!/bin/bash
# Soak: one hour of simulated flight of the UH-60A, twice at once (docs/reliability.md, "Soak"):
#   hover  the hover after the lift-off scenario (scripts/soak/uh60a_hover_hour.xml) in Dryden
#          turbulence (1.5 m/s rms on u, v, w; scale lengths 200 200 50 m; seed 1), added to a copy
#          of models/uh60a.xml;
#   80kt   level flight from the 80 kt trim (scripts/soak/uh60a_80kt_hour.xml), still air (a trim
#          needs it).
# While each `rotorsim fly` runs, its resident memory (VmRSS of /proc/PID/status) is sampled every
# SAMPLE seconds; scripts/soak_check.py then checks the CSV (no NaN/inf in any column, the mass
# constant, the work-energy balance over 60 s windows) and the memory growth, and prints the result.
#
#   scripts/soak.sh [ROTORSIM] [OUTDIR] [DURATION_S] [SAMPLE_S]
#   defaults: build/rotorsim out/soak 3600 5.  Run it under `nice -n 19` on a shared machine.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
EXE=$(readlink -f "${1:-$ROOT/build/rotorsim}")
OUT=${2:-$ROOT/out/soak}
DURATION=${3:-3600}
SAMPLE=${4:-5}
mkdir -p "$OUT/model"
OUT=$(readlink -f "$OUT")
cp "$ROOT"/models/*.csv "$OUT/model/"
# the UH-60A with turbulence: an <atmosphere> after </simulation>
sed 's#</simulation>#</simulation>\n  <atmosphere><turbulence model="dryden" seed="1"><sigma value="1.5 1.5 1.5" unit="m/s"/><length value="200 200 50" unit="m"/></turbulence></atmosphere>#' \
    "$ROOT/models/uh60a.xml" > "$OUT/model/uh60a_turbulence.xml"
cp "$ROOT/models/uh60a.xml" "$OUT/model/uh60a.xml"

fly() { # NAME MODEL SCRIPT
    local name=$1 model=$2 script=$3
    sed "s/DURATION/$DURATION/" "$ROOT/scripts/soak/$script" > "$OUT/$name.xml"
    rm -rf "${OUT:?}/$name"
    "$EXE" fly "$model" "$OUT/$name.xml" --out "$OUT/$name" --json > "$OUT/$name.json" 2> "$OUT/$name.err" &
    local pid=$! t0=$SECONDS
    echo "wall_s,vmrss_kB" > "$OUT/$name.rss.csv"
    while kill -0 "$pid" 2> /dev/null; do
        local rss
        rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2> /dev/null || true)
        [ -n "$rss" ] && echo "$((SECONDS - t0)),$rss" >> "$OUT/$name.rss.csv"
        sleep "$SAMPLE"
    done
    local rc=0
    wait "$pid" || rc=$?
    echo "$rc" > "$OUT/$name.rc"
    echo "soak: $name: rotorsim fly exit $rc after $((SECONDS - t0)) s"
}

fly hover "$OUT/model/uh60a_turbulence.xml" uh60a_hover_hour.xml &
fly 80kt "$OUT/model/uh60a.xml" uh60a_80kt_hour.xml &
wait
/usr/bin/python3 "$ROOT/scripts/soak_check.py" "$OUT" hover 80kt
