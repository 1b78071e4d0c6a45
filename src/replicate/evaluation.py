"""One evaluation of a reading: the figures' own measures on a reading's analyses, outside the workflow.

The sensitivity study (replicate.sensitivity.point), the readings search's screening
(replicate.readings.screening) and its refinement (replicate.readings.refinement) each judge a
reading by the numbers the figures would report for it.  They call these functions, which build the
figure's :class:`~replicate.figures.context.MeasureContext` from what a reading is and run the
figure's ``measure``, so that a reading is measured by the same code as the figure, and in one place:

- :func:`calibration`: Fig. 5's <tau>(Pe) and the Pe at the paper's <tau> levels (the calibration);
- :func:`corner_claims`: Fig. 9's P(tau) and P(psi_c) fits and Fig. 8's entry angles, at D_l = 0 and
  with length fluctuations (held-out claims);
- :func:`circle_claims`: Fig. 4(e)'s psi_b in the circle (a held-out claim).

A study measures many readings, so its resampling is lighter than the figures' (:func:`study_analysis`).
"""
from __future__ import annotations

from .figures import fig4e, fig5, fig8, fig9
from .figures.context import MeasureContext

#: the study's resampling, lighter than the figures' (many readings): at most this many bootstrap
#: resamples, and this many refits for the mixture fit's errors
STUDY_BOOTSTRAP_MAX = 500
STUDY_MIXTURE_REFITS = 30
#: the model parameters the measures read (the kinematic curve's l_r, dt, sliding rule and speed)
MEASURED_MODEL_KEYS = ("l_r_mm", "dt_s", "sliding", "v_r_mm_s")


def study_analysis(analysis: dict, **fit_methods) -> dict:
    """The analysis section ``analysis`` (with ``fit_methods`` set, e.g. tau_fit, psi_fit) at the
    study's lighter resampling."""
    return dict(
        analysis,
        **fit_methods,
        bootstrap_resamples=min(STUDY_BOOTSTRAP_MAX, analysis["bootstrap_resamples"]),
        mixture_bootstrap=STUDY_MIXTURE_REFITS,
    )


def measured_model(model: dict) -> dict:
    """The part of a model section the measures read."""
    return {k: model[k] for k in MEASURED_MODEL_KEYS}


def calibration(analysis: dict, levels_s, sweep: list, specs: dict, sweep_analyses: list) -> dict:
    """Fig. 5's metrics of a Pe sweep: ``sweep`` its run names (``specs``: name -> spec), ``sweep_analyses``
    their analyses in that order (an analysis holding ``stay_tau`` is enough), ``levels_s`` the <tau>
    levels (s) whose Pe is found."""
    ctx = MeasureContext(
        analysis=analysis,
        target_config={"levels_s": list(levels_s)},
        experiments={e: specs[e] for e in sweep},
        roles={"sweep": list(sweep)},
    )
    return fig5.measure(ctx, {"sweep": list(sweep_analyses)}, {})[0]


def corner_claims(analysis: dict, model: dict, runs: dict, specs: dict, analyses: dict) -> dict:
    """Fig. 9's and Fig. 8's metrics of a reading's runs at D_l = 0 (role ``rigid``) and with length
    fluctuations (``fluct``): ``runs`` role -> run name, ``specs`` run -> its spec, ``analyses`` role -> its
    analysis; ``{"fig9": metrics, "fig8": metrics}``.  The figures' own measure contexts, complete."""
    ctx = MeasureContext(analysis=analysis, model=measured_model(model), roles=dict(runs),
                         experiments={e: specs[e] for e in runs.values()}, analysed=list(runs.values()))
    return {"fig9": fig9.measure(ctx, analyses, {})[0], "fig8": fig8.measure(ctx, analyses, {})[0]}


def circle_claims(model: dict, run: str, spec: dict, circle_analysis: dict) -> dict:
    """Fig. 4(e)'s metrics of one circle run ``run`` (its spec and analysis)."""
    ctx = MeasureContext(model=measured_model(model), roles={"radii": [run]}, experiments={run: spec})
    return fig4e.measure(ctx, {"radii": [circle_analysis]}, {})[0]
