#!/usr/bin/python3
"""Plot a batch (rotorsim batch CASES --out DIR): plot_batch.py DIR [--x COLUMN] [--y COL,COL,...] [--hist] [--out FILE]

Joins DIR/cases.csv (the case table) and DIR/results.csv (one row per case) on the case id.
Scatter (default): each --y result column against the case-table column --x (default: the first
numeric case-table column that varies), one panel each; with a second varying numeric case-table
column the points are coloured by it. Cases whose status is not ok are drawn as red crosses at the
bottom of each panel. --hist: a histogram of each --y column over the ok cases (a Monte-Carlo study).
--y defaults to up to 6 numeric result columns that vary. Writes DIR/results.png (or --out). Column
names carry their units (docs/batch.md)."""
import argparse
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    if not os.path.exists(path):
        sys.exit(f"plot_batch.py: {path}: no such file (is it a batch's output directory?)")
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if not rows:
        sys.exit(f"plot_batch.py: {path}: empty file")
    return rows[0], {r[0]: dict(zip(rows[0], r)) for r in rows[1:]}


def number(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def varying_numeric(head, rows, skip):
    out = []
    for n in head:
        if n in skip:
            continue
        v = [number(r.get(n)) for r in rows.values()]
        f = [x for x in v if math.isfinite(x)]
        if f and len(set(f)) > 1:
            out.append(n)
    return out


def main():
    ap = argparse.ArgumentParser(description="plot a rotorsim batch")
    ap.add_argument("dir")
    ap.add_argument("--x")
    ap.add_argument("--y")
    ap.add_argument("--hist", action="store_true")
    ap.add_argument("--out")
    a = ap.parse_args()
    chead, cases = read(os.path.join(a.dir, "cases.csv"))
    rhead, results = read(os.path.join(a.dir, "results.csv"))
    ids = [i for i in results if i in cases]
    inputs = varying_numeric(chead, cases, {"case"})
    x = a.x or (inputs[0] if inputs else None)
    if not a.hist and (x is None or x not in chead):
        sys.exit(f"plot_batch.py: no case-table column to plot against (--x; the table's: {', '.join(chead)})")
    ys = a.y.split(",") if a.y else varying_numeric(rhead, results, {"case", "status", "message"})[:6]
    missing = [y for y in ys if y not in rhead]
    if missing or not ys:
        sys.exit(f"plot_batch.py: no result column {', '.join(missing) or 'that varies'} in {a.dir}/results.csv")
    colour = next((c for c in inputs if c != x), None)
    ok = [i for i in ids if results[i]["status"] == "ok"]
    bad = [i for i in ids if results[i]["status"] != "ok"]
    n = len(ys)
    ncol = min(3, n)
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 3.2 * nrow), squeeze=False)
    for k, y in enumerate(ys):
        ax = axes[k // ncol][k % ncol]
        yv = [number(results[i][y]) for i in ok]
        if a.hist:
            ax.hist([v for v in yv if math.isfinite(v)], bins=20)
            ax.set_xlabel(y)
            ax.set_ylabel("cases")
        else:
            xv = [number(cases[i][x]) for i in ok]
            c = [number(cases[i][colour]) for i in ok] if colour else None
            sc = ax.scatter(xv, yv, c=c, s=14)
            if colour and k == 0:
                fig.colorbar(sc, ax=ax, label=colour)
            if bad:
                lo = min([v for v in yv if math.isfinite(v)], default=0)
                ax.scatter([number(cases[i][x]) for i in bad], [lo] * len(bad), marker="x", color="red", label=f"{len(bad)} not ok")
                ax.legend(fontsize=7)
            ax.set_xlabel(x)
            ax.set_ylabel(y)
        ax.set_title(y, fontsize=9)
        ax.grid(True, alpha=0.3)
    for k in range(n, nrow * ncol):
        axes[k // ncol][k % ncol].axis("off")
    fig.suptitle(f"{a.dir}: {len(ok)} ok, {len(bad)} not ok", fontsize=10)
    fig.tight_layout()
    out = a.out or os.path.join(a.dir, "results.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
