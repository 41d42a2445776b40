#!/usr/bin/env bash
# The main job: set up, build, fly the default model, write out/ (CSV + plot).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh
mkdir -p out
./build/rotorsim run models/uh60a_articulated.xml --out out/uh60a_articulated.csv
/usr/bin/python3 scripts/plot.py out/uh60a_articulated.csv out/uh60a_articulated.png \
  main_omega_rad_s main_b1_pitch_deg main_b1_flap_deg main_b1_lag_deg z_m theta_deg
echo "outputs: out/uh60a_articulated.csv out/uh60a_articulated.png"
