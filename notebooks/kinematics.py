# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# [← index: every report, figure and the scorecard](index.html)

# %% [markdown]
# # Boundary alignment: the kinematic model and the SPR at the wall
#
# **What the paper claims.** A rigid self-propelled rod whose head slides without friction along a
# wall rotates about its centre at dψ_b/dt = (v_r/l_r) sin 2ψ_b, so ψ_b(s) follows Eq. (5) and the
# centre moves along the wall at v_r sin³ψ_b (Eq. (6)); the head moves at v_h sin ψ_b (Eq. (1)).
# In a circle of radius R the angle converges to ψ_o = acos(l_r/2R) ≈ 1.19 rad for R = 20 mm
# (Fig. 4(d)); with noise (Pe = 9.5) the simulated mean angle is 0.6 ± 0.3 rad, lower than ψ_o
# (Fig. 4(e)).  The Eq. (5) curves from each corner bound the ψ_b(s) scatter (Fig. 3(b)).
#
# This notebook only loads what the workflow computed (`results/metrics`, `results/scorecard.csv`)
# and shows it.

# %% tags=["parameters"]
results_dir = "../../results"
targets = "fig3b,fig3cd,fig4d,fig4e"

# %%
from IPython.display import Markdown, display

from replicate import reports

targets = targets.split(",")
metrics = reports.load_metrics(results_dir, targets)
claims = reports.claims_table(results_dir, targets)
display(Markdown("**What we get.** " + reports.verdict_sentence(claims)))
reports.html_table(claims)

# %% [markdown]
# ## Fig. 3(b): ψ_b along the perimeter of the 40 mm square (Pe = 13)

# %%
reports.figure(results_dir, "fig3b")

# %% [markdown]
# ## Fig. 3(c,d): head and centre speed along the wall

# %%
reports.figure(results_dir, "fig3cd")

# %% [markdown]
# ## Fig. 4(d): ψ_b(t) in the circle from Eq. (7), with the noise-free kernel

# %%
reports.figure(results_dir, "fig4d")

# %% [markdown]
# ## Fig. 4(e): stable angle vs R/l_r, and the simulated mean |ψ_b| at Pe = 9.5

# %%
reports.figure(results_dir, "fig4e")

# %% [markdown]
# ## Every number of this section

# %%
reports.html_table(reports.metrics_table(metrics), "numbers")
