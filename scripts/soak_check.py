#!/usr/bin/python3
"""The soak's checks (scripts/soak.sh, docs/reliability.md "Soak") on OUTDIR/NAME/run.csv,
OUTDIR/NAME.rss.csv and OUTDIR/NAME.rc for each NAME:

  - `rotorsim fly` exited 0 (its criteria: the height and the rotor speed held);
  - no NaN or inf in any column of any row;
  - the mass constant (simulation/mass_kg: the model burns no fuel mass; engine[k]/wf is a
    normalised fuel flow, integrated and reported);
  - the work-energy identity dKE/dt = the power of all applied forces (simulation/force_power_W,
    gravity included) over 60 s windows: the trapezoid integral of the power against the change of
    simulation/kinetic_energy_J, relative to the window's engine shaft work (engine[k]/shaft_power_W);
    the bound, 1e-3, is the trapezoid rule's error on 50 Hz samples of a power that oscillates at the
    blade passage frequency (17 Hz), measured on the first minutes as well below it;
  - resident memory: growth from the sample at a tenth of the run to the last, in kB; the bound,
    1024 kB, is what a per-step leak of 3 bytes would exceed over the hour's 3.6e6 steps.

  /usr/bin/python3 scripts/soak_check.py OUTDIR NAME [NAME ...]
Exit 0 when every check passes, 1 otherwise. Standard library only.
"""
import csv
import math
import os
import sys

ENERGY_TOL = 1e-3
RSS_TOL_KB = 1024
WINDOW_S = 60.0


def read_run(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        head = next(r)
        cols = {h: [] for h in head}
        bad = 0
        for row in r:
            for h, v in zip(head, row):
                x = float(v)
                if not math.isfinite(x):
                    bad += 1
                cols[h].append(x)
    return cols, bad


def energy_windows(c):
    t, ke, p = c["simulation/time_s"], c["simulation/kinetic_energy_J"], c["simulation/force_power_W"]
    eng = [k for k in c if k.startswith("engine[") and k.endswith("/shaft_power_W")]
    worst, windows, i0 = 0.0, 0, 0
    for i in range(1, len(t)):
        if t[i] - t[i0] < WINDOW_S - 1e-9 and i + 1 < len(t):
            continue
        work = sum(0.5 * (t[k + 1] - t[k]) * (p[k] + p[k + 1]) for k in range(i0, i))
        shaft = sum(0.5 * (t[k + 1] - t[k]) * sum(abs(c[e][k]) + abs(c[e][k + 1]) for e in eng) for k in range(i0, i))
        worst = max(worst, abs(work - (ke[i] - ke[i0])) / max(shaft, 1.0))
        windows += 1
        i0 = i
    return worst, windows


def rss_growth(path):
    with open(path) as f:
        rows = [tuple(map(int, l.split(","))) for l in list(f)[1:] if l.strip()]
    if len(rows) < 2:
        return None, rows
    ref = rows[len(rows) // 10]
    return rows[-1][1] - ref[1], rows


def check(out, name):
    ok = True
    rc = open(os.path.join(out, name + ".rc")).read().strip()
    c, bad = read_run(os.path.join(out, name, "run.csv"))
    t = c["simulation/time_s"]
    mass = c["simulation/mass_kg"]
    dm = max(mass) - min(mass)
    wf = {k: sum(0.5 * (t[i + 1] - t[i]) * (c[k][i] + c[k][i + 1]) for i in range(len(t) - 1)) for k in c if k.endswith("/wf")}
    worst, windows = energy_windows(c)
    growth, rows = rss_growth(os.path.join(out, name + ".rss.csv"))
    print("%s: exit %s; %d rows x %d columns, %.1f s simulated; non-finite cells %d" % (name, rc, len(t), len(c), t[-1] - t[0], bad))
    print("%s: mass %.3f kg, change %.3g kg; integrated normalised fuel flow %s" %
          (name, mass[0], dm, ", ".join("%s %.1f s" % (k, v) for k, v in sorted(wf.items()))))
    print("%s: work-energy over %d windows of %.0f s: worst |work - dKE| / shaft work %.2e (bound %.0e)" % (name, windows, WINDOW_S, worst, ENERGY_TOL))
    if growth is not None:
        print("%s: VmRSS %d samples, %d kB at %d s (a tenth), %d kB at the end (%d s): growth %+d kB (bound %d), max %d kB" %
              (name, len(rows), rows[len(rows) // 10][1], rows[len(rows) // 10][0], rows[-1][1], rows[-1][0], growth, RSS_TOL_KB, max(r[1] for r in rows)))
    for cond, what in ((rc == "0", "fly exit"), (bad == 0, "non-finite cells"), (dm == 0, "mass"),
                       (worst < ENERGY_TOL, "work-energy"), (growth is not None and growth < RSS_TOL_KB, "memory growth")):
        if not cond:
            print("%s: FAIL %s" % (name, what))
            ok = False
    return ok


def main():
    out, names = sys.argv[1], sys.argv[2:]
    results = [check(out, n) for n in names]
    print("soak: %s" % ("PASS" if all(results) else "FAIL"))
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
