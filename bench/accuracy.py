#!/usr/bin/python3
"""The accuracy table of a model's own step and integrator (docs/performance.md, "The seed's rates").

    bench/accuracy.py MODEL SCRIPT --speed-kt V [--rotorsim build/rotorsim] [--ref-dt 0.00025]
                      [--case NAME:INTEGRATOR:DT[:DIVISOR] ...] [--slow-systems "engines flight_controls"]
                      [--json OUT]

For the reference (RK4 at --ref-dt) and each case (default: the model's own integrator and step), the
model file is copied beside itself with its <simulation integrator> and <dt> replaced (and, for a case
with a DIVISOR and always for the reference, its <slow_systems> multi-rate element set to that divisor:
the reference runs every system at its step), then
  - `rotorsim trim COPY --speed-kt V --json` gives the trim quantities, compared with the
    reference's: controls and attitudes within 0.05 deg, power within 0.5 %;
  - `rotorsim fly COPY SCRIPT'` (SCRIPT with <run dt> set to the case's step and output at every
    step) gives the response, compared with the reference's (interpolated at the case's times): for
    every rigid-body channel (u v w, p q r, phi theta psi) the largest difference over the run divided
    by the reference's largest excursion from its initial value, within 1 %; the rotor speed's largest
    difference over its rated value is reported. Both as recorded ("raw": it includes the N/rev
    vibration, whose phase drifts with any difference in rotor azimuth) and revolution-averaged (a
    moving mean over one revolution at the initial rotor speed: the flight-mechanics response the
    doublet is flown for); the criterion is the revolution-averaged one, the raw figure is reported.
Prints one JSON object (and writes it to --json): per case the trim differences, the worst
response channel and whether each criterion holds. Exit 0 when every case holds, 1 otherwise.
"""
import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

TRIM_ANGLES = ["collective_deg", "long_cyclic_deg", "lat_cyclic_deg", "tail_collective_deg", "pitch_deg", "roll_deg"]
ANGLE_TOL_DEG = 0.05   # the speed issue's bound on trim controls and attitudes
POWER_TOL = 0.005      # ... on trim power, relative
RESPONSE_TOL = 0.01    # ... on a doublet response, relative to the reference's excursion
# the aircraft's rigid-body response; the governed rotor speed moves by ~0.1 % in these doublets, so it is
# reported as its largest difference over the rated speed instead (relative to its own excursion it is
# dominated by differences of 1e-3 rad/s that do not fall with the step: measured 2-5 % at 0.5-2.4 ms)
RESPONSE_CHANNELS = re.compile(r"^fuselage/(p|q|r)_deg_s$|^fuselage/(phi|theta|psi)_deg$|^fuselage/(u|v|w)_m_s$")
OMEGA = "rotor/main/omega_rad_s"


def model_copy(model, integrator, dt, tag, workdir, divisor=None, slow_systems=None):
    text = open(model).read()
    text, n1 = re.subn(r'(<simulation[^>]*integrator=")[^"]*(")', r"\g<1>%s\g<2>" % integrator, text, count=1)
    text, n2 = re.subn(r'<dt value="[^"]*" unit="s"/>', '<dt value="%.17g" unit="s"/>' % dt, text, count=1)
    if n1 != 1 or n2 != 1:
        sys.exit("accuracy.py: %s: no <simulation integrator=...> or <dt value=... unit=\"s\"/> to replace" % model)
    # multi-rate: the case's divisor (None: the model's own); the reference runs every system at its step
    if divisor is not None:
        text = re.sub(r'<slow_systems[^>]*/>', "", text)
        if divisor > 1:
            text = text.replace("</simulation>", '  <slow_systems divisor="%d" systems="%s"/>\n  </simulation>' % (divisor, slow_systems), 1)
    # beside the model's own tables (file="..." is read relative to the model file), in the work directory
    d = os.path.join(workdir, "model")
    os.makedirs(d, exist_ok=True)
    for f in os.listdir(os.path.dirname(os.path.abspath(model))):
        if f.endswith(".csv") and not os.path.exists(os.path.join(d, f)):
            shutil.copy(os.path.join(os.path.dirname(os.path.abspath(model)), f), d)
    path = os.path.join(d, "%s_%s" % (tag, os.path.basename(model)))
    open(path, "w").write(text)
    return path


def script_copy(script, dt, workdir, tag):
    text = open(script).read()
    text, n = re.subn(r"<run ", '<run dt="%.17g" ' % dt, text, count=1)
    # output at every step (the revolution average needs the N/rev content resolved)
    text, m = re.subn(r'(<output[^>]*rate_hz=")[^"]*(")', r"\g<1>%.17g\g<2>" % (1 / dt), text, count=1)
    if n != 1 or m != 1:
        sys.exit("accuracy.py: %s: no <run> or <output rate_hz> element" % script)
    path = os.path.join(workdir, "%s_%s" % (tag, os.path.basename(script)))
    open(path, "w").write(text)
    return path


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def revolution_mean(t, x, period):
    """Moving mean of x over the preceding `period` seconds (trapezoids; shorter at the start)."""
    c = np.concatenate([[0.0], np.cumsum(0.5 * (x[1:] + x[:-1]) * np.diff(t))])
    lo = np.maximum(t - period, t[0])
    clo = np.interp(lo, t, c)
    width = t - lo
    return np.where(width > 0, (c - clo) / np.where(width > 0, width, 1), x)


def run_case(exe, model, script, speed, integrator, dt, tag, workdir, divisor=None, slow_systems=None):
    copy = model_copy(model, integrator, dt, tag, workdir, divisor, slow_systems)
    try:
        trim = json.loads(subprocess.run([exe, "trim", copy, "--speed-kt", str(speed), "--json"], check=True,
                                         capture_output=True, text=True).stdout)
        out = os.path.join(workdir, tag)
        os.makedirs(out, exist_ok=True)
        open(os.path.join(out, "trim.json"), "w").write(json.dumps(trim, indent=1) + "\n")
        subprocess.run([exe, "fly", copy, script_copy(script, dt, workdir, tag), "--out", out, "--json"], check=True,
                       capture_output=True, text=True)
        return trim, read_csv(os.path.join(out, "run.csv"))
    finally:
        os.remove(copy)



def channel_error(t_ref, ref, t, x, t_end):
    keep = t <= t_end
    r = np.interp(t[keep], t_ref, ref)
    excursion = np.max(np.abs(ref[t_ref <= t_end] - ref[0]))
    return float(np.max(np.abs(x[keep] - r)) / excursion) if excursion > 0 else 0.0


def compare(ref_trim, ref_run, trim, run):
    res = {"trim_deg": {k: trim[k] - ref_trim[k] for k in TRIM_ANGLES if k in ref_trim}}
    res["trim_power_rel"] = trim["power_W"] / ref_trim["power_W"] - 1
    # script time: the CSV's time is the simulation's, which starts where the trim's settling ended
    t_ref = ref_run["simulation/time_s"] - ref_run["simulation/time_s"][0]
    t = run["simulation/time_s"] - run["simulation/time_s"][0]
    t_end = min(t_ref[-1], t[-1])
    period = 2 * np.pi / ref_run["rotor/main/omega_rad_s"][0]
    raw, avg = {}, {}
    for k, ref in ref_run.items():
        if not RESPONSE_CHANNELS.match(k) or k not in run:
            continue
        raw[k] = channel_error(t_ref, ref, t, run[k], t_end)
        avg[k] = channel_error(t_ref, revolution_mean(t_ref, ref, period), t, revolution_mean(t, run[k], period), t_end)
    if OMEGA in ref_run and OMEGA in run:
        keep = t <= t_end
        res["omega_diff_over_rated"] = float(np.max(np.abs(run[OMEGA][keep] - np.interp(t[keep], t_ref, ref_run[OMEGA]))) / ref_run[OMEGA][0])
    worst = max(avg, key=avg.get)
    worst_raw = max(raw, key=raw.get)
    res["response_rel_revolution_mean"] = avg
    res["response_rel_raw"] = raw
    res["worst_response"] = {"channel": worst, "rel": avg[worst]}
    res["worst_response_raw"] = {"channel": worst_raw, "rel": raw[worst_raw]}
    res["trim_ok"] = all(abs(v) <= ANGLE_TOL_DEG for v in res["trim_deg"].values()) and abs(res["trim_power_rel"]) <= POWER_TOL
    res["response_ok"] = avg[worst] <= RESPONSE_TOL
    return res


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("model")
    ap.add_argument("script")
    ap.add_argument("--speed-kt", type=float, required=True)
    ap.add_argument("--rotorsim", default="build/rotorsim")
    ap.add_argument("--ref-dt", type=float, default=0.00025)
    ap.add_argument("--case", action="append", default=[],
                    help="NAME:INTEGRATOR:DT[:DIVISOR] (DIVISOR: <slow_systems divisor>, 1 = every system at DT; "
                         "default the model's own)")
    ap.add_argument("--slow-systems", default="engines flight_controls",
                    help="the systems a case's DIVISOR puts at the slow rate where the model has no <slow_systems>")
    ap.add_argument("--json")
    ap.add_argument("--keep", help="write the runs into this directory and keep them")
    a = ap.parse_args()
    text = open(a.model).read()
    own_int = re.search(r'<simulation[^>]*integrator="([^"]*)"', text).group(1)
    own_dt = float(re.search(r'<dt value="([^"]*)" unit="s"/>', text).group(1))
    cases = [c.split(":") for c in a.case] or [["own", own_int, str(own_dt)]]
    with tempfile.TemporaryDirectory() as tmp:
        work = a.keep or tmp
        os.makedirs(work, exist_ok=True)
        ref_trim, ref_run = run_case(a.rotorsim, a.model, a.script, a.speed_kt, "rk4", a.ref_dt, "ref", work, 1)
        report = {"model": a.model, "script": a.script, "speed_kt": a.speed_kt,
                  "reference": {"integrator": "rk4", "dt_s": a.ref_dt, "trim": {k: ref_trim[k] for k in TRIM_ANGLES + ["power_W"]}},
                  "cases": []}
        for case in cases:
            name, integ, dt = case[:3]
            div = int(case[3]) if len(case) > 3 else None
            trim, run = run_case(a.rotorsim, a.model, a.script, a.speed_kt, integ, float(dt), name, work, div, a.slow_systems)
            c = {"name": name, "integrator": integ, "dt_s": float(dt)}
            if div is not None:
                c["slow_divisor"] = div
            c.update(compare(ref_trim, ref_run, trim, run))
            report["cases"].append(c)
    print(json.dumps(report, indent=1))
    if a.json:
        open(a.json, "w").write(json.dumps(report, indent=1) + "\n")
    return 0 if all(c["trim_ok"] and c["response_ok"] for c in report["cases"]) else 1


if __name__ == "__main__":
    sys.exit(main())
