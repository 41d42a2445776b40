#!/usr/bin/env bash
# The main job: set up, build, fly the default model, write out/ (CSV + plot).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh
mkdir -p out
./build/rotorsim run models/uh60a_articulated.xml --out out/uh60a_articulated.csv
/usr/bin/python3 scripts/plot.py out/uh60a_articulated.csv out/uh60a_articulated.png \
  main_omega_rad_s main_thrust_N main_lambda0_1 main_b1_flap_deg main_b1_lag_deg z_m psi_deg
./build/rotorsim rotor models/uh60a_articulated.xml --collective-deg 16 --json > out/uh60a_rotor_stand_hover.json
./build/rotorsim rotor models/uh60a_articulated.xml --collective-deg 16 --speed-ms 40 --shaft-angle-deg -4 --json \
  > out/uh60a_rotor_stand_40ms.json
echo "outputs: out/uh60a_articulated.csv out/uh60a_articulated.png out/uh60a_rotor_stand_*.json"
