#!/usr/bin/python3
"""Sweeps of the error contract beyond scripts/mutfuzz.py's (docs/reliability.md, "Sweeps"):

  values  every value= of every model file (models/, examples/, tests/ but tests/malformed/) set to
          the spellings mutfuzz.py's sweep does not use: 1e-300, -0, 1e-320, 1e309, 0x10, "  5",
          "5 ", "5abc", 4294967296, -1e300, and every other numeric attribute (count, blades, seed,
          columns, version ...) to -1, 0, 1e300, 4294967298, 0x10, " 5", "5abc", "";
  units   every unit= (and x_unit, y_unit, alpha_unit) set to deg^-1000, m/s/s/s/s, "",
          km^400/km^400, 1/0, m^+2;
  cli     every numeric option of run, rotor, trim, linearize, liftoff, bench, freqresp (and a
          fly script's <run duration/dt>) set to nan, inf, -inf, 1e308, 1e309, -1, 0, 1e-300, abc.

Each case runs the CLI (`run` for 0.01 s for the model sweeps) and is judged by mutfuzz.py's
check(): exit 0/1/2/3 (7 for a fly criterion), exit 1 with FILE:LINE, one printable bounded line,
no library text, no nan/inf after exit 0, no signal, no timeout.

  /usr/bin/python3 scripts/sweepfuzz.py build/rotorsim [values] [units] [cli] [--sample K] [--seed S]

--sample K runs K randomly chosen variants per attribute (0: all). Standard library only.
"""
import argparse
import glob
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutfuzz  # noqa: E402

ROOT = mutfuzz.ROOT
VALUES = ["1e-300", "-0", "1e-320", "1e309", "0x10", "  5", "5 ", "5abc", "4294967296", "-1e300"]
ATTRS = ["-1", "0", "1e300", "4294967298", "0x10", " 5", "5abc", ""]
UNITS = ["deg^-1000", "m/s/s/s/s", "", "km^400/km^400", "1/0", "m^+2"]
CLI_VALUES = ["nan", "inf", "-inf", "1e308", "1e309", "-1", "0", "1e-300", "abc"]
NUMERIC_ATTR = re.compile(r'\s(count|blades|seed|x_column|y_column|column|columns|version|segments|harmonics|order|n|points|elements|stations)="([^"]*)"')


def model_files():
    out = sorted(glob.glob(os.path.join(ROOT, "models", "*.xml")))
    for pat in ("examples/**/*.xml", "tests/*.xml"):
        for f in sorted(glob.glob(os.path.join(ROOT, pat), recursive=True)):
            if "/malformed/" not in f and "<rotorsim" in open(f, encoding="latin-1").read(4000):
                out.append(f)
    return out


def pick(options, k):
    return options if k <= 0 else random.sample(options, min(k, len(options)))


def value_cases(text, k):
    for m in re.finditer(r'value="([^"]*)"', text):
        n = len(m.group(1).replace(",", " ").split()) or 1
        for v in pick(VALUES, k):
            yield text[:m.start(1)] + " ".join([v] * n) + text[m.end(1):], "line %d value=%r" % (text.count("\n", 0, m.start()) + 1, v)
    for m in NUMERIC_ATTR.finditer(text):
        for v in pick(ATTRS, k):
            yield text[:m.start(2)] + v + text[m.end(2):], "line %d %s=%r" % (text.count("\n", 0, m.start()) + 1, m.group(1), v)


def unit_cases(text, k):
    for m in re.finditer(r'\s(unit|x_unit|y_unit|alpha_unit)="([^"]*)"', text):
        for u in pick(UNITS, k):
            yield text[:m.start(2)] + u + text[m.end(2):], "line %d %s=%r" % (text.count("\n", 0, m.start()) + 1, m.group(1), u)


def run(args, timeout, cwd):
    try:
        p = subprocess.run(args, capture_output=True, timeout=timeout, cwd=cwd)
    except subprocess.TimeoutExpired:
        return None, "", ""
    return p.returncode, p.stdout.decode("latin-1"), p.stderr.decode("latin-1")


def judge(kind, note, cmd, rc, out, err, csv, stats, breaks):
    if cmd in ("fly", "liftoff") and rc in (4, 7):
        # no trim at the script's condition (fly), a criterion or a hover limit failed: documented
        errs = [l for l in err.split("\n") if l and not l.startswith("rotorsim: warning:")]
        why = "" if len(errs) <= 1 and not mutfuzz.SIMBODY_TEXT.search(err) else "exit %d with stderr not one line" % rc
    else:
        why = mutfuzz.check(cmd if cmd in ("run", "rotor") else "other", rc, out, err, csv)
    key = why or ("exit %s" % rc)
    stats[key] = stats.get(key, 0) + 1
    if why:
        breaks.append((kind, note, why, err.strip()[:300]))
        print("BREAK [%s] %s: %s | %s" % breaks[-1], flush=True)


def sweep_models(exe, kinds, k, timeout, stats, breaks):
    n = 0
    for src in model_files():
        d = tempfile.mkdtemp(prefix="sweepfuzz_")
        try:
            for f in os.listdir(os.path.dirname(src)):
                p = os.path.join(os.path.dirname(src), f)
                if os.path.isfile(p) and (f.endswith(".csv") or f.endswith(".xml")):
                    shutil.copy(p, d)
            text = open(src, encoding="latin-1").read()
            rel = os.path.relpath(src, ROOT)
            gens = [g for name, g in (("values", value_cases), ("units", unit_cases)) if name in kinds]
            for gen in gens:
                for t, note in gen(text, k):
                    path = os.path.join(d, "mut_" + os.path.basename(src))
                    open(path, "w", encoding="latin-1").write(t)
                    csv = os.path.join(d, "out.csv")
                    if os.path.exists(csv):
                        os.remove(csv)
                    rc, out, err = run([exe, "run", path, "--duration", "0.01", "--out", csv], timeout, d)
                    judge("model", rel + " " + note, "run", rc, out, err, csv, stats, breaks)
                    n += 1
        finally:
            shutil.rmtree(d, ignore_errors=True)
    return n


def cli_cases(d):
    m = lambda f: os.path.join(ROOT, "models", f)
    fr = os.path.join(d, "sweep.csv")
    with open(fr, "w") as f:
        f.write("simulation/time_s,u,y\n")
        for i in range(400):
            f.write("%g,%g,%g\n" % (i * 0.01, (i * 7919 % 97) / 97.0, ((i - 1) * 7919 % 97) / 97.0))
    base = {
        "run": ([m("bo105.xml"), "--duration", "0.01", "--out", os.path.join(d, "o.csv")], ["--dt", "--output-interval", "--duration", "--frame-rate", "--flightgear-rate"]),
        "rotor": ([m("caradonna_tung.xml"), "--collective-deg", "8", "--json"], ["--collective-deg", "--cyclic-s-deg", "--cyclic-c-deg", "--rpm", "--speed-ms", "--shaft-angle-deg", "--dt", "--height-m"]),
        "trim": ([m("bo105.xml"), "--json"], ["--speed-kt", "--climb-fpm", "--gamma-deg", "--turn-rate-dps", "--sideslip-deg", "--altitude-m", "--isa-dev-c"]),
        "linearize": ([m("bo105.xml"), "--json"], ["--speed-kt", "--climb-fpm", "--turn-rate-dps", "--sideslip-deg", "--altitude-m", "--isa-dev-c"]),
        "liftoff": ([m("bo105.xml"), "--out", os.path.join(d, "l.csv"), "--json"], ["--dt", "--output-interval"]),
        "bench": ([m("fuselage_only.xml"), "--duration", "0.05", "--json"], ["--duration", "--dt", "--warmup"]),
        "freqresp": ([fr, "--input", "u", "--output", "y", "--out", os.path.join(d, "fr")], ["--window-s", "--overlap", "--from", "--to", "--f-min", "--f-max", "--model-scale", "--coherence-min"]),
    }
    for cmd, (args, opts) in base.items():
        for o in opts:
            for v in CLI_VALUES:
                extra = ["--model", os.path.join(ROOT, "scripts/manoeuvres/two_dof_roll_rate_tf.json")] if o == "--model-scale" else []
                a = list(args)
                if o in a:  # the swept option replaces the base value
                    del a[a.index(o):a.index(o) + 2]
                yield cmd, a + extra + [o, v], "%s %s %s" % (cmd, o, v)
    script = open(os.path.join(ROOT, "scripts/manoeuvres/bo105_hover_step.xml")).read()
    for attr in ("duration", "dt"):
        for v in CLI_VALUES:
            t = re.sub(r'<run duration="[^"]*"/>', '<run duration="%s"/>' % v if attr == "duration" else '<run duration="8" dt="%s"/>' % v, script)
            p = os.path.join(d, "script_%s_%s.xml" % (attr, re.sub(r"\W", "_", v)))
            open(p, "w").write(t)
            yield "fly", [m("bo105.xml"), p, "--out", os.path.join(d, "fly"), "--json"], "fly <run %s=%r>" % (attr, v)


def sweep_cli(exe, timeout, stats, breaks):
    d = tempfile.mkdtemp(prefix="sweepfuzz_cli_")
    n = 0
    try:
        for cmd, args, note in cli_cases(d):
            rc, out, err = run([exe, cmd] + args, timeout, d)
            csv = os.path.join(d, "o.csv")
            judge("cli", note, cmd, rc, out, err, csv if cmd == "run" else "", stats, breaks)
            n += 1
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return n


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("exe")
    ap.add_argument("kinds", nargs="*", default=["values", "units", "cli"])
    ap.add_argument("--sample", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=120)
    a = ap.parse_args()
    random.seed(a.seed)
    exe = os.path.abspath(a.exe)
    stats, breaks = {}, []
    n = 0
    if "values" in a.kinds or "units" in a.kinds:
        n += sweep_models(exe, a.kinds, a.sample, a.timeout, stats, breaks)
    if "cli" in a.kinds:
        n += sweep_cli(exe, a.timeout, stats, breaks)
    print("sweepfuzz: %d cases (%s, sample %d, seed %d)" % (n, ",".join(a.kinds), a.sample, a.seed))
    for k in sorted(stats):
        print("  %-40s %d" % (k, stats[k]))
    print("sweepfuzz: %d contract breaks" % len(breaks))
    return 1 if breaks else 0


if __name__ == "__main__":
    sys.exit(main())
