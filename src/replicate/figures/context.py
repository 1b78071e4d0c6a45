"""What a figure's ``measure(ctx, analyses, frames)`` may read besides its analyses and frames: a typed record in
place of a dict whose keys differed per caller.  The workflow fills every field from the target's
config and plan (``workflow/rules/analyse.smk``, ``measure_params``); a caller measuring outside
the workflow (the sensitivity study, the readings search, tests) gives the fields the figure reads
and leaves the others empty."""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class MeasureContext:
    #: the figure target's name
    target: str = ""
    #: its ``targets.<target>`` entry of the config (validated against its CONFIG_SCHEMA)
    target_config: dict = field(default_factory=dict)
    #: the ``analysis`` section (sampling, d_c, fit methods, bootstrap sizes)
    analysis: dict = field(default_factory=dict)
    #: the ``model`` section
    model: dict = field(default_factory=dict)
    #: role -> run name(s)
    roles: dict = field(default_factory=dict)
    #: run name -> its planned spec (chamber, Pe, model parameters, lanes, durations)
    experiments: dict = field(default_factory=dict)
    #: the runs whose analyses the figure reads, and those whose frames it reads
    analysed: list = field(default_factory=list)
    framed: list = field(default_factory=list)
