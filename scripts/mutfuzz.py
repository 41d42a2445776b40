#!/usr/bin/python3
"""Mutation fuzz of the shipped models against the error contract (docs/reliability.md).

Each case mutates one shipped model (an element, an attribute, a number, a unit, a reference, a CSV
table it reads, or raw bytes) and runs the CLI on it. The contract checked:
  - the process ends within the timeout, by exit (no signal);
  - the exit code is 0, 1 (model error), 2 (command line / request) or 3 (divergence);
  - exit 1: stderr is exactly one line `rotorsim: error: FILE:LINE: ...` (printable, bounded);
  - exit 2 or 3: stderr is exactly one printable bounded line;
  - no Simbody/SimTK exception text on stderr;
  - exit 0 of `run`: stdout and the CSV hold no nan/inf.
Besides the random mutations, a sweep sets every `value=` of every model to -1, 0, 1e300, NaN (a
NaN-scaled unit, since the text 'nan' is rejected by the number parser) and 5e-324.

  /usr/bin/python3 scripts/mutfuzz.py build/rotorsim [--runs N] [--seed S] [--sweep] [--timeout S]

Standard library only. Prints a count per outcome and every contract break (with the case's files
kept under --keep DIR).
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MAX_LINE = 2000          # the longest error line the contract allows (characters)
SIMBODY_TEXT = re.compile(r"SimTK|Simbody|simbody|Exception thrown|LAPACK|_M_range_check|basic_string|std::")
NUMBERS = ["-1", "0", "1e300", "-1e300", "5e-324", "1e308", "-0", "1e-300", "4294967298", "2147483648",
           "-2147483649", "nan", "inf", "-inf", "0x10", "1e", "", " ", "1 2", "1,2,3,4", "3.5"]
UNITS = ["s*km^400/km^400", "kg^4294967297", "m^-2147483648", "km^400", "deg\nrad", "\x01", "m/", "/m", "**",
         "m^", "m^1.5", "rpm*rpm", "ft", "deg", "1", "-", "kg*m^2", "N*m", "K", "nosuch", "m" * 400, "h", "ms"]
STRINGS = ["", " ", "nosuch", "\x7f\x01", "a" * 100000, "ground", "main", "1", "-1", "4294967298", "true",
           "&amp;", "x\ny", "..", "/dev/zero", "fixed", "free", "pin", "slider", "ccw", "cw", "deg", "rad"]


def models():
    return sorted(f for f in os.listdir(os.path.join(ROOT, "models")) if f.endswith(".xml"))


def scaled(v):
    try:
        x = float(v)
    except ValueError:
        return "1e300"
    return repr(x * random.choice([-1, 1e-9, 1e9, 1e300, 1e-300, 0, 2, 0.5, 1e6]))


# --- mutators: each takes the model text (and the case's directory) and returns (new text, note)
ATTR_RE = re.compile(r'(\s)([A-Za-z_]+)="([^"]*)"')
ELEM_RE = re.compile(r"<([A-Za-z_]+)[^<>]*?/>|<([A-Za-z_]+)[^<>]*>")


def pick(rx, text):
    ms = list(rx.finditer(text))
    return random.choice(ms) if ms else None


def mut_number(text, _d):
    m = pick(re.compile(r'value="([^"]*)"'), text)
    if not m:
        return text, "no value"
    parts = m.group(1).replace(",", " ").split()
    if parts and random.random() < 0.5:
        i = random.randrange(len(parts))
        parts[i] = random.choice(NUMBERS + [scaled(parts[i])])
        new = " ".join(parts)
    else:
        new = random.choice(NUMBERS)
    return text[:m.start(1)] + new + text[m.end(1):], "value %r -> %r" % (m.group(1), new)


def mut_unit(text, _d):
    m = pick(re.compile(r'(unit|x_unit|y_unit|alpha_unit)="([^"]*)"'), text)
    if not m:
        return text, "no unit"
    new = random.choice(UNITS + [m.group(2) + "^" + str(random.choice([400, -400, 4294967297, 2, 0]))])
    return text[:m.start(2)] + new + text[m.end(2):], "unit %r -> %r" % (m.group(2), new)


def mut_attr(text, _d):
    m = pick(ATTR_RE, text)
    if not m:
        return text, "no attr"
    r = random.random()
    if r < 0.3:
        return text[:m.start()] + text[m.end():], "delete attribute %s" % m.group(2)
    new = random.choice(STRINGS + NUMBERS)
    if r < 0.4:
        new = m.group(3) * random.choice([2, 1000])
    return text[:m.start(3)] + new + text[m.end(3):], "attribute %s=%r -> %r" % (m.group(2), m.group(3), new[:40])


def mut_reference(text, _d):
    m = pick(re.compile(r'\s(parent|rotor|driver|part|name|drive|engine|of|source|airfoil|surface)="([^"]*)"'), text)
    if not m:
        return text, "no reference"
    names = re.findall(r'name="([^"]*)"', text)
    new = random.choice(["", "nosuch", "ground", " "] + names)
    return text[:m.start(2)] + new + text[m.end(2):], "reference %s=%r -> %r" % (m.group(1), m.group(2), new)


def mut_element(text, _d):
    ms = [m for m in re.finditer(r"<([A-Za-z_]+)\b[^<>]*/>", text)]
    if not ms:
        return text, "no element"
    m = random.choice(ms)
    r = random.random()
    if r < 0.4:
        return text[:m.start()] + text[m.end():], "delete <%s>" % m.group(1)
    if r < 0.8:
        return text[:m.end()] + m.group(0) + text[m.end():], "duplicate <%s>" % m.group(1)
    other = random.choice(ms).group(1)
    new = "<" + other + m.group(0)[1 + len(m.group(1)):]
    return text[:m.start()] + new + text[m.end():], "rename <%s> to <%s>" % (m.group(1), other)


def mut_block(text, _d):
    """Duplicate or delete a whole named element (duplicate names, missing parts)."""
    m = pick(re.compile(r"<(part|engine|aero_body|rotor|bailey_rotor|contact|surface)\b[^>]*?>.*?</\1>", re.S), text)
    if not m:
        return text, "no block"
    if random.random() < 0.5:
        return text[:m.end()] + "\n" + m.group(0) + text[m.end():], "duplicate block <%s>" % m.group(1)
    return text[:m.start()] + text[m.end():], "delete block <%s>" % m.group(1)


def mut_table(text, d):
    m = pick(re.compile(r'file="([^"]+\.csv)"'), text)
    if not m:
        return mut_number(text, d)
    src = os.path.join(d, m.group(1))
    try:
        rows = open(src, encoding="latin-1").read().split("\n")
    except OSError:
        return text, "table missing"
    data = [i for i, r in enumerate(rows) if r.strip() and not r.lstrip().startswith("#")]
    if not data:
        return text, "empty table"
    i = random.choice(data)
    r = random.random()
    if r < 0.3:
        cells = rows[i].split(",")
        cells[random.randrange(len(cells))] = random.choice(NUMBERS + ["\x00\xff", "9" * 1000000, "1e400", "abc"])
        rows[i] = ",".join(cells)
    elif r < 0.45:
        rows[i] += "," + random.choice(NUMBERS)
    elif r < 0.6:
        del rows[i]
    elif r < 0.75:
        rows.insert(i, rows[i])
    elif r < 0.85:
        rows = rows[:random.randrange(len(rows) + 1)]
    else:
        rows.insert(i, rows[random.choice(data)])
    name = "mut_table.csv"
    open(os.path.join(d, name), "w", encoding="latin-1").write("\n".join(rows))
    return text[:m.start(1)] + name + text[m.end(1):], "table %s row %d mutated" % (m.group(1), i + 1)


def mut_bytes(text, _d):
    b = bytearray(text.encode("latin-1", "replace"))
    for _ in range(random.randint(1, 4)):
        if not b:
            break
        p = random.randrange(len(b))
        r = random.random()
        if r < 0.4:
            b[p] = random.randrange(256)
        elif r < 0.7:
            del b[p:p + random.randint(1, 20)]
        else:
            b[p:p] = bytes(random.randrange(256) for _ in range(random.randint(1, 8)))
    return b.decode("latin-1"), "bytes"


MUTATORS = [mut_number, mut_number, mut_unit, mut_attr, mut_reference, mut_element, mut_block, mut_table, mut_bytes]


def printable(s):
    return all(c == "\t" or 32 <= ord(c) < 127 or ord(c) >= 160 for c in s)


def check(cmd, rc, out, err, csv):
    """The contract: returns '' when kept, else what broke."""
    if rc is None:
        return "timeout"
    if rc < 0:
        return "signal %d" % -rc
    if rc not in (0, 1, 2, 3):
        return "exit %d" % rc
    if SIMBODY_TEXT.search(err):
        return "Simbody/library text on stderr"
    lines = err.split("\n")
    errlines = [l for l in lines if l and not l.startswith("rotorsim: warning:")]
    if rc == 0:
        if errlines:
            return "exit 0 with stderr"
        # the numbers printed (names such as a contact called "inf" are not numbers)
        if cmd in ("run", "rotor") and re.search(r"(?<![A-Za-z_/])-?(nan|inf)(?![A-Za-z_/])|null", out.split(";")[0], re.I):
            return "exit 0 with nan/inf on stdout"
        if cmd == "run" and os.path.exists(csv):
            with open(csv, errors="replace") as f:
                f.readline()  # the header: names
                if re.search(r"(^|,)-?(nan|inf)(,|$)", f.read(), re.I | re.M):
                    return "exit 0 with nan/inf in the CSV"
        return ""
    if len(errlines) != 1 or not err.endswith("\n"):
        return "stderr not one line (%d lines)" % len(errlines)
    line = errlines[0]
    if len(line) > MAX_LINE:
        return "error line of %d characters" % len(line)
    if not printable(line):
        return "unprintable error line"
    if rc == 1 and not re.match(r"rotorsim: error: [^:]+:\d+: ", line):
        return "exit 1 without FILE:LINE"
    return ""


def run_case(exe, model, cmd, timeout, d, keep_model_duration):
    csv = os.path.join(d, "out.csv")
    if os.path.exists(csv):
        os.remove(csv)
    args = [exe, cmd, model]
    if cmd == "run":
        args += ["--out", csv]
        if not keep_model_duration:
            args += ["--duration", "0.01"]
    elif cmd == "rotor":
        args += ["--collective-deg", "6", "--json"]
    try:
        p = subprocess.run(args, capture_output=True, timeout=timeout, cwd=d)
    except subprocess.TimeoutExpired:
        return None, "", "", csv
    return p.returncode, p.stdout.decode("latin-1"), p.stderr.decode("latin-1"), csv


def setup_dir():
    d = tempfile.mkdtemp(prefix="mutfuzz_")
    for f in os.listdir(os.path.join(ROOT, "models")):
        shutil.copy(os.path.join(ROOT, "models", f), d)
    return d


def one(exe, d, base, text, note, cmd, timeout, stats, breaks, keep):
    path = os.path.join(d, "mut_" + base)
    with open(path, "w", encoding="latin-1") as f:
        f.write(text)
    keep_duration = "<duration" in note or "duration" in note
    rc, out, err, csv = run_case(exe, path, cmd, timeout, d, keep_duration)
    why = check(cmd, rc, out, err, csv)
    stats[why or ("exit %d" % rc)] = stats.get(why or ("exit %d" % rc), 0) + 1
    if why:
        n = len(breaks) + 1
        breaks.append((base, cmd, note, why, err.strip()[:300]))
        if keep:
            os.makedirs(keep, exist_ok=True)
            shutil.copy(path, os.path.join(keep, "break%03d_%s" % (n, base)))
            if os.path.exists(os.path.join(d, "mut_table.csv")):
                shutil.copy(os.path.join(d, "mut_table.csv"), os.path.join(keep, "break%03d_mut_table.csv" % n))


SWEEP_VALUES = ("-1", "0", "1e300", "nan", "5e-324")


def sweep_cases(text):
    """Every value= set to -1, 0, 1e300, a NaN-scaled number and the smallest denormal."""
    for m in re.finditer(r'value="([^"]*)"', text):
        n = len(m.group(1).replace(",", " ").split()) or 1
        line = text.count("\n", 0, m.start()) + 1
        for v in SWEEP_VALUES:
            new = " ".join([v if v != "nan" else "1"] * n)
            t = text[:m.start(1)] + new + text[m.end(1):]
            if v == "nan":   # 1 km^400/km^400 = inf * 0: the unit's scale is NaN
                tail = t[m.start(1) + len(new) + 1:]
                um = re.match(r'(\s+unit=")([^"]*)"', tail)
                pos = m.start(1) + len(new) + 1
                if um:
                    t = t[:pos + um.start(2)] + um.group(2) + "*km^400/km^400" + t[pos + um.end(2):]
                else:
                    t = t[:pos] + ' unit="km^400/km^400"' + t[pos:]
            yield t, "sweep line %d value=%s%s" % (line, v, " (duration)" if "<duration" in text[max(0, m.start() - 30):m.start()] else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("exe")
    ap.add_argument("--runs", type=int, default=500)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--sweep", action="store_true", help="also the value sweep over every model")
    ap.add_argument("--rotor-share", type=float, default=0.1, help="share of cases run through `rotor`")
    ap.add_argument("--keep", default="", help="directory for the files of every contract break")
    ap.add_argument("--models", default="", help="comma-separated model files (default: all in models/)")
    a = ap.parse_args()
    random.seed(a.seed)
    exe = os.path.abspath(a.exe)
    d = setup_dir()
    names = a.models.split(",") if a.models else models()
    texts = {m: open(os.path.join(d, m), encoding="latin-1").read() for m in names}
    stats, breaks = {}, []
    total = 0
    try:
        for i in range(a.runs):
            base = random.choice(names)
            text, note = random.choice(MUTATORS)(texts[base], d)
            # the stand of the light rotors only: a heavy rotor's stand takes minutes unmutated
            light = base in ("caradonna_tung.xml", "teeter2.xml", "heave_rotor.xml")
            cmd = "rotor" if light and random.random() < a.rotor_share * 5 else random.choice(["run", "run", "props"])
            one(exe, d, base, text, note, cmd, a.timeout, stats, breaks, a.keep)
            total += 1
        if a.sweep:
            for base in names:
                for text, note in sweep_cases(texts[base]):
                    one(exe, d, base, text, note, "run", a.timeout, stats, breaks, a.keep)
                    total += 1
    finally:
        shutil.rmtree(d, ignore_errors=True)
    print("mutfuzz: %d cases (seed %d%s)" % (total, a.seed, ", with the value sweep" if a.sweep else ""))
    for k in sorted(stats):
        print("  %-40s %d" % (k, stats[k]))
    for b in breaks:
        print("BREAK %s [%s] %s: %s | %s" % b)
    print("mutfuzz: %d contract breaks" % len(breaks))
    return 1 if breaks else 0


if __name__ == "__main__":
    sys.exit(main())
