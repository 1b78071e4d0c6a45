"""The article as a PDF: its Markdown translated to Typst markup and compiled by the
``typst`` wheel (the Typst compiler ships inside it: no system package, no network).

Only the Markdown the article's template writes is translated (:func:`to_typst`): headings, paragraphs,
bullet lists, pipe tables, images on a line of their own, fenced code, and inline ``**bold**``,
``*italic*`` and `` `code` ``.  Everything else is text, with every character Typst would read as markup
escaped.  Wide tables are set in a smaller type so that they fit the page; images take 65 % of the text width.  A
second-level heading "Appendix ..." starts a new page, and :func:`main_pages` counts the pages before it.
"""
from __future__ import annotations

import re
from pathlib import Path

#: characters Typst reads as markup in text (escaped with a backslash)
_SPECIAL = re.compile(r"([\\#$*_@<>\[\]`~=+/\-])")
PREAMBLE = """#set page(paper: "a4", margin: (x: 1.8cm, y: 2cm), numbering: "1")
#set text(size: 10pt)
#set par(justify: true)
#set heading(numbering: none)
#show heading.where(level: 1): set text(size: 15pt)
#show figure: set block(breakable: false)
#show table: set par(justify: false)
"""


#: a second-level heading starting with this word starts the appendix, on a new page (issue 49: the main
#: part at most MAX_MAIN_PAGES pages, the long tables after it)
APPENDIX = "Appendix"
APPENDIX_LABEL = "appendix-page"
MAX_MAIN_PAGES = 12
#: a figure's width on the page (the figures are drawn for a page's width; at 65 % their labels stay legible, and
#: the main part takes 10 pages, not 12)
FIGURE_WIDTH = "65%"


def _escape(text: str) -> str:
    return _SPECIAL.sub(r"\\\1", text)


def _string(text: str) -> str:
    """``text`` as a Typst string literal: a backslash and a quote escaped, so that nothing in it can end the
    string and run as Typst (issue 51)."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _raw(body: str) -> str:
    """A code span as a Typst raw element from a string literal (:func:`_string`)."""
    return f"#raw({_string(body)});"  # ';' ends the call: a '(' or '[' after it is text


def inline(text: str) -> str:
    """One line of Markdown inline markup -> Typst markup.

    Code spans, ``**strong**`` and ``*emphasis*``; an emphasis may hold code spans (the byline's commit).
    A marker opens where a non-space follows it and a matching closer (a non-space before it) comes
    later; an unmatched marker is text."""
    tokens = re.split(r"(`[^`]*`|\*\*|\*)", text)
    # pair the markers: an opener needs a non-space after it, its closer a non-space before it
    kinds = {}
    open_at: dict[str, int] = {}
    for i, t in enumerate(tokens):
        if t not in ("*", "**"):
            continue
        before = tokens[i - 1] if i else ""
        after = tokens[i + 1] if i + 1 < len(tokens) else ""
        if t in open_at and before and not before[-1:].isspace():
            kinds[open_at.pop(t)], kinds[i] = "open", "close"
        elif after and not after[:1].isspace():
            open_at[t] = i
    out = []
    for i, t in enumerate(tokens):
        if i % 2 and t.startswith("`"):
            out.append(_raw(t[1:-1]))
        elif i in kinds:
            out.append(("#strong[" if t == "**" else "#emph[") if kinds[i] == "open" else "];")
        else:
            out.append(_escape(t))
    return "".join(out)


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def _table(rows: list[str]) -> str:
    head, body = _cells(rows[0]), [_cells(r) for r in rows[2:]]
    n = len(head)
    size = "8pt" if n <= 4 else "7pt" if n <= 7 else "6pt"
    cells = ", ".join(f"[{inline(c)}]" for c in head)
    lines = [f"#text(size: {size})[#table(columns: {n}, inset: 3pt, stroke: 0.4pt + gray,",
             f"  table.header({cells}),"]
    for r in body:
        r = (r + [""] * n)[:n]
        lines.append("  " + ", ".join(f"[{inline(c)}]" for c in r) + ",")
    return "\n".join(lines) + "\n)]\n"


def _starts_block(ln: str) -> bool:
    return bool(re.match(r"^(#{1,4} |\||!\[|```|\s*[-*] )", ln))


def to_typst(md: str, image_root: str = "") -> str:
    """The article's Markdown as a Typst document; image paths are taken relative to the Markdown
    file and prefixed with ``image_root`` (a path from the Typst root)."""
    out = [PREAMBLE]
    lines = md.splitlines()
    i = 0
    while i < len(lines):
        ln = lines[i]
        if ln.startswith("```"):
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            # a code block as a raw element from a string: a ``` inside it cannot end it
            out.append(f'#raw({_string(chr(10).join(lines[i + 1:j]))}, block: true)\n')
            i = j + 1
            continue
        if ln.startswith("|") and i + 1 < len(lines) and re.match(r"^\|[-| :]+\|?$", lines[i + 1].strip()):
            j = i
            while j < len(lines) and lines[j].startswith("|"):
                j += 1
            out.append(_table(lines[i:j]))
            i = j
            continue
        m = re.match(r"^(#{1,4}) (.*)$", ln)
        img = re.match(r"^!\[([^\]]*)\]\(([^)]+)\)\s*$", ln)
        if m and len(m.group(1)) == 2 and m.group(2).startswith(APPENDIX):
            # the appendix starts on a page of its own, whose number the document records (main_pages)
            out.append(f"#pagebreak()\n#context [#metadata(here().page()) <{APPENDIX_LABEL}>]\n")
            out.append("== " + inline(m.group(2)) + "\n")
        elif m:
            out.append("=" * len(m.group(1)) + " " + inline(m.group(2)) + "\n")
        elif img:
            path = image_root + img.group(2)
            out.append(f'#figure(image({_string(path)}, width: {FIGURE_WIDTH}), caption: [{inline(img.group(1))}])\n')
        elif re.match(r"^\s*[-*] ", ln):
            out.append("- " + inline(re.sub(r"^\s*[-*] ", "", ln)))
        elif ln.strip():  # a paragraph: its lines joined, so that inline markup may span them
            j = i + 1
            while j < len(lines) and lines[j].strip() and not _starts_block(lines[j]):
                j += 1
            out.append(inline(" ".join(x.strip() for x in lines[i:j])) + "\n")
            i = j
            continue
        else:
            out.append("")
        i += 1
    return "\n".join(out) + "\n"


def compile_pdf(md: str, pdf: Path | str, root: Path | str, image_root: str) -> None:
    """Write the article's PDF: ``root`` is the folder Typst may read images from (the results
    root), ``image_root`` the Markdown file's folder relative to it."""
    import os

    import typst

    pdf = Path(pdf)
    src = pdf.with_suffix(".typ")
    src.write_text(to_typst(md, image_root))
    part = pdf.with_name(pdf.name + ".part")  # never a half-written PDF under the output's name
    typst.compile(str(src), output=str(part), root=str(root))
    os.replace(part, pdf)


def main_pages(typ: Path | str, root: Path | str) -> int | None:
    """The pages of a compiled article's main part (before its appendix; None where it has none), read from the
    Typst source ``typ`` by a query of the appendix's first page."""
    import json

    import typst

    found = json.loads(typst.query(str(typ), f"<{APPENDIX_LABEL}>", field="value", root=str(root)))
    return int(found[0]) - 1 if found else None
