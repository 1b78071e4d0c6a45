"""The drawing toolbox the figure modules share: the paper's line style, chamber outlines,
trajectories, and saving with provenance (PNG text chunks; PDF Subject and Keywords).

Each figure's own drawing is its module's ``draw`` (``replicate.figures``).  Style lives in
``workflow/scripts/matplotlibrc``.  The paper's reference values are drawn in and labelled "paper".
"""
from __future__ import annotations

import json
from pathlib import Path

import matplotlib
import numpy as np

from . import simio

#: how the paper's reference values are drawn
PAPER_STYLE = dict(color="tab:red", ls="--", lw=1.2)
BAND = dict(color="tab:red", alpha=0.15, lw=0)


def pyplot():
    """matplotlib.pyplot on the non-interactive Agg backend (imported when a figure is drawn)."""
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def value(metrics: dict, name: str):
    """The value of metric ``name`` (None where it is missing or not finite)."""
    return metrics["metrics"].get(name, {}).get("value")


def run_pe(metrics: dict) -> str:
    """"Pe = 13": the Pe of the first run the metrics' conditions name (what the run had, not the
    paper's), or '' where none says."""
    runs = [r for rs in (metrics.get("conditions") or {}).values() for r in rs or [] if r and r.get("Pe") is not None]
    return f"Pe = {runs[0]['Pe']:g}" if runs else ""


def chamber_outline(ax, side=None, R=None):
    if R is not None:
        ph = np.linspace(0, 2 * np.pi, 300)
        ax.plot(R * np.cos(ph), R * np.sin(ph), "k-", lw=1.5)
    else:
        ax.plot([0, side, side, 0, 0], [0, 0, side, side, 0], "k-", lw=1.5)
    ax.set_aspect("equal")
    ax.set(xlabel="$x$ (mm)", ylabel="$y$ (mm)")


def trajectory(ax, head, centre, tail):
    ax.plot(head[:, 0], head[:, 1], color="tab:blue", lw=0.6, label="head")
    ax.plot(centre[:, 0], centre[:, 1], color="tab:red", lw=0.6, label="centre")
    ax.plot(tail[:, 0], tail[:, 1], color="tab:green", lw=0.6, label="tail")


def gauss(x, mu, sd):
    """Normal density (for drawing fitted and the paper's Gaussians)."""
    return np.exp(-0.5 * ((x - mu) / sd) ** 2) / (sd * np.sqrt(2 * np.pi))


def provenance(target: str, metrics: dict) -> dict:
    seeds = metrics.get("seeds", [])
    return {
        "target": target,
        "git_commit": metrics.get("git_commit", "unknown"),
        "config_hash": metrics.get("config_hash", "unknown"),
        "seeds": json.dumps([[s["experiment"], s["shard"], s["entropy"], s["spawn_key"]] for s in seeds]),
    }


def scenario_of(path: str) -> str | None:
    """The scenario whose folder ``path`` lies in (results/scenarios/NAME/...), None under results/ itself."""
    parts = Path(path).parts
    for i, p in enumerate(parts[:-1]):
        if p == "scenarios" and i + 1 < len(parts) - 1:
            return parts[i + 1]
    return None


def mark_scenario(fig, name: str | None) -> None:
    """A scenario's figure says so in its title (issue 52: results/scenarios/dc25/figures/fig5.png had the
    default's title): '[scenario NAME]' after the figure's own title."""
    if not name:
        return
    title = fig._suptitle.get_text() if getattr(fig, "_suptitle", None) is not None else ""
    fig.suptitle(f"{title}  [scenario {name}]" if title else f"[scenario {name}]")


def save(fig, png: str, pdf: str, target: str, metrics: dict) -> None:
    """Write PNG and PDF with provenance metadata (PNG text chunks; PDF Subject and Keywords)."""
    prov = provenance(target, metrics)
    png_meta = {"Title": f"replicate {target}", **{k.replace("_", " ").title(): v for k, v in prov.items()}}
    pdf_meta = {
        "Title": f"replicate {target}",
        "Subject": f"Kapadia & Kudrolli replica {target}; commit {prov['git_commit']}; config {prov['config_hash']}",
        "Keywords": "; ".join(f"{k}={v}" for k, v in prov.items()),
    }
    simio.atomic_write(png, lambda tmp: fig.savefig(tmp, format="png", metadata=png_meta))
    simio.atomic_write(pdf, lambda tmp: fig.savefig(tmp, format="pdf", metadata=pdf_meta))
    pyplot().close(fig)
