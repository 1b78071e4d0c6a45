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


def entry_schema(**properties) -> dict:
    """The JSON schema of a figure's ``targets.<name>`` entry (a figure module's ``CONFIG_SCHEMA``): an
    object of these ``properties``, no other key, ``{}`` by default.  A property config.yaml states has no
    default here (one home per default, issue 50: tests/test_config.py) and is required; one with a default is
    a key config.yaml leaves out.  ``#/definitions/...`` refer to workflow/schemas/config.schema.yaml's shared
    definitions."""
    required = [k for k, v in properties.items() if "default" not in v]  # config.yaml states them (issue 50)
    return {"type": "object", "additionalProperties": False, "default": {}, "properties": properties,
            **({"required": required} if required else {})}


#: the runs of a figure that reads one run at D_l = 0 and one with length fluctuations (Figs. 8, 9)
DL_ROLES = {"$ref": "#/definitions/dl_roles"}
