"""Thin adapter: every scored reading -> table, figures, summary and the best reading as a protocol."""
import csv
import io
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

from replicate import paper, plotting, provenance, readings, simio  # noqa: E402

plt.style.use(os.path.join(os.path.dirname(__file__), "matplotlibrc"))
cfg = snakemake.params.cfg
rc = cfg["readings"]
calib, valid = readings.claims(rc)
screened = [r for p in snakemake.input.points for r in json.load(open(p))]
refined = [r for p in snakemake.input.refined for r in json.load(open(p))]
order = lambda rows: sorted(rows, key=lambda r: (r["score"]["calibration"], r["score"]["validation"]))  # noqa: E731
screened, refined = order(screened), order(refined)

# table: every evaluated reading, screening and refinement
md = ["# Every evaluated reading", "", f"Calibration claims: {', '.join(c['id'] for c in calib)}; held out: {len(valid)} claims. "
      "Each cell right of the scores is that claim's z = (ours - paper) / sqrt(tolerance^2 + se^2).", "",
      "## Refined leaders (more rods, fresh random streams)", "", readings.table_markdown(refined, calib, valid),
      "## Screening", "", readings.table_markdown(screened, calib, valid)]
simio.save_text(snakemake.output.table, "\n".join(md))
buf = io.StringIO()
ids = [c["id"] for c in calib + valid]
w = csv.writer(buf)
w.writerow(["stage", "reading", "dt_s", "sliding", "wall_rule", "length_bounds", "dt_follows_length", "sample_interval_s", "min_exit_s", "d_c_mm", "tau_fit", "psi_fit", "calibration",
            "validation", "validation_n"] + [f"z[{i}]" for i in ids])
for stage, rows in (("refined", refined), ("screening", screened)):
    for r in rows:
        s, a, sc = r["simulation"], r["analysis"], r["score"]
        w.writerow([stage, r["reading"], s["dt_s"], s["sliding"], s["wall_rule"], s.get("length_bounds"), s.get("dt_follows_length"), a["sample_interval_s"], a["min_exit_s"], a["d_c_mm"], a["tau_fit"],
                    a["psi_fit"], sc["calibration"], sc["validation"], sc["validation_n"]] + [sc["z"].get(i, "") for i in ids])
simio.save_text(snakemake.output.csv, buf.getvalue())

# figure: calibration score against each dimension; the leaders' <tau>(Pe) against Fig. 5
fig, axs = plt.subplots(2, 4, figsize=(15, 7))
dims = [("dt (s)", lambda r: r["simulation"]["dt_s"], "log"), ("sampling interval (s)", lambda r: r["analysis"]["sample_interval_s"], "log"),
        ("min exit m (s)", lambda r: r["analysis"]["min_exit_s"], "linear"), ("d_c (mm)", lambda r: r["analysis"]["d_c_mm"], "linear"),
        ("sliding", lambda r: ["slide_excess", "slide_all", "project"].index(r["simulation"]["sliding"]), "linear"),
        ("wall rule", lambda r: ["excess", "zero_normal"].index(r["simulation"]["wall_rule"]), "linear")]
for ax, (lab, f, scale) in zip(axs.ravel(), dims):
    ax.scatter([f(r) for r in screened], [r["score"]["calibration"] for r in screened], s=10, c="0.4", label="screening")
    ax.scatter([f(r) for r in refined], [r["score"]["calibration"] for r in refined], s=30, marker="*", c="tab:red", label="refined")
    ax.set(xscale=scale, yscale="log", xlabel=lab, ylabel="calibration sum of z$^2$")
    if lab == "sliding":
        ax.set_xticks([0, 1, 2], ["excess", "all", "project"])
    if lab == "wall rule":
        ax.set_xticks([0, 1], ["excess", "zero_normal"])
axs[0, 0].legend(loc="lower left", fontsize=7)
ax = axs[1, 2]
tau, pm = paper.value("E_tau_mean"), paper.spread("E_tau_mean")
ax.axhspan(tau - pm, tau + pm, **plotting.BAND, label=f"paper (experiment) {tau:g} $\\pm$ {pm:g} s")
ax.axvline(paper.value("S_pe_at_37s"), color="tab:red", ls=":", lw=1, label="paper: match at Pe $\\approx$ 13")
for r in refined[:4]:
    pes = sorted(float(p) for p in r["tau_of_pe"])
    vals = [r["tau_of_pe"][f"{p:g}"] for p in pes]
    ax.errorbar(pes, [v["value"] if v else float("nan") for v in vals], yerr=[1.96 * (v["se"] or 0) if v else 0 for v in vals], fmt="o-", ms=3,
                label=f"{r['reading']} (dt {r['simulation']['dt_s']:g} s)")
ax.set(xscale="log", yscale="log", xlabel="Pe", ylabel=r"$\langle\tau\rangle$ (s)", title="leaders vs Fig. 5")
pes = rc["runs"]["Pe"]
ax.set_xticks(pes, [f"{p:g}" for p in pes])
ax.minorticks_off()
ax.legend(fontsize=6, loc="upper left", framealpha=0.9)
ax = axs[1, 3]
ax.scatter([r["score"]["calibration"] for r in screened], [r["score"]["validation"] for r in screened], s=10, c="0.4")
ax.scatter([r["score"]["calibration"] for r in refined], [r["score"]["validation"] for r in refined], s=30, marker="*", c="tab:red")
ax.set(xscale="log", yscale="log", xlabel="calibration sum of z$^2$", ylabel="validation sum of z$^2$", title="held-out claims")
fig.suptitle("Readings of the paper: a Sobol search over its open choices (lower is closer to the paper)")
meta = {"target": "readings", "git_commit": provenance.git_commit(), "config_hash": provenance.digest(cfg),
        "seeds": [s for r in refined for s in r["seeds"]]}
plotting.save(fig, snakemake.output.png, snakemake.output.pdf, "readings", meta)

# summary
best = refined[0] if refined else screened[0]
n_all = refined + screened
never = [c["id"] for c in calib + valid if not any(r["score"]["verdicts"].get(c["id"]) == "reproduced" for r in n_all)]
lines = ["# Which reading of the paper reproduces the paper?", "",
         f"{len(screened)} readings screened ({rc['design']['n_simulation']} simulation points x {rc['design']['n_analysis']} analysis points), "
         f"the {len(refined)} best re-run with {rc['refine']['factor']}x the rods and fresh random streams.", "",
         "## The best readings (refined)", "", "| reading | dt (s) | v_r dt / l_r | sliding | wall rule | sampling (s) | min exit (s) | d_c (mm) | "
         "calibration sum z^2 | validation sum z^2 | <tau>(Pe 13) (s) | Pe at 37 s | held-out reproduced |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
v_r, l_r = cfg["model"]["v_r_mm_s"], cfg["model"]["l_r_mm"]
for r in refined:
    s, a, sc, num = r["simulation"], r["analysis"], r["score"], r["numbers"]
    ok = [c["id"] for c in valid if sc["verdicts"].get(c["id"]) == "reproduced"]
    t13 = num.get("tau13") or {}
    p37 = num.get("pe37") or {}
    fmt = lambda m: f"{m['value']:.3g} +- {1.96 * m['se']:.2g}" if m and m.get("value") is not None and m.get("se") is not None else "n/a"  # noqa: E731
    lines.append(f"| {r['reading']} (screened as {r.get('screened_as', '')}) | {s['dt_s']:g} | {v_r * s['dt_s'] / l_r:.3g} | {s['sliding']} | "
                 f"{s['wall_rule']} | {a['sample_interval_s']:g} | {a['min_exit_s']:.2f} | {a['d_c_mm']:.2f} | {sc['calibration']:.3g} | "
                 f"{sc['validation']:.3g} | {fmt(t13)} | {fmt(p37)} | {len(ok)} of {len(valid)}: {', '.join(ok) or 'none'} |")
sep = [abs(refined[i]["score"]["calibration"] - refined[i + 1]["score"]["calibration"]) for i in range(len(refined) - 1)]
calibrated = [r for r in screened if r["score"]["calibration"] <= len(calib)]  # every calibration claim within about 1 z
lines += ["", "## Claims that no evaluated reading reproduces", "", ", ".join(never) if never else "none", "",
          "## Is the best reading physically plausible?", "",
          f"The best reading steps dt = {best['simulation']['dt_s']:g} s: the rod moves v_r dt = {v_r * best['simulation']['dt_s']:.3g} mm "
          f"= {v_r * best['simulation']['dt_s'] / l_r:.2g} l_r per step, {best['simulation']['dt_s'] / 0.005:.0f} times the step at which "
          "our numbers are converged to a few per cent (dt = 0.005 s, config.yaml). "
          + ("At such a step the wall rule acts on moves that are a sizeable fraction of the rod, and what it does per step, not the "
             "model's equations, sets the numbers: a match that needs it is a numerical artefact of the discretisation, not the paper's model."
             if best["simulation"]["dt_s"] > 0.05 else "That is a fine step: the match does not come from the discretisation of the dynamics.")
          + f" Its analysis reads the record every {best['analysis']['sample_interval_s']:g} s and ends a stay only at an exit longer than "
          f"{best['analysis']['min_exit_s']:.2g} s: with those, the stays counted are not the model's single visits to a corner.",
          "", "Separation of the refined leaders' calibration scores (consecutive differences): "
          + (", ".join(f"{x:.3g}" for x in sep) if sep else "one leader only") + ". Scores are sums of z^2 with 2 calibration claims: "
          "a difference below ~2 is within the statistical noise of the refined runs"
          + (", so the refined leaders are NOT separated by the calibration: which of them is 'best' is chance, and the held-out "
             "claims (validation score) are what distinguishes them." if sep and max(sep) < 2 else "."), "",
          f"{len(calibrated)} of {len(screened)} screened readings meet both calibration claims to within about one z "
          "(calibration sum z^2 <= 2): the paper's two calibration numbers do not single out a reading.", "",
          "## Held-out claims across the calibrated readings", "", "| claim | reproduced by (of the calibrated screened readings) |", "|---|---|"]
for c in valid:
    k = sum(r["score"]["verdicts"].get(c["id"]) == "reproduced" for r in calibrated)
    lines.append(f"| {c['id']} | {k} of {len(calibrated)} |")
lines += ["",
          "The best reading as a protocol overlay: results/readings/best_reading.yaml (copy it to protocols/ to add it as a scorecard column)."]
simio.save_text(snakemake.output.summary, "\n".join(lines) + "\n")
prot = readings.as_protocol(best)
header = (f"# Best reading of the readings search: {best['reading']} (calibration sum z^2 = {best['score']['calibration']:.3g}).\n"
          "# Found by: snakemake --cores 2 readings   (config.yaml readings: section; commit " + provenance.git_commit() + ")\n")
simio.save_text(snakemake.output.best, header + yaml.safe_dump(prot, sort_keys=True))
with open(snakemake.log[0], "w") as log:
    print(f"{len(screened)} screened, {len(refined)} refined; best {best['reading']}", file=log)
