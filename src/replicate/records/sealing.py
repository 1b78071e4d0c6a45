"""The readings record as a file (issue 51): sealed when written, refused by name when read damaged or edited.

Every writer (replicate.records.record, replicate.records.verify, the ``readings`` rule) seals the record
(:func:`seal`: ``seal.digest``, the SHA-256 of its canonical JSON without the seal; format 2), and
:func:`load` refuses, naming the file, a record that is not UTF-8, empty, cut short or not JSON, not a JSON
object, with a duplicate key or a non-finite number, or whose content does not match its seal.
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

#: 2: the record is sealed (``seal``: the digest of the rest, written by the record's tools only); a format-1
#: record (unsealed) is read only by the writers, which seal it
FORMAT = 2


class RecordError(ValueError):
    """A record file that is not a record this code wrote: damaged, or edited outside its tools."""


def content_digest(record: dict) -> str:
    """SHA-256 of the record's canonical JSON without its seal: what the seal binds."""
    body = {k: v for k, v in record.items() if k != "seal"}
    return hashlib.sha256(json.dumps(body, sort_keys=True, separators=(",", ":"), allow_nan=False)
                          .encode()).hexdigest()


def seal(record: dict) -> dict:
    """The record sealed (in place): ``format`` this code's, ``seal`` the digest of the rest.  Only this
    module's writers and replicate.records.verify call it; a record edited by hand no longer matches its seal,
    and :func:`load` refuses it."""
    record["format"] = FORMAT
    record["seal"] = {"digest": content_digest(record),
                      "by": "replicate.records.record or replicate.records.verify; an edit by hand breaks it"}
    return record


def write(record: dict, path: Path | str) -> Path:
    """Seal ``record`` and write it to ``path`` whole (a temporary file renamed over it: never half a record)."""
    import os

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(seal(record), indent=1, sort_keys=True, allow_nan=False) + "\n"
    part = path.with_name(path.name + ".part")
    part.write_text(text)
    os.replace(part, path)
    return path


def _pairs(pairs):
    keys = [k for k, _ in pairs]
    dup = sorted({k for k in keys if keys.count(k) > 1})
    if dup:
        raise RecordError(f"duplicate key(s) {dup} (JSON would keep the last silently)")
    return dict(pairs)


def _constant(name):
    raise RecordError(f"a non-finite number ({name}): a record holds finite numbers only")


def load(path: Path | str, sealed: bool = True) -> dict | None:
    """The record at ``path`` (None where there is none), refused with :class:`RecordError`, naming the file,
    where it is not one this code wrote: not UTF-8, empty, cut short or not JSON, not an object, a duplicate key,
    a non-finite number, or (``sealed``) a content that does not match its seal.  ``sealed=False``: the
    writers' reading of a format-1 record, written before the seal, which they seal on writing."""
    path = Path(path)
    if not path.is_file():
        return None
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as err:
        raise RecordError(f"{path}: not UTF-8 (byte {err.start}): not a record") from None
    if not text.strip():
        raise RecordError(f"{path}: empty: not a record")
    try:
        rec = json.loads(text, object_pairs_hook=_pairs, parse_constant=_constant)
    except json.JSONDecodeError as err:
        raise RecordError(f"{path}: not JSON ({err.msg}, line {err.lineno}, column {err.colno}): cut short or "
                          "damaged") from None
    except RecordError as err:
        raise RecordError(f"{path}: {err}") from None
    if not isinstance(rec, dict):
        raise RecordError(f"{path}: a JSON {type(rec).__name__}, allowed: an object (a record)")
    legacy = not sealed and "seal" not in rec and rec.get("format") == 1
    if not legacy:
        got = (rec.get("seal") or {}).get("digest") if isinstance(rec.get("seal"), dict) else None
        if got != content_digest(rec):
            raise RecordError(
                f"{path}: its content does not match its seal ({'no seal' if got is None else 'seal ' + got[:12]}, "
                f"content {content_digest(rec)[:12]}): edited outside replicate.records.record and verify; "
                "restore it (git checkout) or refresh it by their commands")
    return rec
