"""Which reading of the paper reproduces the paper?  Every combination of its open choices.

A *reading* fixes every choice the paper leaves open that has a ``search`` grid under ``choices:`` in
config.yaml: the simulation's (time step dt, the head's sliding realisation, what a wall hit removes
and, for the literal rule, the corner's normal; for the D_l run the length bounds and whether D_t
follows l(t)) and the analysis' (sampling interval, what ends a corner stay, the corner radius d_c,
the fit methods).  The space, the score, what counts as calibrated and which claims are held out are
fixed in ``config.yaml`` (``choices:``, ``readings:``) before any search is run.

Design: a full factorial, no sampling of the space.

- *Cells* (:func:`cells`): every combination of the simulation choices of the square and the
  circle.  A choice with ``applies`` is a dimension only where that holds (the corner normal under
  the literal wall rule) and keeps its default elsewhere.
- *D_l variants* (:func:`dl_variants`): every combination of the D_l run's own choices.
- *Analyses* (:func:`analysis_grid`): every combination of sampling, stay end and d_c.  The fit
  methods enter held-out claims only and are evaluated for every calibrated reading.

The same computation is evaluated once and listed once (:func:`analysis_grid`, ``stands_for``):
a sampling interval is rounded up to whole frames of the run, so intervals that round alike are one;
an exit lasts a whole number k >= 1 of sampling intervals Delta (from its first sample outside the
corner to the first back in, ``replicate.events``), and a minimum exit m merges the exits with
k Delta < m, so minimum exits with the same number of merged lengths ceil(m / Delta) - 1 are one
computation, and m <= Delta is "any exit".

Stages, each run by the workflow's own rules (workflow/rules/readings.smk; the runs are simulated
by simulate rules into the shared shard cache, ``replicate.scenarios``; no job simulates inside an
analysis):

1. *Screening* (:func:`screening_runs`, :func:`screen`), ``screening.repeats`` times with fresh
   random streams (the run names carry the screening's index): each cell's Pe sweep in the square,
   every distinct analysis of it -> the calibration claims (<tau> at Pe 13 and the Pe at which
   <tau> reaches 37 s, by the same code as Fig. 5), with standard errors, scored by the scorecard's z.
2. *Calibrated*: calibration sum of z^2 <= ``readings.calibrated_score`` (every calibration claim
   within about one z).  The readings calibrated in any screening are refined; stable are those
   calibrated in every screening.
3. *Refinement* (:func:`refinement_plan`, :func:`refine`): every calibrated reading's cell is re-run
   with fresh streams, its Pe-13 run, its D_l runs (every D_l variant) and its circle, with the rods
   its long stays need (planned from the screening's count of stays >= tau_split_s so that tau_b
   rests on enough of them, then checked); every calibrated reading is evaluated there with every
   fit method and D_l variant: the held-out claims, their verdicts from these runs only.
4. The summary (replicate.readings.summary) is written from the tables by code.

Score (:func:`score`): for every claim its z-distance (ours - paper) / sqrt(tolerance^2 + se^2), as
the scorecard computes it; the calibration score is the sum of z^2 (one-sided for an ordering
claim, :func:`discrepancy`) over the calibration claims, the validation score the same over the
held-out claims.
"""
from __future__ import annotations

from .design import (  # noqa: F401
    CELL_DIMS,
    DL_DIMS,
    FITS,
    FRAMES,
    REFINE_PREFIX,
    SCREEN_PREFIX,
    SPACE,
    SearchSpace,
    analysis_grid,
    as_protocol,
    cell_name,
    cells,
    claims,
    combinations,
    discrepancy,
    dl_name,
    dl_variants,
    merged_exit_lengths,
    model_of,
    reading_key,
    record_interval,
    score,
    whole_frames,
)
from .refinement import (  # noqa: F401
    REFINE2_PREFIX,
    calibrated,
    refine,
    refine_more_plan,
    refinement_plan,
    refinement_runs,
    refit,
    short_factor,
)
from .screening import (  # noqa: F401
    TOPUP_PREFIX,
    TOPUP_SHARD_LANES,
    group_name,
    rescreen,
    screen,
    screening_groups,
    screening_runs,
    topup_plan,
)
