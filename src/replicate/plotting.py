"""One drawing function per paper figure, from plot data and metrics only (no fitting here).

Style lives in ``workflow/scripts/matplotlibrc``.  The paper's reference values
are drawn in and labelled "paper"; provenance (target, git commit, config hash,
seeds) goes into the PNG text chunks and the PDF's Subject/Keywords.
"""
from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import simio  # noqa: E402


PAPER_STYLE = dict(color="tab:red", ls="--", lw=1.2)
BAND = dict(color="tab:red", alpha=0.15, lw=0)


def _val(metrics, name):
    m = metrics["metrics"].get(name, {})
    return m.get("value")


def _paper(metrics, key):
    return metrics.get("paper", {}).get(key, {}).get("value")


def draw_fig3b(d, m):
    fig, ax = plt.subplots(figsize=(7, 3.2))
    side = float(d["side"])
    ax.scatter(d["s"], d["psi_b"], s=1, c="0.4", alpha=0.3, rasterized=True, label="SPR, head in contact")
    for k in range(4):
        ax.plot(k * side + d["s_curve"], d["psi_curve"], color="k", ls="--", lw=1)
        ax.plot((k + 1) * side - d["s_curve"], -d["psi_curve"], color="k", ls="--", lw=1)
    for k in range(5):
        ax.axvline(k * side, color="tab:red", ls=":", lw=1)
    ax.plot([], [], "k--", label=r"Eq. (psib), $\psi_b(0)=0.01$ rad")
    ax.set(xlabel="perimeter position $s$ (mm)", ylabel=r"$\psi_b$ (rad)", xlim=(0, 4 * side), ylim=(-np.pi / 2 - 0.1, np.pi / 2 + 0.1))
    f = _val(m, "fraction_below_kinematic_curve")
    ax.set_title(f"Fig. 3(b) replica: Pe = 13, l = {side:g} mm; {100 * f:.1f} % of boundary samples below the curves" if f is not None else "Fig. 3(b)")
    ax.legend(loc="lower right", markerscale=6)
    return fig


def draw_fig3cd(d, m):
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
    x = np.linspace(-1, 1, 200)
    for ax, key, lab, curve, fit in (
        (axs[0], "vh", r"$v_h^\parallel$ (mm s$^{-1}$)", lambda v: v * x, float(d["vh_fit"])),
        (axs[1], "vc", r"$v_c^\parallel$ (mm s$^{-1}$)", lambda v: v * x**3, float(d["vc_fit"])),
    ):
        ax.scatter(d["x"], d[key], s=1, c="0.6", alpha=0.2, rasterized=True)
        ax.errorbar(d["bin_centre"], d[f"{key}_mean"], yerr=d[f"{key}_se"], fmt="o", ms=3, color="k", label="SPR, binned mean $\\pm$ se")
        ax.plot(x, curve(fit), color="tab:blue", label=f"fit: {fit:.3f} mm/s")
        ax.plot(x, curve(float(d["v_r"])), **PAPER_STYLE, label=("paper Eq. (linear_eqn), $v_h$=1.74" if key == "vh" else "paper Eq. (v_c), $v_r\\sin^3\\psi_b$"))
        ax.set(xlabel=r"$\sin\psi_b$", ylabel=lab, ylim=(-3, 3))
        ax.legend(loc="upper left")
    axs[0].set_title("Fig. 3(c) replica")
    axs[1].set_title("Fig. 3(d) replica")
    return fig


def draw_fig4d(d, m):
    fig, ax = plt.subplots(figsize=(4.5, 3.4))
    for frac, c, s in zip(d["fracs"], d["curves"], d["sims"]):
        ax.plot(d["t"], c, label=rf"Eq. (psit), $\psi_b(0)={frac:g}\,\psi_o$")
        ax.plot(d["t"], s, "k:", lw=1)
    ax.plot([], [], "k:", label="noise-free SPR kernel")
    ax.axhline(float(d["psi_o"]), **PAPER_STYLE, label=rf"$\psi_o=\cos^{{-1}}(l_r/2R)$ = {float(d['psi_o']):.3f} (paper $\simeq$1.19)")
    ax.set(xlabel="time $t$ (s)", ylabel=r"$\psi_b$ (rad)", title="Fig. 4(d) replica: R = 20 mm, $l_r$ = 15 mm")
    ax.legend(loc="lower right")
    return fig


def draw_fig4e(d, m):
    fig, ax = plt.subplots(figsize=(4.5, 3.4))
    ax.plot(d["curve_ratio"], d["curve_psi_o"], "k-", label=r"Eq. (Stable angle) $\psi_o$")
    ax.errorbar(d["ratio"], d["mean"], yerr=[d["mean"] - d["ci_low"], d["ci_high"] - d["mean"]], fmt="o", color="tab:blue", label=r"SPR mean $|\psi_b|$ (95 % CI)")
    ax.errorbar(d["ratio"], d["mean"], yerr=d["sd"], fmt="none", ecolor="tab:blue", alpha=0.3, label="SPR sd")
    ax.errorbar([1.33], [0.6], yerr=[0.3], fmt="s", color="tab:red", mfc="none", label="paper SPR 0.6 $\\pm$ 0.3")
    ax.errorbar([1.36], [0.8], yerr=[0.2], fmt="^", color="tab:orange", mfc="none", label="paper (experiment) 0.8 $\\pm$ 0.2")
    ax.set(xlabel="$R/l_r$", ylabel=r"$\psi_o$, $\langle|\psi_b|\rangle$ (rad)", title="Fig. 4(e) replica: Pe = 9.5", ylim=(0, np.pi / 2))
    ax.legend(loc="lower right")
    return fig


def draw_fig5(d, m):
    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    ax.axhspan(29, 45, **BAND, label="paper (experiment) 37 $\\pm$ 8 s")
    ax.axhline(37, **PAPER_STYLE)
    ax.axvline(13, color="tab:red", ls=":", lw=1, label="paper: match at Pe $\\approx$ 13")
    ax.errorbar(d["Pe"], d["mean"], yerr=[d["mean"] - d["ci_low"], d["ci_high"] - d["mean"]], fmt="o-", color="k", ms=4, label=r"SPR $\langle\tau\rangle$ (95 % CI)")
    pe37 = _val(m, "Pe_at_tau37")
    if pe37 is not None:
        mm = m["metrics"]["Pe_at_tau37"]
        ax.axvline(pe37, color="tab:blue", lw=1, label=f"replica: 37 s at Pe = {pe37:.3g} [{mm['ci_low']:.3g}, {mm['ci_high'] if mm['ci_high'] is not None else float('inf'):.3g}]")
    ax.set(xscale="log", yscale="log", xlabel="Péclet number Pe", ylabel=r"mean trapping time $\langle\tau\rangle$ (s)", title="Fig. 5 replica: 40 mm square")
    ax.legend(loc="upper left")
    return fig


def _chamber_outline(ax, side=None, R=None):
    if R is not None:
        ph = np.linspace(0, 2 * np.pi, 300)
        ax.plot(R * np.cos(ph), R * np.sin(ph), "k-", lw=1.5)
    else:
        ax.plot([0, side, side, 0, 0], [0, 0, side, side, 0], "k-", lw=1.5)
    ax.set_aspect("equal")
    ax.set(xlabel="$x$ (mm)", ylabel="$y$ (mm)")


def _traj(ax, head, centre, tail):
    ax.plot(head[:, 0], head[:, 1], color="tab:blue", lw=0.6, label="head")
    ax.plot(centre[:, 0], centre[:, 1], color="tab:red", lw=0.6, label="centre")
    ax.plot(tail[:, 0], tail[:, 1], color="tab:green", lw=0.6, label="tail")


def draw_fig6b(d, m):
    fig, ax = plt.subplots(figsize=(4, 4))
    _traj(ax, d["head"], d["centre"], d["tail"])
    _chamber_outline(ax, R=float(d["R"]))
    f = _val(m, "contact_fraction")
    ax.set_title(f"Fig. 6(b) replica: 10 min, Pe = 9.5\nhead in contact {100 * f:.0f} % of the time" if f is not None else "Fig. 6(b)")
    ax.legend(loc="upper right", fontsize=7)
    return fig


def draw_fig7(d, m):
    pes = d["Pe"]
    fig, axs = plt.subplots(1, len(pes), figsize=(3.3 * len(pes), 3.5))
    axs = np.atleast_1d(axs)
    for i, (ax, pe) in enumerate(zip(axs, pes)):
        _traj(ax, d[f"head{i}"], d[f"centre{i}"], d[f"tail{i}"])
        _chamber_outline(ax, side=float(d["side"]))
        f = _val(m, f"corner_fraction_Pe{pe:g}")
        ax.set_title(f"({'abc'[i] if i < 3 else i}) Pe = {pe:g}; corners {100 * f:.0f} % of time" if f is not None else f"Pe = {pe:g}")
    axs[0].legend(loc="center", fontsize=7)
    fig.suptitle("Fig. 7 replica: 10 min trajectories in the 40 mm square")
    return fig


def draw_fig8(d, m):
    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4), sharey=True)
    for ax, tag, title in ((axs[0], "Dl0", "(b) $D_l$ = 0"), (axs[1], "Dl3.6", "(c) $D_l$ = 3.6 mm$^2$/s")):
        H = d[f"H_{tag}"]
        ax.pcolormesh(d["bins_s"], d["bins_p"], H.T, cmap="Greys", shading="flat")
        ax.plot(d["s_curve"], d["psi_curve"], **PAPER_STYLE, label="paper Eq. (psib), $s(0)=0$, $\\psi_b(0)=0.01$")
        f = _val(m, f"fraction_below_curve_{tag}")
        ax.set(xlabel="mod($s$, $l$) (mm)", title=f"Fig. 8{title}; {100 * f:.0f} % below curve" if f is not None else title)
    axs[0].set_ylabel(r"$|\psi_b|$ (rad)")
    axs[0].legend(loc="lower right")
    return fig


def _gauss(x, mu, sd):
    return np.exp(-0.5 * ((x - mu) / sd) ** 2) / (sd * np.sqrt(2 * np.pi))


def draw_fig9(d, m):
    fig, axs = plt.subplots(2, 2, figsize=(8.5, 6.5))
    bp = d["bins_psi"]
    xc = 0.5 * (bp[1:] + bp[:-1])
    xs = np.linspace(bp[0], bp[-1], 300)
    ax = axs[0, 0]
    for tag, c, lab in (("Dl0", "k", "$D_l$=0"), ("Dl3.6", "tab:blue", "$D_l$=3.6")):
        mu, sd = d[f"fit_{tag}"][:2]
        ax.step(xc, d[f"Ppsic_{tag}"], where="mid", color=c, label=f"SPR {lab}: {mu:.2f}, sd {sd:.2f}")
        ax.plot(xs, _gauss(xs, mu, sd), color=c, ls=":")
    ax.plot(xs, _gauss(xs, 0.78, 0.52), **PAPER_STYLE, label="paper SPR 0.78, sd 0.52 / 0.44")
    ax.plot(xs, _gauss(xs, 0.78, 0.44), color="tab:red", ls="-.", lw=1)
    ax.set(xlabel=r"$\psi_c$ (rad)", ylabel=r"$P(\psi_c)$ (rad$^{-1}$)", title="(b) orientation at the corner")
    ax.legend(fontsize=7)
    ax = axs[0, 1]
    split = float(d["split"])
    for tag, c in (("Dl0", "k"), ("Dl3.6", "tab:blue")):
        b = d[f"bins_tau_{tag}"]
        P = d[f"Ptau_{tag}"]
        ok = P > 0
        ax.semilogy(0.5 * (b[1:] + b[:-1])[ok], P[ok], "o", ms=3, color=c, label=f"SPR {tag}: " + r"$\tau_a$=%.3g, $\tau_b$=%.3g s" % tuple(d[f"fit_{tag}"][2:]))
    ax.axvline(split, color="0.5", ls=":", lw=1)
    ax.plot([], [], " ", label=r"paper SPR: $\tau_a$=15, $\tau_b$=58 s")
    ax.plot([], [], " ", label=r"paper experiment: $\tau_a$=16, $\tau_b$=38 s")
    ax.set(xlabel=r"$\tau$ (s)", ylabel=r"$P(\tau)$ (s$^{-1}$)", title="(d) trapping times", xlim=(0, 250))
    ax.legend(fontsize=7)
    ax = axs[1, 0]
    ax.scatter(d["scatter_psi_ci"], d["scatter_tau"], s=2, c="k", alpha=0.3, rasterized=True)
    ax.axhline(split, color="0.5", ls=":", lw=1)
    ax.set(yscale="log", xlabel=r"$|\psi_{ci}|$ (rad)", ylabel=r"$\tau$ (s)", title="(e) trapping time vs entry angle ($D_l$=0)")
    ax = axs[1, 1]
    mu1, sd1, mu2, sd2, w1 = d["mix"]
    ax.step(xc, d["Ppsic_short"], where="mid", color="tab:green", label=rf"$\tau<{split:g}$ s: $\mu$={mu1:.2f}/{mu2:.2f}")
    ax.plot(xs, w1 * _gauss(xs, mu1, sd1) + (1 - w1) * _gauss(xs, mu2, sd2), color="tab:green", ls=":")
    lm, ls_ = d["long"]
    ax.step(xc, d["Ppsic_long"], where="mid", color="tab:purple", label=rf"$\tau\geq{split:g}$ s: $\mu$={lm:.2f}, sd {ls_:.2f}")
    ax.plot(xs, _gauss(xs, lm, ls_), color="tab:purple", ls=":")
    ax.plot(xs, 0.5 * _gauss(xs, 0.18, 0.23) + 0.5 * _gauss(xs, 1.39, 0.23), **PAPER_STYLE, label="paper short: 0.18/1.39, sd 0.23")
    ax.plot(xs, _gauss(xs, 0.79, 0.45), color="tab:red", ls="-.", lw=1, label="paper long: 0.79, sd 0.45")
    ax.set(xlabel=r"$\psi_c$ (rad)", ylabel=r"$P(\psi_c)$ (rad$^{-1}$)", title="(f) split at $\\tau$ = 35 s ($D_l$=0)")
    ax.legend(fontsize=7)
    fig.suptitle("Fig. 9 replica: 40 mm square, Pe = 13")
    return fig


def draw_fig2d(d, m):
    fig, ax = plt.subplots(figsize=(5, 3.4))
    names = ("centre", "boundary", "corner")
    w = 0.25
    for i, r in enumerate(d["ratios"]):
        P, lo, hi = d["P"][i], d["lo"][i], d["hi"][i]
        x = np.arange(3) + (i - 1) * w
        if np.all(np.isnan(P)):
            ax.text(x[1], 0.05, "rod does\nnot fit", ha="center", fontsize=7, rotation=90)
            continue
        ax.bar(x, P, width=w, yerr=[P - lo, hi - P], capsize=2, label=f"$l_r/l$ = {r:g}")
    ax.set_xticks(range(3), names)
    ax.set(ylabel="area-normalised probability of the head", title="Fig. 2(d), model analogue (Pe = 13)", ylim=(0, 1))
    ax.text(2, 0.95, "paper (experiment):\nhead localised at corners", ha="center", va="top", fontsize=7, color="tab:red")
    ax.legend(loc="upper left")
    return fig


def _number(pt, tgt, met):
    m = pt["metrics"].get(tgt, {}).get("metrics", {}).get(met)
    if not m or m["value"] is None:
        return np.nan, np.nan
    return m["value"], (m["se"] if m["se"] is not None else np.nan)


def draw_sensitivity(points: dict, numbers) -> plt.Figure:
    """One panel per number: every variant's value +- 1.96 se, the default as a band, the paper's value."""
    names = ["default"] + [k for k in points if k != "default"]
    n = len(numbers)
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axs = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    x = np.arange(len(names))
    labels = [f"{points[k]['choice'][:22]}: {points[k]['label']}" if k != "default" else "DEFAULT" for k in names]
    for ax, (key, tgt, met, label, paper) in zip(axs.ravel(), numbers):
        vals = np.array([_number(points[k], tgt, met) for k in names])
        v, se = vals[:, 0], vals[:, 1]
        ax.axhspan(v[0] - 1.96 * se[0], v[0] + 1.96 * se[0], color="0.85", lw=0)
        ax.errorbar(x, v, yerr=1.96 * se, fmt="o", ms=3, color="k", ecolor="0.3", lw=0.8)
        if paper is not None:
            ax.axhline(paper, **PAPER_STYLE, label=f"paper {paper:g}")
            ax.legend(loc="best", fontsize=6)
        ax.set_title(label, fontsize=9)
        ax.set_xticks(x, labels, rotation=90, fontsize=5)
    for ax in axs.ravel()[n:]:
        ax.set_visible(False)
    fig.suptitle("Sensitivity: one choice at a time (error bars 95 %, grey band: default)")
    return fig


def draw_sensitivity_dt(points: dict, numbers, dt_default: float) -> plt.Figure:
    """Every number against the time step dt (convergence in dt)."""
    dts = {dt_default: "default"}
    for k, v in points.items():
        if k.startswith("dt") and v["choice"].startswith("time step"):
            dts[float(v["label"])] = k
    order = sorted(dts)
    n = len(numbers)
    cols = 4
    rows = int(np.ceil(n / cols))
    fig, axs = plt.subplots(rows, cols, figsize=(4 * cols, 3 * rows), squeeze=False)
    for ax, (key, tgt, met, label, paper) in zip(axs.ravel(), numbers):
        vals = np.array([_number(points[dts[d]], tgt, met) for d in order])
        ax.errorbar(order, vals[:, 0], yerr=1.96 * vals[:, 1], fmt="o-", ms=3, color="k")
        ax.axvline(dt_default, color="tab:blue", ls=":", lw=1)
        if paper is not None:
            ax.axhline(paper, **PAPER_STYLE)
        ax.set(xscale="log", xlabel="time step dt (s)", title=label)
    for ax in axs.ravel()[n:]:
        ax.set_visible(False)
    fig.suptitle("Convergence in dt (dotted: default dt; dashed red: paper)")
    return fig


DRAW = {name[5:]: f for name, f in list(globals().items()) if name.startswith("draw_") and not name.startswith("draw_sensitivity")}


def draw(target: str, data: dict, metrics: dict):
    if target not in DRAW:
        raise ValueError(f"target: got {target!r}, allowed: {sorted(DRAW)}")
    return DRAW[target](data, metrics)


def provenance(target: str, metrics: dict) -> dict:
    seeds = metrics.get("seeds", [])
    return {
        "target": target,
        "git_commit": metrics.get("git_commit", "unknown"),
        "config_hash": metrics.get("config_hash", "unknown"),
        "seeds": json.dumps([[s["experiment"], s["shard"], s["entropy"], s["spawn_key"]] for s in seeds]),
    }


def save(fig, png: str, pdf: str, target: str, metrics: dict) -> None:
    """Write PNG and PDF with provenance metadata (PNG text chunks; PDF Subject and Keywords)."""
    prov = provenance(target, metrics)
    png_meta = {"Title": f"replicate {target}", **{k.replace("_", " ").title(): v for k, v in prov.items()}}
    pdf_meta = {"Title": f"replicate {target}", "Subject": f"Kapadia & Kudrolli replica {target}; commit {prov['git_commit']}; config {prov['config_hash']}",
                "Keywords": "; ".join(f"{k}={v}" for k, v in prov.items())}
    simio.atomic_write(png, lambda tmp: fig.savefig(tmp, format="png", metadata=png_meta))
    simio.atomic_write(pdf, lambda tmp: fig.savefig(tmp, format="pdf", metadata=pdf_meta))
    plt.close(fig)
