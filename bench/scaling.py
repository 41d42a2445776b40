#!/usr/bin/python3
"""Scaling study helper (issue 13, point 4), called by bench/scaling.sh.

  scaling.py gen OUTDIR GRID            write the rotor variants of models/bo105_hingeless.xml and the
                                        rotorless baseline; print "label blades segments path" lines
  scaling.py bounded CSV                exit 0 if every blade segment angle in CSV stays bounded
  scaling.py modes SEGMENTS             highest segment-mode eigenvalues (flap, lag) of the clamped
                                        blade of the model file and RK4's largest stable step for them
  scaling.py fit OUTDIR                 read OUTDIR/results.csv, write the fits, the markdown table and
                                        docs/scaling.png
"""
import csv, json, math, os, re, sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(REPO, "models", "bo105_hingeless.xml")
BLADES = [2, 3, 4, 5, 6, 8]
SEGMENTS = [1, 2, 5, 10, 15, 20]


def grid(kind):
    if kind == "full":
        return [(b, s) for b in BLADES for s in SEGMENTS]
    if kind == "cross":  # 4 blades x all segments, all blades x 10 segments, and the corners
        g = {(4, s) for s in SEGMENTS} | {(b, 10) for b in BLADES}
        g |= {(b, s) for b in (2, 8) for s in (1, 20)}
        return sorted(g)
    if kind == "tiny":
        return [(4, 1), (4, 5)]
    raise SystemExit("grid must be full, cross or tiny")


def gen(out, kind):
    src = open(SRC).read()
    assert src.count('blades="4"') == 1 and src.count('segments="10"') == 1
    # the scaling table is RK4's (its stable-step ladder and the linear model's RK4 bound), whatever
    # integrator the shipped model uses (rk3x since session 10)
    src, n = re.subn(r'(<simulation[^>]*integrator=")[^"]*(")', r"\g<1>rk4\g<2>", src, count=1)
    assert n == 1
    for b, s in grid(kind):
        t = src.replace('blades="4"', 'blades="%d"' % b).replace('segments="10"', 'segments="%d"' % s)
        t = t.replace('name="bo105_hingeless"', 'name="bo105_%dx%d"' % (b, s))
        p = os.path.join(out, "bo105_%dx%d.xml" % (b, s))
        open(p, "w").write(t)
        print("bo105_%dx%d %d %d %s" % (b, s, b, s, p))
    # rotorless baseline: the same file (fuselage part, simulation settings) without the <rotor> element
    t = re.sub(r"\s*<rotor .*?</rotor>", "", src, flags=re.S).replace('name="bo105_hingeless"', 'name="bo105_rotorless"')
    assert "<rotor " not in t
    p = os.path.join(out, "bo105_rotorless.xml")
    open(p, "w").write(t)
    print("bo105_rotorless 0 0 %s" % p)


def bounded(path, limit_rad=0.5, limit_rate=50.0):
    """Blade states bounded: every blade hinge/segment angle finite and below limit_rad (28.6 deg) and
    every hinge/segment rate below limit_rate (50 rad/s, ~10x the flap rate of a 5 deg 1/rev motion):
    a numerically unstable (high-frequency) segment mode shows in the rates long before the state
    passes rotorsim's divergence test (|state| > 1e10)."""
    rows = list(csv.reader(open(path)))
    head, data = rows[0], rows[1:]
    ang = [i for i, h in enumerate(head) if re.search(r"blade\[\d+\]/.*(flap|lag|pitch)_deg$", h)]
    rate = [i for i, h in enumerate(head) if re.search(r"blade\[\d+\]/.*(flap|lag|pitch)_rate_deg_s$", h)]
    if not ang or not rate or len(data) < 8:
        print("bounded: no blade angle/rate columns (%d/%d) or too few rows (%d)" % (len(ang), len(rate), len(data)))
        return 2
    d2r = math.pi / 180
    wa = wr = 0.0
    for cols, lim in ((ang, "a"), (rate, "r")):
        for c in cols:
            v = [float(r[c]) * d2r for r in data]
            if not all(math.isfinite(x) for x in v):
                print("bounded: %s non-finite" % head[c]); return 1
            m = max(abs(x) for x in v)
            if lim == "a": wa = max(wa, m)
            else: wr = max(wr, m)
    ok = wa < limit_rad and wr < limit_rate
    print("bounded: %d angles, %d rates, %d rows: max |angle| %.4f rad, max |rate| %.3f rad/s: %s"
          % (len(ang), len(rate), len(data), wa, wr, "ok" if ok else "NOT bounded"))
    return 0 if ok else 1


# ---- highest segment modes of the clamped blade (model file data), for RK4's bound -------------------
def blade_data():
    s = open(SRC).read()
    st = [dict(re.findall(r'(\w+)="([^"]+)"', m)) for m in re.findall(r"<station ([^>]*)/>", s)]
    r = [float(x["r"]) for x in st]; m = [float(x["mass"]) for x in st]
    eif = [float(x["ei_flap"]) for x in st]; eil = [float(x["ei_lag"]) for x in st]
    it = [float(x.get("i_torsion", 0)) for x in st]
    R = float(re.search(r'<radius value="([^"]+)"', s).group(1))
    om = float(re.search(r'<speed value="([^"]+)"', s).group(1))
    cdamp = float(re.search(r'<structural_damping value="([^"]+)"', s).group(1))
    return r, m, eif, eil, it, R, om, cdamp


def modes(nseg):
    import numpy as np
    r, m, eif, eil, it, R, om, cdamp = blade_data()
    lin = lambda x, ys: np.interp(x, r, ys)
    r0 = r[0]; d = (R - r0) / nseg
    edges = r0 + d * np.arange(nseg + 1)
    res = {}
    for which, ei, lag in (("flap", eif, False), ("lag", eil, True)):
        # rigid links, absolute small angles phi_i; w(x) on link i = sum_{j<i} phi_j d + phi_i (x - edge_i)
        Q = 64
        M = np.zeros((nseg, nseg)); Kc = np.zeros((nseg, nseg))
        for i in range(nseg):
            xs = edges[i] + (np.arange(Q) + 0.5) * d / Q
            mu = lin(xs, m) * d / Q
            if lag:
                mu_t = lin(xs, it) * d / Q  # torsion inertia adds to the lag inertia (docs/model-format.md)
            for x, dm, k in zip(xs, mu, range(Q)):
                g = np.zeros(nseg); g[:i] = d; g[i] = x - edges[i]      # dw/dphi
                M += dm * np.outer(g, g)
                # centrifugal tension T(x) = Omega^2 int_x^R m rho drho acts on w'^2 = phi_i^2
                xx = np.linspace(x, R, 65); T = om**2 * np.trapz(lin(xx, m) * xx, xx)
                Kc[i, i] += T * d / Q
                if lag:
                    M[i, i] += mu_t[k]
                    Kc -= om**2 * dm * np.outer(g, g)   # in-plane: -Omega^2 m w^2
        # joint springs: root 2EI/d (root .. first midpoint), between segments series stiffness midpoint to midpoint
        mids = edges[:-1] + d / 2
        ks = []
        for j in range(nseg):
            a, b = (r0, mids[0]) if j == 0 else (mids[j - 1], mids[j])
            xx = np.linspace(a, b, 129); ks.append(1.0 / np.trapz(1.0 / lin(xx, ei), xx))
        D = np.zeros((nseg, nseg))  # joint angle theta = D phi
        for j in range(nseg):
            D[j, j] = 1.0
            if j: D[j, j - 1] = -1.0
        Ks = D.T @ np.diag(ks) @ D
        K = Ks + Kc
        C = cdamp * Ks                # structural damping c = factor * k on every joint
        n = nseg
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
        lam = np.linalg.eigvals(A)
        w_undamped = np.sqrt(np.abs(np.linalg.eigvals(np.linalg.solve(M, K))))
        hmax = min(rk4_hmax(l) for l in lam if abs(l) > 1e-9)
        big = max(lam, key=abs)
        res[which] = dict(omega_max=float(w_undamped.max()), lam_max=complex(big), abs_lam_max=float(abs(big)),
                          h_rk4=float(hmax), h_imag=2.8284 / float(w_undamped.max()), k_root=ks[0],
                          per_rev=(sorted(float(x) / om for x in w_undamped) * 2)[:2])
    return res


def rk4_hmax(lam):
    """Largest h with |1 + z + z^2/2 + z^3/6 + z^4/24| <= 1 for z = h lam, by bisection along the ray."""
    import numpy as np
    if lam.real > 0:
        return float("inf")  # a physically unstable mode (not the integrator's)
    g = lambda h: abs(1 + h * lam + (h * lam)**2 / 2 + (h * lam)**3 / 6 + (h * lam)**4 / 24) <= 1 + 1e-12
    lo, hi = 0.0, 3.0 / abs(lam)
    while g(hi): hi *= 1.5
    for _ in range(80):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if g(mid) else (lo, mid)
    return lo


def cmd_modes(argv):
    out = {}
    for s in [int(x) for x in argv]:
        r = modes(s)
        out[s] = r
        for k, v in r.items():
            print("segments %2d %-4s: omega_max %8.1f rad/s (%6.2f/rev), largest |lambda| %8.1f (%.1f%+.1fi); "
                  "RK4 bound |h lambda| <= 2.83 on the imaginary axis: h <= %.3f ms; with the damping: h <= %.3f ms; lowest %.2f, %.2f /rev"
                  % (s, k, v["omega_max"], v["omega_max"] / 44.4, v["abs_lam_max"], v["lam_max"].real, v["lam_max"].imag,
                     1e3 * v["h_imag"], 1e3 * v["h_rk4"], *v["per_rev"]))
    return out


# ---- fit ---------------------------------------------------------------------------------------------
def lsq(x, y):
    import numpy as np
    x, y = np.log(np.asarray(x, float)), np.log(np.asarray(y, float))
    A = np.vstack([x, np.ones_like(x)]).T
    (p, c), res, *_ = np.linalg.lstsq(A, y, rcond=None)
    yhat = A @ np.array([p, c])
    r2 = 1 - ((y - yhat)**2).sum() / max(((y - y.mean())**2).sum(), 1e-300)
    # standard error of the slope
    n = len(x)
    se = math.sqrt(((y - yhat)**2).sum() / (n - 2) / ((x - x.mean())**2).sum()) if n > 2 else float("nan")
    return float(p), float(math.exp(c)), float(r2), se


def fit(out):
    import numpy as np
    rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
    base = [r for r in rows if r["label"] == "bo105_rotorless"][0]
    I0 = float(base["instr_per_step"])
    rot = [r for r in rows if r["label"] != "bo105_rotorless" and r["stable_dt_s"] not in ("", "none")]
    for r in rot:
        r["b"], r["s"] = int(r["blades"]), int(r["segments"])
        r["n"] = int(r["bodies"]); r["I"] = float(r["instr_per_step"]); r["dt"] = float(r["stable_dt_s"])
        r["Isec"] = r["I"] / r["dt"]; r["Iabove"] = r["I"] - I0
    fits = {}
    def put(name, xs, ys, rng):
        p, c, r2, se = lsq(xs, ys)
        fits[name] = dict(exponent=p, prefactor=c, r2=r2, se=se, range=rng, points=len(xs))
    allb = sorted(rot, key=lambda r: r["n"])
    nb = [r["n"] for r in allb]
    put("per_step_above_baseline_vs_bodies", nb, [r["Iabove"] for r in allb], "%d..%d bodies, %d configurations" % (min(nb), max(nb), len(nb)))
    put("per_step_total_vs_bodies", nb, [r["I"] for r in allb], "%d..%d bodies" % (min(nb), max(nb)))
    put("per_sim_second_vs_bodies", nb, [r["Isec"] for r in allb], "%d..%d bodies" % (min(nb), max(nb)))
    four = sorted([r for r in rot if r["b"] == 4], key=lambda r: r["s"])
    s4 = [r["s"] for r in four]
    put("per_step_above_baseline_vs_segments_4b", s4, [r["Iabove"] for r in four], "4 blades, %d..%d segments" % (min(s4), max(s4)))
    put("per_step_above_baseline_vs_bodies_4b", [r["n"] for r in four], [r["Iabove"] for r in four], "4 blades, %d..%d bodies" % (four[0]["n"], four[-1]["n"]))
    put("per_sim_second_vs_segments_4b", s4, [r["Isec"] for r in four], "4 blades, %d..%d segments" % (min(s4), max(s4)))
    f5 = [r for r in four if r["s"] >= 5]
    if len(f5) >= 3:
        put("per_step_above_baseline_vs_segments_4b_5to20", [r["s"] for r in f5], [r["Iabove"] for r in f5], "4 blades, 5..20 segments")
    ten = sorted([r for r in rot if r["s"] == 10], key=lambda r: r["b"])
    if len(ten) >= 3:
        put("per_step_above_baseline_vs_blades_10s", [r["b"] for r in ten], [r["Iabove"] for r in ten], "10 segments, %d..%d blades" % (ten[0]["b"], ten[-1]["b"]))
    # stable step against segments (4 blades)
    put("stable_dt_vs_segments_4b", s4, [r["dt"] for r in four], "4 blades, %d..%d segments" % (min(s4), max(s4)))
    # affine model of the per-step cost: I = I0 + c_b * blades + c_s * blades * segments (O(n): each
    # body costs the same); its largest relative residual says how far from linear the cost is
    A = np.array([[1.0, r["b"], r["b"] * r["s"]] for r in rot]); y = np.array([r["I"] for r in rot])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    resid = (A @ coef - y) / y
    fits["affine_per_step"] = dict(I0=float(coef[0]), per_blade=float(coef[1]), per_segment=float(coef[2]),
                                   max_rel_residual=float(np.abs(resid).max()), points=len(y),
                                   rotorless_measured=I0)
    json.dump(fits, open(os.path.join(out, "fits.json"), "w"), indent=1)
    for k, v in fits.items():
        if k == "affine_per_step":
            print("affine fit: instr./step = %.0f + %.0f * blades + %.0f * blades * segments (max relative residual %.2f %%, %d points; rotorless measured %.0f)"
                  % (v["I0"], v["per_blade"], v["per_segment"], 100 * v["max_rel_residual"], v["points"], v["rotorless_measured"]))
            continue
        print("%-48s exponent %.3f +- %.3f (R^2 %.4f; %s)" % (k, v["exponent"], v["se"], v["r2"], v["range"]))
    # markdown table
    md = ["| configuration | blades | segments | bodies | mobilities | stable dt [ms] | instr./step | above baseline | instr. per simulated s | wall µs/step (median of 5; range) |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in [base] + sorted(rot, key=lambda r: (r["b"], r["s"])):
        dt = float(r["stable_dt_s"]) if r["stable_dt_s"] not in ("", "none") else None
        I = float(r["instr_per_step"])
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s (%s-%s) |" % (
            r["label"], r["blades"], r["segments"], r["bodies"], r["mobilities"], "%.4g" % (1e3 * dt) if dt else "-",
            "{:,}".format(round(I)).replace(",", " "), "{:,}".format(round(I - I0)).replace(",", " ") if r is not base else "-",
            "%.3g" % (I / dt) if dt else "-", r["wall_us_median"], r["wall_us_min"], r["wall_us_max"]))
    open(os.path.join(out, "table.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    # plot
    import matplotlib; matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))
    cmap = plt.get_cmap("viridis")
    for i, b in enumerate(sorted({r["b"] for r in rot})):
        sub = sorted([r for r in rot if r["b"] == b], key=lambda r: r["n"])
        kw = dict(marker="o", color=cmap(i / 6), label="%d blades" % b)
        ax[0].loglog([r["n"] for r in sub], [r["Iabove"] for r in sub], **kw)
        ax[1].loglog([r["n"] for r in sub], [r["Isec"] for r in sub], **kw)
    xx = np.array([min(nb), max(nb)], float)
    f = fits["per_step_above_baseline_vs_bodies"]
    ax[0].loglog(xx, f["prefactor"] * xx**f["exponent"], "k--", label="fit n^%.2f" % f["exponent"])
    f = fits["per_sim_second_vs_bodies"]
    ax[1].loglog(xx, f["prefactor"] * xx**f["exponent"], "k--", label="fit n^%.2f" % f["exponent"])
    ax[0].set(xlabel="bodies", ylabel="instructions per step above the rotorless baseline", title="per-step cost (callgrind)")
    ax[1].set(xlabel="bodies", ylabel="instructions per simulated second (at the stable step)", title="cost per simulated second")
    ax[2].semilogy(s4, [1e3 * r["dt"] for r in four], "o-", label="largest stable step, 4 blades")
    for b in sorted({r["b"] for r in rot}):
        if b == 4: continue
        sub = sorted([r for r in rot if r["b"] == b], key=lambda r: r["s"])
        ax[2].semilogy([r["s"] for r in sub], [1e3 * r["dt"] for r in sub], ".", ms=9, label="%d blades" % b)
    ss = [1, 2, 5, 10, 15, 20]
    pred = [min(v["h_rk4"] for v in modes(k).values()) for k in ss]
    ax[2].semilogy(ss, [1e3 * h for h in pred], "k--", label="RK4 bound of the blade's highest mode (linear model)")
    ax[2].semilogy(ss, [1e3 * min(v["h_imag"] for v in modes(k).values()) for k in ss], "k:", label="same, structural damping left out")
    ax[2].axhline(0.625, color="r", ls=":", label="0.625 ms (required for 20 segments)")
    ax[2].set(xlabel="segments per blade", ylabel="stable step [ms]", title="RK4 stable step (ladder)")
    for a in ax: a.grid(True, which="both", alpha=0.3); a.legend(fontsize=7)
    fig.suptitle("rotorsim scaling, Bo105 hingeless variants (%s)" % os.environ.get("SCALING_DATE", ""))
    fig.tight_layout()
    fig.savefig(os.path.join(REPO, "docs", "scaling.png"), dpi=110)
    return 0


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "gen": gen(args[0], args[1] if len(args) > 1 else "full")
    elif cmd == "bounded": sys.exit(bounded(args[0]))
    elif cmd == "modes": cmd_modes(args or ["1", "2", "5", "10", "15", "20"])
    elif cmd == "fit": sys.exit(fit(args[0]))
    else: raise SystemExit(__doc__)
