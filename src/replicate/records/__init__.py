"""The readings search's committed record (``workflow/records/readings.json``) and its tools, apart from the
search they check (issue 50): :mod:`.record` (what the record holds, its fingerprints, whether it is fresh,
``python -m replicate.records.record --commit``), :mod:`.verify` (the check that a change kept the search's
numbers, ``python -m replicate.records.verify``; the build's ``record_check`` rule), :mod:`.families` (the
family scenarios made from the record's representatives, ``python -m replicate.records.families``),
:mod:`.sealing` (the record bound to its content) and :mod:`.fingerprints` (the files its numbers depend on).
The search itself is :mod:`replicate.readings`, which imports nothing of these.
"""
