#!/usr/bin/env bash
# Scaling of the per-step cost and of the stable step with the rotor's size (issue 13, point 4).
# Usage: bench/scaling.sh [GRID] [OUTDIR] [JOBS]   (after the rotorsim_cli build; docs/performance.md)
#   GRID  full  : 2,3,4,5,6,8 blades x 1,2,5,10,15,20 segments (36 rotors)
#         (the default; 12.6 min wall with JOBS=2 on the loaded 2-core machine, 2026-12-21)
#         cross : 4 blades x all segments, all blade counts x 10 segments, 2 and 8 blades x 1 and 20
#                 segments (15 rotors, 5 min wall)
#   OUTDIR default build/scaling;  JOBS configurations at a time (default 1; at most the cores)
# For every rotor variant of models/bo105_hingeless.xml (blade count and segments changed, the blade's
# distributed data unchanged) and the rotorless baseline (the same file without <rotor>):
#   1. the largest stable step of a ladder, searched downwards: `rotorsim run` for 2 s must exit 0 (no
#      divergence: exit 3 otherwise, the same stepping as `bench`) and every blade angle in its CSV must
#      stay bounded (bench/scaling.py bounded);
#   2. callgrind instructions per step of `bench` at that step for ~200 steps (deterministic);
#   3. wall us/step, median of 5 runs of the same ~200 steps;
# then bench/scaling.py fit: results.csv, table.md, fits.json, docs/scaling.png.
set -euo pipefail
cd "$(dirname "$0")/.."
GRID=${1:-full}
OUT=${2:-build/scaling}
JOBS=${3:-1}
B=build/rotorsim
PY=/usr/bin/python3
NICE="nice -n 19"
mkdir -p "$OUT/models" "$OUT/log"
OUT=$(cd "$OUT" && pwd)
cp models/*.csv "$OUT/models/"
# the ladder of the issue [s], largest first; below it an extension for the stiffest rotors
LADDER="0.002380952380952381 0.001 0.0008 0.000625 0.0005 0.0004 0.0003125 0.00025 0.0002 0.00015625 0.000125 0.0001"
EXTRA="0.00008 0.0000625 0.00005 0.00004 0.00003125 0.000025 0.00002"
STEPS=200
{ date -u +"start %Y-%m-%dT%H:%M:%SZ"; uptime; git rev-parse HEAD; } > "$OUT/machine.txt"
$PY bench/scaling.py gen "$OUT/models" "$GRID" > "$OUT/configs.txt"
channels='rotor/main/blade*'

stable() { # model label -> echoes the stable dt or "none"
  local m=$1 l=$2 dt rc
  for dt in $LADDER $EXTRA; do
    rc=0
    $NICE "$B" run "$m" --duration 2 --dt "$dt" --output-interval 0.002 --channels "$channels" \
      --out "$OUT/log/$l.csv" > "$OUT/log/$l.$dt.run.txt" 2>&1 || rc=$?
    if [ "$rc" -ne 0 ]; then echo "$l dt $dt: exit $rc $(tail -1 "$OUT/log/$l.$dt.run.txt")" >&2; continue; fi
    if ! $PY bench/scaling.py bounded "$OUT/log/$l.csv" > "$OUT/log/$l.$dt.bounded.txt"; then
      echo "$l dt $dt: $(cat "$OUT/log/$l.$dt.bounded.txt")" >&2; continue
    fi
    echo "$l dt $dt: stable ($(cat "$OUT/log/$l.$dt.bounded.txt"))" >&2
    echo "$dt"; return
  done
  echo none
}

one() { # label blades segments model -> one CSV row in $OUT/log/LABEL.row
  local label=$1 nb=$2 ns=$3 model=$4 dt dtc D ir runs bodies mob steps stats ips
  if [ "$nb" = 0 ]; then dt=0.0025; else dt=$(stable "$model" "$label" 2>> "$OUT/log/search.txt"); fi  # baseline: any step
  dtc=$dt; [ "$dt" = none ] && dtc=0.0001                                      # cost still measured
  D=$($PY -c "print(repr($STEPS * $dtc))")
  # (a) instructions of runTimed only
  $NICE valgrind --tool=callgrind --callgrind-out-file="$OUT/log/$label.callgrind" --collect-atstart=no \
    --toggle-collect='rotorsim::Simulation::runTimed*' "$B" bench "$model" --duration "$D" --dt "$dtc" --warmup 0 --json \
    > "$OUT/log/$label.cg.json" 2> "$OUT/log/$label.cg.err"
  ir=$(grep -m1 '^summary:' "$OUT/log/$label.callgrind" | awk '{print $2}')
  # (b) wall time, 5 runs
  runs=()
  for i in 1 2 3 4 5; do
    runs+=("$($NICE "$B" bench "$model" --duration "$D" --dt "$dtc" --warmup 0 --json | $PY -c 'import json,sys; print("%.2f" % json.load(sys.stdin)["us_per_step"])')")
  done
  read -r bodies mob steps < <($PY -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["bodies"], j["mobilities"], j["steps"])' "$OUT/log/$label.cg.json")
  stats=$(printf '%s\n' "${runs[@]}" | $PY -c 'import sys,statistics as s; v=[float(x) for x in sys.stdin]; print("%.2f,%.2f,%.2f,%s" % (s.median(v), min(v), max(v), " ".join("%.2f" % x for x in v)))')
  ips=$($PY -c "print('%.1f' % ($ir / $steps))")
  echo "$label,$nb,$ns,$bodies,$mob,$dt,$steps,$ips,$stats" > "$OUT/log/$label.row"
  echo "$label,$nb,$ns,$bodies,$mob,$dt,$steps,$ips,$stats $(date -u +%H:%M:%S)"
}
: > "$OUT/log/search.txt"
# largest first, so that JOBS workers finish together
sort -k3,3nr -k2,2nr "$OUT/configs.txt" | {
  while read -r label nb ns model; do
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do sleep 1; done
    one "$label" "$nb" "$ns" "$model" &
  done
  wait
}
echo "label,blades,segments,bodies,mobilities,stable_dt_s,steps,instr_per_step,wall_us_median,wall_us_min,wall_us_max,wall_us_runs" > "$OUT/results.csv"
while read -r label _; do cat "$OUT/log/$label.row" >> "$OUT/results.csv"; done < "$OUT/configs.txt"
{ date -u +"end %Y-%m-%dT%H:%M:%SZ"; uptime; } >> "$OUT/machine.txt"
$PY bench/scaling.py modes 1 2 5 10 15 20 > "$OUT/modes.txt"
SCALING_DATE=$(date -u +%Y-%m-%d) $PY bench/scaling.py fit "$OUT" | tee "$OUT/fit.txt"
