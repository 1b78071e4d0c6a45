"""Statistical fits used to compare the simulations with Kapadia & Kudrolli, in three rooms:
``estimators`` (the Estimate record, Wald intervals, straight lines, bootstraps, level crossings,
rank correlation, the figures' shared helpers), ``exponential`` (P(tau): truncated and lattice
maximum likelihood, log-linear) and ``gaussian`` (P(psi_c): moments, least squares, the normal
mixture).  Everything is importable from ``replicate.fits`` itself.

Library code only: no file I/O, no plotting.  Every fit returns an
:class:`Estimate` (or a ``dict`` of them) holding the point value, its standard
error, a 95 % confidence interval, the sample size actually used, the unit and
a short description of the method, so that figure scripts can write metrics
without re-deriving uncertainties.

Where each function is used in the paper
----------------------------------------
* :func:`gaussian_moments`, :func:`gaussian_fit_lsq` -- Fig. 9(b): Gaussian fits
  of the corner orientation distribution P(psi_c) (mean 0.78 rad, sd 0.52 rad).
* :func:`exp_mean_ml`, :func:`exp_mean_loglinear`, :func:`split_exponential` --
  Fig. 9(c,d): exponential fits of the corner trapping-time distribution
  P(tau) over tau < 35 s and tau >= 35 s (tau_a = 15 s, tau_b = 58 s).
* :func:`normal_mixture` -- Fig. 9(f): the corner orientation psi_c in short stays
  (tau < 35 s) fit by two normals with means 0.18 and 1.39 rad, sd 0.23 rad.
* :func:`linear_through_origin` -- Eq. (1): v_h_par = v_h sin(psi_b),
  fit gives v_h = 1.74 mm/s.  :func:`linear_fit` -- general straight-line fits.
* :func:`bootstrap_mean` -- CIs of mean observables.
* :func:`stay_mean`, :func:`split_exponential_censored` (``survival``) -- <tau> of Fig. 5 and the
  P(tau) fits of Fig. 9(d) with right-censored stays kept and rods as the resampling unit.
* :func:`level_crossing`, :func:`level_crossing_estimate` -- Fig. 5: the mean
  corner trapping time <tau> reaches 37 +- 8 s at Pe ~ 13.

Conventions
-----------
* All confidence intervals are two-sided 95 %.  Wald intervals use
  ``Z95 = scipy.stats.norm.ppf(0.975)`` (1.95996...), except the linear
  regressions, which use Student-t quantiles (say so in ``method``).
* Non-finite input samples (NaN, +-inf) are dropped before fitting; ``n`` counts
  the samples actually used.
* Degenerate inputs (too few samples) never raise: they return NaN fields and a
  ``method`` string that says why.
"""
from __future__ import annotations

from . import units  # noqa: F401  (replicate.fits.units: the rule every interval follows)
from .estimators import (
    BCA_MAX_N,
    Z95,
    Estimate,
    across_shards,
    bootstrap_mean,
    cluster_bootstrap,
    covering_edges,
    exact,
    level_crossing,
    level_crossing_estimate,
    linear_fit,
    linear_through_origin,
    metric,
    not_comparable,
    per_shard,
    resampled_means,
    spearman,
    wald,
    wilson,
)
from .exponential import exp_mean_lattice, exp_mean_loglinear, exp_mean_ml, split_exponential
from .gaussian import (  # the EM's settings and steps: tests/test_fits.py checks them against sklearn
    EM_MAX_ITER,
    EM_REG_COVAR,
    EM_TOL,
    em_normal_1d,
    gaussian_fit_lsq,
    gaussian_moments,
    mixture_ml,
    normal_mixture,
)
from .survival import Stays, data_seed, km_area, split_exponential_censored, stay_mean, stays_of, window_in_one_stay

__all__ = [
    "Stays",
    "units",
    "Estimate",
    "Z95",
    "BCA_MAX_N",
    "gaussian_moments",
    "gaussian_fit_lsq",
    "exp_mean_ml",
    "exp_mean_loglinear",
    "exp_mean_lattice",
    "split_exponential",
    "normal_mixture",
    "linear_through_origin",
    "linear_fit",
    "bootstrap_mean",
    "resampled_means",
    "level_crossing",
    "level_crossing_estimate",
    "wald",
    "metric",
    "exact",
    "not_comparable",
    "across_shards",
    "per_shard",
    "cluster_bootstrap",
    "covering_edges",
    "spearman",
    "stay_mean",
    "split_exponential_censored",
    "stays_of",
    "wilson",
    "window_in_one_stay",
    "km_area",
    "data_seed",
    "EM_TOL",
    "EM_REG_COVAR",
    "EM_MAX_ITER",
    "em_normal_1d",
    "mixture_ml",
]
