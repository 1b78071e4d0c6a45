"""Helpers the report notebooks use to load and show results (no computation of results here)."""
from __future__ import annotations

import html
import json
from pathlib import Path

import pandas as pd

SECTION_TITLES = {
    "kinematics": "Boundary alignment: the kinematic model and the SPR at the wall (Figs. 3, 4)",
    "diffusion": "Rod dynamics with diffusion: Pe sweep, trajectories, spatial distribution (Figs. 2(d), 5, 6, 7)",
    "corners": "Length fluctuations and corner trapping (Figs. 8, 9)",
}


def load_metrics(results_dir, targets) -> dict:
    out = {}
    for t in targets:
        with open(Path(results_dir) / "metrics" / f"{t}.json") as fh:
            out[t] = json.load(fh)
    return out


def metrics_table(metrics: dict) -> pd.DataFrame:
    rows = []
    for t, m in metrics.items():
        for name, v in m["metrics"].items():
            rows.append({"target": t, "metric": name, "value": v["value"], "ci_low": v["ci_low"], "ci_high": v["ci_high"],
                         "se": v["se"], "n": v["n"], "unit": v["unit"], "what": v["description"]})
    return pd.DataFrame(rows)


def claims_table(results_dir, targets) -> pd.DataFrame:
    df = pd.read_csv(Path(results_dir) / "scorecard.csv")
    cols = ["id", "description", "paper", "value", "ci_low", "ci_high", "n", "tolerance", "verdict", "target"]
    return df[df["target"].isin(list(targets))][cols].reset_index(drop=True)


def verdict_sentence(claims: pd.DataFrame) -> str:
    c = claims["verdict"].value_counts()
    return (f"Of the {len(claims)} claims in this section, {c.get('reproduced', 0)} are reproduced, "
            f"{c.get('not reproduced', 0)} are not, and {c.get('not comparable', 0)} are qualitative or not comparable.")


def figure(results_dir, target):
    from IPython.display import Image

    return Image(filename=str(Path(results_dir) / "figures" / f"{target}.png"))


def index_html(sections: dict, scorecard_md: str) -> str:
    """A static page linking every report, figure and the scorecard."""
    md = Path(scorecard_md).read_text()
    summary = next((ln for ln in md.splitlines() if ln.endswith("(default protocol).")), "")
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>replicate: Kapadia &amp; Kudrolli</title></head><body>",
             "<h1>Replication of Kapadia &amp; Kudrolli, SPR simulations</h1>",
             f"<p>{html.escape(summary).replace('**', '')}</p>",
             "<p><a href='../scorecard.md'>scorecard (markdown)</a> · <a href='../scorecard.csv'>scorecard (CSV)</a></p>",
             "<h2>Reports</h2><ul>"]
    for s, targets in sections.items():
        figs = " ".join(f"<a href='../figures/{t}.png'>{t}</a> (<a href='../figures/{t}.pdf'>pdf</a>, <a href='../metrics/{t}.json'>metrics</a>)" for t in targets)
        parts.append(f"<li><a href='{s}.html'>{html.escape(SECTION_TITLES.get(s, s))}</a><br>{figs}</li>")
    parts.append("</ul></body></html>")
    return "\n".join(parts) + "\n"


def sensitivity_summary(results_dir) -> dict:
    with open(Path(results_dir) / "metrics" / "sensitivity.json") as fh:
        return json.load(fh)


def variants_reaching(sens: dict, number: str, paper: float, tol: float) -> pd.DataFrame:
    """Variants whose value of ``number`` lies within ``tol`` of the paper's value (one choice each)."""
    rows = []
    for k, v in sens["points"].items():
        m = v["numbers"].get(number)
        if m and m["value"] is not None:
            rows.append({"variant": k, "choice": v["choice"], "value": v["label"], number: m["value"], "ci_low": m["ci_low"], "ci_high": m["ci_high"],
                         "within": abs(m["value"] - paper) <= tol})
    df = pd.DataFrame(rows)
    return df.sort_values(number).reset_index(drop=True) if len(df) else df


def scorecard_protocols(results_dir) -> pd.DataFrame:
    df = pd.read_csv(Path(results_dir) / "scorecard.csv")
    cols = ["id", "paper", "value", "verdict"] + [c for c in df.columns if c.startswith("value[") or c.startswith("verdict[")]
    return df[cols]
