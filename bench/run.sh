#!/usr/bin/env bash
# Benchmarks of named configurations with `rotorsim bench` (real-time factor and
# microseconds per step). Usage: bench/run.sh [DURATION_S]   (after scripts/build.sh)
# Prints one JSON line per configuration; docs/performance.md records the figures.
set -euo pipefail
cd "$(dirname "$0")/.."
T=${1:-5}
B=build/rotorsim
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cp models/*.csv "$W"/ 2>/dev/null || true
# Bo105 hingeless rotor with 1, 5 and 10 elastic (flap + lag) segments per blade
for n in 1 5 10; do
  sed "s/segments=\"10\"/segments=\"$n\"/; s/name=\"bo105_hingeless\"/name=\"bo105_4x${n}_flaplag_aero\"/" \
    models/bo105_hingeless.xml > "$W/bo105_4x$n.xml"
done
# UH-60A structure only (rotor aerodynamics and the rotor wash on the airframe removed)
/usr/bin/python3 - "$W" <<'PY'
import re, sys
s = open("models/uh60a_articulated.xml").read()
s = re.sub(r"<aerodynamics>.*?</aerodynamics>", "", s, flags=re.S)
s = re.sub(r"<rotor_wash.*?</rotor_wash>", "", s, flags=re.S).replace('name="uh60a_articulated"', 'name="uh60a_structure"')
open(sys.argv[1] + "/uh60a_structure.xml", "w").write(s)
PY
# UH-60A with the exact swashplate constraint instead of pitch links
sed 's|<hinge type="flap">|<swashplate mode="constraint"/>\n    <hinge type="flap">|; s/name="uh60a_articulated"/name="uh60a_articulated_constraint"/' \
  models/uh60a_articulated.xml > "$W/uh60a_constraint.xml"
run() { # label model dt [warmup_s]
  local out
  if out=$("$B" bench "$2" --duration "$T" --dt "$3" --warmup "${4:-0.05}" --json 2>&1); then
    echo "{\"config\":\"$1\",${out#\{}"
  else
    echo "{\"config\":\"$1\",\"dt_s\":$3,\"error\":\"$(echo "$out" | tr -d '"' | head -1)\"}"
  fi
}
run fuselage_only models/fuselage_only.xml 0.001
run teeter2_rigid models/teeter2.xml 0.001
run uh60a_4x1_rigid_articulated_aero_pp_10st models/uh60a_articulated.xml 0.001
run uh60a_4x1_rigid_articulated_structure "$W/uh60a_structure.xml" 0.001
run uh60a_4x1_rigid_articulated_constraint_aero "$W/uh60a_constraint.xml" 0.001
for n in 1 5 10; do
  for dt in 0.001 0.000625 0.0005 0.00025; do run "bo105_4x${n}_flaplag_aero" "$W/bo105_4x$n.xml" "$dt"; done
done
# whole aircraft, timed after 30 s of engine start and run-up on the ground (rotor governed)
run uh60a_full_bailey_tail models/uh60a.xml 0.001 30
run uh60a_full_bladed_tail models/uh60a_bladed_tail.xml 0.001 30
run bo105_full_bailey_tail models/bo105.xml 0.001 30
