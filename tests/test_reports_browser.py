"""The reports as a reader opens them: every page in a real headless browser (Debian's chromium).

For each page under results/reports/: every relative link and source must name a file that exists,
every image must have loaded in the browser (checked from a wrapper page that loads the report in an
iframe and reads ``img.complete`` and ``naturalWidth``; videos by ``readyState``), and a screenshot is
saved under results/reports/screens/ for a person to look at.  chromium is installed with apt-get
where it is missing; the test is skipped only when REPLICATE_SKIP_BROWSER=1 is set (CI does not).
"""
from __future__ import annotations

import html.parser
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import build_in_checkout

ROOT = Path(__file__).resolve().parents[1]
REPORTS = ROOT / "results" / "reports"

pytestmark = pytest.mark.skipif(os.environ.get("REPLICATE_SKIP_BROWSER") == "1", reason="REPLICATE_SKIP_BROWSER=1")


def chromium() -> str:
    found = shutil.which("chromium")
    if found:
        return found
    sudo = [] if os.geteuid() == 0 else ["sudo", "-n"]  # as root (CI), else passwordless sudo
    for cmd in (sudo + ["apt-get", "update", "-q"], sudo + ["apt-get", "install", "-y", "-q", "chromium"]):
        r = subprocess.run(
            cmd, capture_output=True, text=True, timeout=900, env=dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        )
        assert r.returncode == 0, f"{' '.join(cmd)} failed:\n{r.stderr[-2000:]}"
    found = shutil.which("chromium")
    assert found, "chromium is not on the PATH after apt-get install chromium"
    return found


@pytest.fixture(scope="module")
def pages():
    """The built reports (all_figures has built them in CI; otherwise Snakemake brings them up to date)."""
    r = build_in_checkout("results/reports/index.html", timeout=3000)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    found = sorted(REPORTS.glob("*.html"))
    assert any(p.name == "index.html" for p in found) and len(found) >= 5
    return found


class _Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs = []

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if k in ("href", "src", "poster") and v:
                self.refs.append((tag, k, v))


def local_refs(page: Path) -> list[tuple[str, str, str]]:
    p = _Refs()
    p.feed(page.read_text())
    return [r for r in p.refs if not re.match(r"^(https?:|data:|mailto:|#|javascript:)", r[2])]


def test_every_link_and_source_names_a_file(pages):
    broken = []
    for page in pages:
        for tag, attr, ref in local_refs(page):
            target = (page.parent / ref.split("#")[0]).resolve()
            if not target.exists():
                broken.append(f"{page.name}: <{tag} {attr}='{ref}'>")
    assert not broken, broken


class _Cells(html.parser.HTMLParser):
    """The text of every table cell of a page (outside <style> and <script>)."""

    def __init__(self):
        super().__init__()
        self.cells, self._cell, self._skip = [], None, 0

    def handle_starttag(self, tag, attrs):
        if tag in ("style", "script"):
            self._skip += 1
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag in ("style", "script"):
            self._skip -= 1
        elif tag in ("td", "th") and self._cell is not None:
            self.cells.append("".join(self._cell).strip())
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None and not self._skip:
            self._cell.append(data)


def test_every_page_links_to_the_index_and_shows_clean_tables(pages):
    """Issue 25: every report page links back to the index; no page shows a raw Markdown table; no
    table cell reads NaN or is cut with an ellipsis."""
    bad = []
    for page in pages:
        text = page.read_text()
        hrefs = [ref for _, attr, ref in local_refs(page) if attr == "href"]
        if page.name != "index.html" and "index.html" not in hrefs:
            bad.append(f"{page.name}: no link to index.html")
        body = re.sub(r"<(style|script)\b.*?</\1>", "", text, flags=re.S)
        if "|---|" in body:
            bad.append(f"{page.name}: a raw Markdown table")
        p = _Cells()
        p.feed(text)
        bad += [f"{page.name}: cell {c!r}" for c in p.cells if c in ("NaN", "nan") or c.endswith(("…", "..."))]
    assert not bad, bad[:20]


def test_every_page_renders_with_its_images_in_a_real_browser(pages, tmp_path):
    exe = chromium()
    screens = REPORTS / "screens"
    screens.mkdir(exist_ok=True)
    for page in pages:
        wrapper = tmp_path / f"check_{page.stem}.html"
        wrapper.write_text(
            "<!doctype html><html><body><iframe id='f' src='"
            + page.as_uri()
            + "' width='1400' height='900'></iframe><pre id='out'>pending</pre>"
            # videos load their metadata after the page's load event: wait (up to 8 s) until each has
            # it (readyState >= 1, HAVE_METADATA) or has failed (v.error: e.g. a codec the browser lacks)
            "<script>const f=document.getElementById('f');f.onload=()=>{const d=f.contentDocument;let tries=0;"
            "const check=()=>{const vids=[...d.querySelectorAll('video')];"
            "if(vids.some(v=>v.readyState<1&&!v.error)&&tries++<80){setTimeout(check,100);return;}"
            "const bad=[];for(const im of "
            "d.images){if(!(im.complete&&im.naturalWidth>0))bad.push(im.getAttribute('src').slice(0,80));}"
            "for(const v of vids){if(v.readyState<1||v.error||!(v.duration>0))bad.push('video '+v.currentSrc+' "
            "readyState '+v.readyState"
            "+' error '+(v.error?v.error.code:'none'));}"
            "document.getElementById('out').textContent='RESULT'"
            "+JSON.stringify({images:d.images.length,videos:vids.length,"
            "durations:vids.map(v=>v.duration),bad:bad});};check();};</script></body></html>"
        )
        # as root, on a machine with a closed network: no sandbox, no background connections, an empty profile
        base = [
            "--headless=new",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            f"--user-data-dir={tmp_path / 'profile'}",
        ]
        flags = base + ["--allow-file-access-from-files", "--virtual-time-budget=10000"]
        r = subprocess.run([exe, *flags, "--dump-dom", wrapper.as_uri()], capture_output=True, text=True, timeout=120)
        m = re.search(r"RESULT(\{.*?\})</pre>", r.stdout)
        assert m, f"{page.name}: the browser did not load the page:\n{r.stdout[-1000:]}{r.stderr[-1000:]}"
        res = json.loads(m.group(1))
        assert not res["bad"], f"{page.name}: not loaded in the browser: {res['bad']}"
        if page.name == "index.html":
            assert res["images"] >= 10, res  # a thumbnail of every figure
        if page.name in ("index.html", "movies.html"):
            assert res["videos"] == 3, res  # Movies S4-S6, each played by the browser (metadata read, duration > 0)
        shot = screens / f"{page.stem}.png"
        r = subprocess.run(
            [exe, *base, "--window-size=1400,2400", f"--screenshot={shot}", page.as_uri()],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert shot.stat().st_size > 10_000, r.stderr[-1000:]


class _Rows(html.parser.HTMLParser):
    """The rows of a page's tables, as lists of cell texts, and its hrefs in order."""

    def __init__(self):
        super().__init__()
        self.rows, self.hrefs, self._row, self._cell = [], [], None, None

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self._row = []
        elif tag in ("td", "th"):
            self._cell = []
        elif tag == "a":
            self.hrefs.append(dict(attrs).get("href", ""))

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None and self._row is not None:
            self._row.append("".join(self._cell).strip())
            self._cell = None
        elif tag == "tr" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def test_the_index_in_a_browser_links_the_article_first_and_keeps_every_claim_and_unit(pages, tmp_path):
    """Issue 38, items 4-6, as the browser parses the index page (its DOM after parsing: text taken for
    a tag, such as an unescaped "<tau>", is gone from it): the first report linked is the article;
    every claim of scorecard.csv is there with its whole text; a claim with a unit shows it after our
    value and after the paper's number, as scorecard.md does."""
    import csv

    exe = chromium()
    index = REPORTS / "index.html"
    r = subprocess.run([exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                        f"--user-data-dir={tmp_path / 'profile'}", "--dump-dom", index.as_uri()],
                       capture_output=True, text=True, timeout=120)
    assert "<table" in r.stdout, r.stderr[-1000:]
    p = _Rows()
    p.feed(r.stdout)
    reports = [h for h in p.hrefs if h.endswith(".html") and "/" not in h and h != "index.html"]
    assert reports and reports[0] == "article.html", reports[:3]
    head = next(row for row in p.rows if row[:2] == ["id", "claim"])
    by_id = {row[0]: dict(zip(head, row)) for row in p.rows if len(row) == len(head) and row[0] != "id"}
    claims = list(csv.DictReader((ROOT / "results" / "scorecard.csv").open()))
    assert claims and set(by_id) == {c["id"] for c in claims}
    bad = []
    for c in claims:
        row = by_id[c["id"]]
        if row["claim"] != c["description"]:
            bad.append(f"{c['id']}: claim text {row['claim']!r}, scorecard.csv has {c['description']!r}")
        if c["unit"] and c["value"]:
            if not row["ours"].endswith(" " + c["unit"]):
                bad.append(f"{c['id']}: ours {row['ours']!r} without its unit {c['unit']!r}")
            if re.fullmatch(r"-?[\d.]+(e[-+]?\d+)?", c["paper"]) and not row["paper"].endswith(" " + c["unit"]):
                bad.append(f"{c['id']}: paper {row['paper']!r} without its unit {c['unit']!r}")
    assert not bad, bad[:10]
