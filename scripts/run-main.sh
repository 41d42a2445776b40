#!/usr/bin/env bash
# The main job: set up, build, fly the default model, write out/ (CSV + plot).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh
mkdir -p out
# lift-off scenario: engine start, rotor run-up on the ground, lift-off, climb, held hover
./build/rotorsim liftoff models/uh60a.xml --out out/uh60a_liftoff.csv --json > out/uh60a_liftoff.json
/usr/bin/python3 scripts/plot.py out/uh60a_liftoff.csv out/uh60a_liftoff.png \
  main_omega_rad_s main_drive_torque_N_m main_e1_turbine_torque_N_m height_m phi_deg theta_deg psi_deg fcs_theta0_deg
./build/rotorsim rotor models/uh60a_articulated.xml --collective-deg 16 --json > out/uh60a_rotor_stand_hover.json
./build/rotorsim rotor models/uh60a_articulated.xml --collective-deg 16 --speed-ms 40 --shaft-angle-deg -4 --json \
  > out/uh60a_rotor_stand_40ms.json
echo "outputs: out/uh60a_liftoff.csv out/uh60a_liftoff.png out/uh60a_liftoff.json out/uh60a_rotor_stand_*.json"
