"""Helpers the report notebooks use to load and show results (no computation of results here)."""
from __future__ import annotations

import html
import json
import math
import re
from pathlib import Path

import pandas as pd

from . import figures
from .scorecard import BEYOND_HEADER

SECTION_TITLES = {
    "kinematics": "Boundary alignment: the kinematic model and the SPR at the wall (Figs. 3, 4)",
    "diffusion": "Rod dynamics with diffusion: Pe sweep, trajectories, spatial distribution (Figs. 2(d), 5, 6, 7)",
    "corners": "Length fluctuations and corner trapping (Figs. 8, 9), the polygon, and beyond the paper: "
               "the corner's angle",
    "movies": "Movies S4-S6: the SPR model in the circle, the square and the polygon",
    "sensitivity": "Sensitivity study: the paper's key numbers under each open choice, "
                   "the time step's convergence and the readings search",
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
            rows.append(
                {
                    "target": t,
                    "metric": name,
                    "value": v["value"],
                    "ci_low": v["ci_low"],
                    "ci_high": v["ci_high"],
                    "se": v["se"],
                    "n": v["n"],
                    "unit": v["unit"],
                    "what": v["description"],
                }
            )
    return pd.DataFrame(rows)


def claims_table(results_dir, targets) -> pd.DataFrame:
    df = pd.read_csv(Path(results_dir) / "scorecard.csv")
    cols = ["id", "description", "paper", "value", "ci_low", "ci_high", "n", "unit", "tolerance", "verdict", "target"]
    return df[df["target"].isin(list(targets))][cols].reset_index(drop=True)


def verdict_sentence(claims: pd.DataFrame) -> str:
    c = claims["verdict"].value_counts()

    def are(n: int) -> str:
        return f"{n} is" if n == 1 else f"{n} are"

    return (
        f"Of the {len(claims)} claims in this section "
        "(checks of the model's law and of symmetry included; "
        f"the scorecard's headline counts simulation results only), {are(c.get('reproduced', 0))} reproduced, "
        f"{c.get('inconclusive', 0)} inconclusive, {c.get('not reproduced', 0)} not reproduced, "
        f"and {are(c.get('not comparable', 0))} qualitative or not comparable."
    )


def figure(results_dir, target):
    from IPython.display import Image

    return Image(filename=str(Path(results_dir) / "figures" / f"{target}.png"))


VERDICT_COLOURS = {"reproduced": "#d9f2d9", "not reproduced": "#f8d7d7", "inconclusive": "#fdf1c7",
                   "not comparable": "#eeeeee"}


def _cell(x) -> str:
    if x is None or (isinstance(x, float) and x != x):
        return ""
    if isinstance(x, float):
        return f"{x:.4g}"
    return html.escape(str(x))


def _decimals(low, high) -> int | None:
    """Decimals that resolve a 95 % CI [low, high] to two significant digits of its width (None if
    there is no finite, positive width)."""
    import math

    try:
        w = float(high) - float(low)
    except (TypeError, ValueError):
        return None
    if not (math.isfinite(w) and w > 0):
        return None
    return int(min(8, max(0, 1 - math.floor(math.log10(w)))))


def number(x, decimals: int | None = None) -> str:
    """A table cell: '' where missing (None, NaN), an integer as an integer, a float with
    ``decimals`` decimals where its CI gives them, else 4 significant digits."""
    import math

    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "" if x is None or x != x else str(x)
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int) or (isinstance(x, float) and x.is_integer() and abs(x) < 1e15 and decimals in (None, 0)):
        return str(int(x))
    if isinstance(x, float):
        return f"{x:.{decimals}f}" if decimals is not None else f"{x:.4g}"
    return str(x)


#: columns formatted by the row's CI (value, its CI and its se)
CI_COLUMNS = ("value", "ci_low", "ci_high", "se")


#: a table longer than this many rows is folded (``<details>``), its size in the summary line
FOLD_ROWS = 40


def _align(x) -> str:
    """A cell's alignment: numbers to the right (their digits line up), text to the left."""
    return "right" if isinstance(x, (int, float)) and not isinstance(x, bool) else "left"


def html_table(df: pd.DataFrame, what: str = "rows"):
    """The whole table as HTML (an IPython ``HTML``): every row and column, no cell cut, numbers as
    :func:`number` writes them (a row with a 95 % CI gets the decimals its width needs), right-aligned,
    text left-aligned (the notebook's page style right-aligns every cell: each cell says its own).  A
    table of more than :data:`FOLD_ROWS` rows is folded, its summary saying how many ``what`` it holds."""
    from IPython.display import HTML

    cols = list(df.columns)
    head = "".join(f"<th style='text-align:left'>{html.escape(str(c))}</th>" for c in cols)
    out = [f"<table class='numbers'><thead><tr>{head}</tr></thead><tbody>"]
    for r in df.to_dict("records"):
        dec = _decimals(r.get("ci_low"), r.get("ci_high")) if "ci_low" in r else None
        cells = [(html.escape(number(r[c], dec if c in CI_COLUMNS else None)), _align(r[c])) for c in cols]
        out.append("<tr>" + "".join(f"<td style='text-align:{a}'>{c}</td>" for c, a in cells) + "</tr>")
    out.append("</tbody></table>")
    if len(df) > FOLD_ROWS:
        out = [f"<details><summary>{len(df)} {html.escape(what)} (click to unfold)</summary>"] + out + ["</details>"]
    return HTML("\n".join(out))


def markdown_html(md: str):
    """Markdown as HTML (an IPython ``HTML``): pipe tables as tables, headings, list items and
    paragraphs, with **bold** and *italic*; for the pages' generated Markdown (the sensitivity
    ranking), so that no page shows a raw table."""
    from IPython.display import HTML

    out, table = [], []

    def flush():
        if table:
            rows = [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in table if not set(ln) <= set("|-: ")]
            head = "".join(f"<th>{_md_inline(c)}</th>" for c in rows[0])
            body = "".join("<tr>" + "".join(f"<td>{_md_inline(c)}</td>" for c in r) + "</tr>" for r in rows[1:])
            out.append(f"<table class='numbers'><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
            table.clear()

    for ln in md.splitlines():
        if ln.lstrip().startswith("|"):
            table.append(ln)
            continue
        flush()
        if ln.startswith("#"):
            level = min(6, len(ln) - len(ln.lstrip("#")))
            out.append(f"<h{level}>{_md_inline(ln.lstrip('#').strip())}</h{level}>")
        elif ln.lstrip().startswith(("- ", "* ")):
            out.append(f"<ul><li>{_md_inline(ln.lstrip()[2:])}</li></ul>")
        elif ln.strip():
            out.append(f"<p>{_md_inline(ln)}</p>")
    flush()
    return HTML("\n".join(out))


def _md_inline(text: str) -> str:
    """Escaped HTML of one Markdown line: **bold** and *italic* kept, backticks dropped."""
    import re

    out = html.escape(text).replace("`", "")
    out = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", out)
    return re.sub(r"(?<![*\w])\*(?!\s)(.+?)(?<!\s)\*(?![*\w])", r"<i>\1</i>", out)


def _scorecard_table(scorecard_csv) -> list[str]:
    """The scorecard as an HTML table: verdicts coloured, z, the other methods, the protocol columns."""
    parts = []
    df = pd.read_csv(scorecard_csv, keep_default_na=False, na_values=[""])
    prot = [c[len("verdict["):-1] for c in df.columns if c.startswith("verdict[")]
    head = [
        "id",
        "claim",
        "class",
        "paper",
        "ours",
        "95 % CI",
        "n",
        "tolerance",
        "z",
        "verdict",
        "other methods",
        "target",
    ] + prot
    parts.append("<h2>Scorecard</h2><table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>")
    for r in df.to_dict("records"):
        ci = (
            f"[{_cell(r['ci_low'])}, {_cell(r['ci_high'])}]"
            if r["ci_low"] == r["ci_low"] and r["ci_low"] is not None
            else ""
        )
        v = r["verdict"]
        unit = f" {r['unit']}" if isinstance(r.get("unit"), str) and r["unit"] else ""  # as scorecard.md has it

        def with_unit(x):  # a number (the CSV's paper column is text where it holds "below 0.1": parse it)
            try:
                numeric = math.isfinite(float(x))
            except (TypeError, ValueError):
                numeric = False
            return _cell(x) + (html.escape(unit) if numeric else "")

        cells = [
            _cell(r["id"]),
            _cell(r["description"]),
            _cell(str(r.get("class", "")).replace("_", " ")
                  + (f" (twin of {r['twin_of']})" if isinstance(r.get("twin_of"), str) and r["twin_of"] else "")),
            with_unit(r["paper"]),
            with_unit(r["value"]),
            ci + (html.escape(unit) if ci else ""),
            _cell(r["n"]) + (f" {html.escape(r['n_of'])}" if isinstance(r.get("n_of"), str) and r["n_of"] else ""),
            _cell(r["tolerance"]),
            f"{r['z']:+.1f}" if isinstance(r["z"], float) and r["z"] == r["z"] else "",
            f"<td style='background:{VERDICT_COLOURS.get(v, '#fff')}'>{html.escape(str(v))}</td>",
            _cell(r["method_check"]),
            _cell(r["target"]),
        ]
        cells += [
            f"<td style='background:{VERDICT_COLOURS.get(r[f'verdict[{q}]'], '#fff')}'>{_cell(r[f'value[{q}]'])}</td>"
            for q in prot
        ]
        parts.append("<tr>" + "".join(c if c.startswith("<td") else f"<td>{c}</td>" for c in cells) + "</tr>")
    parts.append("</table>")
    return parts


def _scenarios_html(scenarios) -> list[str]:
    """The named scenarios built (their scorecard exists), with their counts."""
    parts = []
    built = [(f.parent.name, f) for f in sorted(Path(scenarios).glob("*/scorecard.md"))] if scenarios else []
    if scenarios is not None:
        parts.append("<h2>Scenarios built</h2>")
        if not built:
            parts.append(
                "<p>none yet (build one with <code>snakemake --cores 2 all_figures --config scenario=NAME</code>)</p>"
            )
        else:
            parts.append("<ul>")
            for name, f in built:
                line = next((ln for ln in f.read_text().splitlines() if ln.startswith("Simulation results ")), "")
                # its pages where built (all_figures --config scenario=NAME), else its scorecard (a scorecard-only
                # build: the family scenarios)
                page = "reports/index.html" if (f.parent / "reports" / "index.html").is_file() else "scorecard.md"
                parts.append(
                    f"<li><a href='../scenarios/{html.escape(name)}/{page}'>{html.escape(name)}</a>: "
                    f"{html.escape(line).replace('**', '')}</li>"
                )
            parts.append("</ul>")
    return parts


def abstract_of(article_md: str) -> str:
    """The article's abstract: the paragraph under its '## Abstract' heading ('' where it has none)."""
    m = re.search(r"^## Abstract\s*\n(.*?)(?=^## )", article_md, flags=re.S | re.M)
    return " ".join(m.group(1).split()) if m else ""


def index_html(sections: dict, scorecard_md: str, scorecard_csv: str | None = None, captions: dict | None = None,
               movies: list | None = None, scenarios: str | None = None, article_md: str | None = None) -> str:
    """The reader's entry page: the scorecard as a table (verdicts coloured, z, the other methods and
    the protocol columns), a thumbnail of every figure linking to its PDF and metrics, the movies
    (``movies``: paths of their JSON files, results/movies/S*.json) as ``<video>`` elements with
    their poster frames, and the section reports.  All links are relative, so the folder can be
    copied or served as it is.  ``scenarios``: the folder of named scenarios (results/scenarios); those
    built (their scorecard exists when this page is written) are listed with their counts."""
    md = Path(scorecard_md).read_text()
    summary = next((ln for ln in md.splitlines() if ln.startswith("Simulation results ")), "")
    reading = next((ln for ln in md.splitlines() if ln.startswith("Reading: ")), "")
    protocols = [ln for ln in md.splitlines() if ln.startswith(("- protocol `", "- scenario "))]
    rule = next((ln for ln in md.splitlines() if ln.startswith("**Verdict rule.**")), "")
    missed = [
        ln for ln in md.splitlines() if ln.startswith("- **")
    ]  # scorecard.miss_line: one per claim not reproduced or inconclusive
    style = (
        "body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
        "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:2px 5px;vertical-align:top}"
        "th{background:#f4f4f4}.figs{display:flex;flex-wrap:wrap;gap:12px}.fig{width:300px;font-size:12px}"
        ".fig img{width:300px;border:1px solid #ddd}"
    )
    parts = [
        "<!doctype html><html lang='en'><head><meta charset='utf-8'><title>replicate: Kapadia &amp; Kudrolli</title>",
        f"<style>{style}</style></head><body>",
        "<h1>Replication of Kapadia &amp; Kudrolli, SPR simulations</h1>",
    ]
    found = abstract_of(Path(article_md).read_text()) if article_md and Path(article_md).is_file() else ""
    if found:  # the finding first, as the article states it (replicate.discussion.abstract)
        parts.append(f"<p class='abstract'><b>What we found.</b> {html.escape(found).replace('**', '')}</p>")
    parts.append(f"<p>{html.escape(summary).replace('**', '')}</p>")
    if reading:
        colour = "#fde0dc" if "non-default" in reading else "#eef"
        parts.append(
            "<p class='reading' "
            f"style='background:{colour};padding:4px'>{html.escape(reading).replace('**', '').replace('`', '')}</p>"
        )
    if rule:
        parts.append(f"<p class='rule'>{_md_inline(rule)}</p>")
    if protocols:
        parts.append("<ul>" + "".join(f"<li>{html.escape(ln[2:]).replace('`', '')}</li>" for ln in protocols) + "</ul>")
    if missed:
        parts.append(f"<details><summary>Not reproduced or inconclusive ({len(missed)}): why, "
                     "one line each</summary><ul>"
                     + "".join(f"<li>{_md_inline(ln[2:])}</li>" for ln in missed) + "</ul></details>")
    parts.append(
        "<p><a href='../scorecard.md'>scorecard (markdown)</a> · <a href='../scorecard.csv'>scorecard (CSV)</a></p>"
    )
    parts += _scenarios_html(scenarios)
    parts.append("<h2>Reports</h2><ul>")
    # the article is built beside this page by the same target (all_figures: replicate.article)
    parts.append("<li><b><a href='article.html'>The replication article</a></b> (<a href='article.pdf'>PDF</a>): "
                 "what reproduces, why the numbers differ, what we would ask the authors</li>")
    parts.append("<li><a href='questions.html'>Questions for the authors</a>: each open choice that moves one of the "
                 "paper's numbers, with the paper's words, its measured effect and the answer that would settle it "
                 "(not sent)</li>")
    for sec in sections:
        parts.append(f"<li><a href='{sec}.html'>{html.escape(SECTION_TITLES.get(sec, sec))}</a></li>")
    parts.append("</ul>")
    targets = [t for ts in sections.values() for t in ts]

    parts.append("<h2>Figures</h2><div class='figs'>")
    for t in targets:
        cap = html.escape((captions or {}).get(t, ""))
        parts.append(
            f"<div class='fig'><a href='../figures/{t}.pdf'><img src='../figures/{t}.png' alt='{t}'></a><br>"
            f"<b>{html.escape(figures.heading(t))}</b> <code>{t}</code> "
            f"(<a href='../figures/{t}.pdf'>pdf</a>, <a href='../metrics/{t}.json'>metrics</a>) {cap}</div>"
        )
    parts.append("</div>")
    if movies:
        parts.append("<h2>Movies</h2><div class='figs'>")
        for f in movies:
            m = json.loads(Path(f).read_text())
            name = html.escape(m["movie"])
            parts.append(
                f"<div class='fig'><video controls preload='metadata' width='300' poster='../movies/{name}.png' "
                f"src='../movies/{name}.mp4'></video><br><b>{name}</b> (<a href='../movies/{name}.mp4'>mp4</a>) "
                f"{m['read_back_frames']} frames, {m['read_back_s']:.1f} s at {m['fps']:g} fps; "
                f"{m['simulated_s']:g} s of simulated time</div>"
            )
        parts.append("</div>")
    if scorecard_csv is not None:
        parts += _scorecard_table(scorecard_csv)
    parts += _beyond_html(md)
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def beyond_markdown(results_dir) -> str:
    """The scorecard's "beyond the paper" section, as markdown ('' if it has none)."""

    md = (Path(results_dir) / "scorecard.md").read_text()
    if BEYOND_HEADER not in md:
        return ""
    part = md[md.index(BEYOND_HEADER):]
    nxt = part.find("\n## ", 1)
    part = part if nxt < 0 else part[:nxt]
    return part.replace("<", "&lt;").replace(">", "&gt;")  # "<tau>" is text, not an HTML tag


def caption(target: str, metrics: dict | None = None) -> str:
    """A figure's caption as markdown text (its "<tau>" shown, not taken for an HTML tag), with the
    chamber and Pe of the runs its metrics JSON names (figures.caption)."""

    return html.escape(figures.caption(target, (metrics or {}).get("conditions")), quote=False)


def _beyond_html(md: str) -> list[str]:
    """The scorecard's "beyond the paper" section (its markdown table) as HTML, if it has one."""

    lines = md.splitlines()
    if BEYOND_HEADER not in lines:
        return []
    rows = []
    for ln in lines[lines.index(BEYOND_HEADER) + 1:]:
        if ln.startswith("## "):
            break
        if ln.startswith("|") and not ln.startswith("|---"):
            rows.append([c.strip() for c in ln.strip("|").split("|")])
    if not rows:
        return []
    out = [
        f"<h2>{html.escape(BEYOND_HEADER[3:])}</h2><table><tr>"
        + "".join(f"<th>{html.escape(h)}</th>" for h in rows[0])
        + "</tr>"
    ]
    out += ["<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in rows[1:]]
    return out + ["</table>"]


def sensitivity_summary(results_dir) -> dict:
    with open(Path(results_dir) / "metrics" / "sensitivity.json") as fh:
        return json.load(fh)


def variants_reaching(sens: dict, number: str, paper: float, tol: float) -> pd.DataFrame:
    """Variants whose value of ``number`` lies within ``tol`` of the paper's value (one choice each)."""
    rows = []
    for k, v in sens["points"].items():
        m = v["numbers"].get(number)
        if m and m["value"] is not None:
            rows.append(
                {
                    "variant": k,
                    "choice": v["choice"],
                    "value": v["label"],
                    number: m["value"],
                    "ci_low": m["ci_low"],
                    "ci_high": m["ci_high"],
                    "within": abs(m["value"] - paper) <= tol,
                }
            )
    df = pd.DataFrame(rows)
    return df.sort_values(number).reset_index(drop=True) if len(df) else df


def scorecard_protocols(results_dir) -> pd.DataFrame:
    df = pd.read_csv(Path(results_dir) / "scorecard.csv")
    cols = ["id", "paper", "value", "verdict"] + [
        c for c in df.columns if c.startswith("value[") or c.startswith("verdict[")
    ]
    return df[cols]
