"""Sensitivity study: how far each unstated choice moves the paper's key numbers.

One *variant* changes one choice (a model key: new runs; or an analysis key:
the default runs re-analysed).  For each variant :func:`point` measures the same
numbers with the same code as the figure targets (the ``measure`` of
replicate.figures.fig5, fig9, fig4e and fig8, its runs given by role), so a
protocol's numbers can be put beside the default in the scorecard.
:func:`summarise` compares every variant with the default: effect, its
standard error sqrt(se_v^2 + se_default^2) (conservative where the two share
runs), z = effect / se, and "not significant" below 3 se.
"""
from __future__ import annotations

import math

from . import evaluation
from .seeds import shard_seed


def config_errors(cfg: dict) -> list[str]:
    """What the schema cannot say of ``sensitivity:``: the circle's se needs at least two rods."""
    s = cfg["sensitivity"]
    if s["circle_n_shards"] * s["circle_lanes"] < 2:
        return [
            f"config key sensitivity.circle_lanes: got circle_n_shards={s['circle_n_shards']} x "
            f"circle_lanes={s['circle_lanes']} rods, "
            "allowed: at least 2 rods (the circle's mean |psi_b| takes its se from the spread over rods)"
        ]
    return []


#: (key, target, metric, label, id of the paper's claim in workflow/paper_values.yaml)
NUMBERS = [
    ("tau13", "fig5", "mean_tau_Pe13", r"$\langle\tau\rangle$ at Pe = 13 (s)", "S_tau_pe13"),
    # the study's own mini sweep (sensitivity.Pe, fewer rods): not fig5's Pe sweep, so its default differs from fig5's
    # value
    ("pe37", "fig5", "Pe_at_tau37", r"Pe at $\langle\tau\rangle$ = 37 s (the study's mini Pe sweep)", "S_pe_at_37s"),
    ("tau_a", "fig9", "tau_a_Dl0", r"$\tau_a$ ($D_l$=0) (s)", "S_tau_a_dl0"),
    ("tau_b", "fig9", "tau_b_Dl0", r"$\tau_b$ ($D_l$=0) (s)", "S_tau_b_dl0"),
    (
        "tau_a_binned",
        "fig9",
        "tau_a_loglinear_Dl0",
        r"$\tau_a$ by log-linear fit of binned P($\tau$) (s)",
        "S_tau_a_dl0",
    ),
    (
        "tau_b_binned",
        "fig9",
        "tau_b_loglinear_Dl0",
        r"$\tau_b$ by log-linear fit of binned P($\tau$) (s)",
        "S_tau_b_dl0",
    ),
    ("psic_mean", "fig9", "psi_c_mean_Dl0", r"mean $\psi_c$ ($D_l$=0) (rad)", "S_psic_mean_dl0"),
    ("psic_sd", "fig9", "psi_c_sd_Dl0", r"sd $\psi_c$ ($D_l$=0) (rad)", "S_psic_sd_dl0"),
    (
        "psic_sd_binned",
        "fig9",
        "psi_c_sd_lsq_Dl0",
        r"sd $\psi_c$ by least-squares fit of the histogram (rad)",
        "S_psic_sd_dl0",
    ),
    ("psic_mean_dl", "fig9", "psi_c_mean_Dl3.6", r"mean $\psi_c$ ($D_l$=3.6) (rad)", "S_psic_mean_dl36"),
    ("psic_sd_dl", "fig9", "psi_c_sd_Dl3.6", r"sd $\psi_c$ ($D_l$=3.6) (rad)", "S_psic_sd_dl36"),
    ("short_mu1", "fig9", "short_mu1", r"short stays $\mu_1$ (rad)", "S_short_mu1"),
    ("short_mu2", "fig9", "short_mu2", r"short stays $\mu_2$ (rad)", "S_short_mu2"),
    ("long_mean", "fig9", "long_mean", r"long stays mean (rad)", "S_long_mean"),
    ("long_sd", "fig9", "long_sd", r"long stays sd (rad)", "S_long_sd"),
    ("circle", "fig4e", "mean_abs_psi_b_R20", r"circle mean $|\psi_b|$ (rad)", "S_circle_mean_psi_b"),
]
Z_SIGNIFICANT = 3.0


def point(name: str, variant: dict, roles: dict, specs: dict, analyses: dict) -> dict:
    """Numbers of one variant.

    roles:  {"main": exp, "sweep": [exp, ...] (optional), "dl": exp, "circle": exp}
    specs:  experiment name -> spec;  analyses: experiment name -> its analysis under the variant's
    analysis choices (results/analysis/<akey>.npz, made by the workflow's analysis rules)
    """
    an = evaluation.study_analysis(variant["analysis"])
    used: set = set()

    def analysis_of(exp):
        used.add(exp)
        return analyses[exp]

    out = {}
    sweep = roles.get("sweep") or [roles["main"]]
    m5 = evaluation.calibration(an, variant["levels_s"], sweep, specs, [analysis_of(e) for e in sweep])
    if "sweep" not in roles:
        m5 = {k: v for k, v in m5.items() if not k.startswith("Pe_at")}
    out["fig5"] = {"metrics": m5}
    runs = {"rigid": roles["main"], "fluct": roles["dl"]}
    corners = evaluation.corner_claims(an, variant["model"], runs, specs, {r: analysis_of(e) for r, e in runs.items()})
    out["fig9"] = {"metrics": corners["fig9"]}
    out["fig8"] = {"metrics": corners["fig8"]}
    c = roles["circle"]
    out["fig4e"] = {"metrics": evaluation.circle_claims(variant["model"], c, specs[c], analysis_of(c))}
    seeds = []
    for e in sorted(used):
        for k in range(specs[e]["n_shards"]):
            ss = shard_seed(specs[e], k)
            seeds.append({"experiment": e, "shard": k, "entropy": int(ss.entropy), "spawn_key": list(ss.spawn_key)})
    return {
        "variant": name,
        "choice": variant["choice"],
        "label": variant["label"],
        "overlay": variant["overlay"],
        "metrics": out,
        "experiments": sorted(used),
        "seeds": seeds,
    }


def point_metric(pt, target, metric):
    return pt["metrics"].get(target, {}).get("metrics", {}).get(metric)


def summarise(points: dict, default: str = "default") -> dict:
    """Effects of every variant on every number, relative to ``default``, and a ranking of choices."""
    d = points[default]
    rows = []
    for name, pt in points.items():
        if name == default:
            continue
        for key, tgt, met, label, paper in NUMBERS:
            mv, md = point_metric(pt, tgt, met), point_metric(d, tgt, met)
            if not mv or not md or mv["value"] is None or md["value"] is None:
                rows.append(
                    {
                        "variant": name,
                        "choice": pt["choice"],
                        "label": pt["label"],
                        "number": key,
                        "value": mv["value"] if mv else None,
                        "default": md["value"] if md else None,
                        "effect": None,
                        "se": None,
                        "z": None,
                        "significant": None,
                        "note": (mv or {}).get("method", "not measured") if mv else "not measured",
                    }
                )
                continue
            se_v, se_d = mv["se"], md["se"]
            se = math.sqrt((se_v or 0) ** 2 + (se_d or 0) ** 2) if se_v is not None and se_d is not None else None
            eff = mv["value"] - md["value"]
            z = eff / se if se else None
            rows.append(
                {
                    "variant": name,
                    "choice": pt["choice"],
                    "label": pt["label"],
                    "number": key,
                    "value": mv["value"],
                    "default": md["value"],
                    "effect": eff,
                    "se": se,
                    "z": z,
                    "significant": (abs(z) >= Z_SIGNIFICANT) if z is not None else None,
                    "note": "",
                }
            )
    ranking = {}
    for r in rows:
        if r["z"] is None:
            continue
        c = ranking.setdefault(
            r["choice"], {"choice": r["choice"], "max_abs_z": 0.0, "numbers_moved": set(), "largest": None}
        )
        if abs(r["z"]) > c["max_abs_z"]:
            c["max_abs_z"] = abs(r["z"])
            c["largest"] = f"{r['number']} by {r['effect']:+.3g} ({r['label']})"
        if r["significant"]:
            c["numbers_moved"].add(r["number"])
    rank = sorted(ranking.values(), key=lambda c: -c["max_abs_z"])
    for c in rank:
        c["numbers_moved"] = sorted(c["numbers_moved"])
    return {"rows": rows, "ranking": rank}


def dt_convergence(points: dict, dt_default: float, finest: str) -> list[dict]:
    """For every number: the default dt against the finest dt, in standard errors."""
    out = []
    d, f = points["default"], points.get(finest)
    if f is None:
        return out
    for key, tgt, met, label, paper in NUMBERS:
        md, mf = point_metric(d, tgt, met), point_metric(f, tgt, met)
        if not md or not mf or md["value"] is None or mf["value"] is None or md["se"] is None or mf["se"] is None:
            out.append({"number": key, "converged": None, "note": "not measured"})
            continue
        se = math.sqrt(md["se"] ** 2 + mf["se"] ** 2)
        z = (md["value"] - mf["value"]) / se if se else 0.0
        out.append(
            {
                "number": key,
                "default": md["value"],
                "finest": mf["value"],
                "difference": md["value"] - mf["value"],
                "se": se,
                "z": z,
                "converged": abs(z) <= 2.0,
            }
        )
    return out


def ranking_markdown(summary: dict, conv: list[dict], finest_label: str) -> str:
    lines = [
        "# Sensitivity of the paper's numbers to the choices it leaves open",
        "",
        "Effects relative to the default protocol; se = sqrt(se_variant^2 + se_default^2); |z| "
        f"< {Z_SIGNIFICANT:g} is labelled not significant.",
        "",
        "## Ranking of the choices (largest |effect| / se over all numbers)",
        "",
        "| choice | max abs(z) | numbers moved (abs(z) >= 3) | largest effect |",
        "|---|---|---|---|",
    ]
    for c in summary["ranking"]:
        lines.append(
            f"| {c['choice']} | {c['max_abs_z']:.1f} | {', '.join(c['numbers_moved']) or 'none'} | {c['largest']} |"
        )
    lines += [
        "",
        f"## Convergence in dt: default against dt = {finest_label} s",
        "",
        "| number | default | finest dt | difference | se | z | within 2 se |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in conv:
        if r.get("converged") is None:
            lines.append(f"| {r['number']} | | | | | | not measured |")
        else:
            lines.append(
                f"| {r['number']} | {r['default']:.4g} | {r['finest']:.4g} | {r['difference']:+.3g} | {r['se']:.2g} | "
                f"{r['z']:+.1f} | {'yes' if r['converged'] else 'NO'} |"
            )
    lines += [
        "",
        "## Every effect",
        "",
        "| choice | value | number | ours | default | effect | se | z | significant |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in summary["rows"]:
        if r["effect"] is None:
            lines.append(f"| {r['choice']} | {r['label']} | {r['number']} | | | | | | {r['note']} |")
        else:
            z = f"{r['z']:+.1f}" if r["z"] is not None else ""
            sig = ("no interval (fewer than 16 units)" if r["se"] is None
                   else "yes" if r["significant"] else "not significant")
            se = f"{r['se']:.2g}" if r["se"] is not None else ""
            lines.append(
                f"| {r['choice']} | {r['label']} | {r['number']} | {r['value']:.4g} | {r['default']:.4g} | "
                f"{r['effect']:+.3g} | {se} | {z} | {sig} |"
            )
    return "\n".join(lines) + "\n"
