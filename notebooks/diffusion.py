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
# # Rod dynamics with translational and rotational diffusion
#
# **What the paper claims.** With D_t = D_r l_r²/4 and Pe = v_r/(D_r l_r), the mean corner trapping
# time ⟨τ_sim⟩ in the 40 mm square rises with Pe and matches the experiment's 37 ± 8 s at Pe ≈ 13
# (Fig. 5).  Trajectories show three regimes: permanent trapping at high Pe, trapping and escape at
# Pe = 13, no boundary following at Pe = 1 (Fig. 7).  In the circle (Pe = 9.5) the rod moves along the
# wall, sometimes reversing (Fig. 6(b)).  Fig. 2(d) is experimental (head localised at the corners for
# l_w/l = 2, 1, 0.5); we show the model's analogue.
#
# **Where we differ, and why to look at the sensitivity study.** Our ⟨τ⟩ depends strongly on choices
# the paper does not state: the sampling interval and what ends a corner stay (docs/model.md, "The model and
# the choices the paper leaves open").  The numbers below are for the defaults in `config.yaml`.

# %% tags=["parameters"]
results_dir = "../../results"
targets = "fig5,fig6b,fig7,fig2d"

# %%
from IPython.display import Markdown, display

from replicate import reports

targets = targets.split(",")
metrics = reports.load_metrics(results_dir, targets)
claims = reports.claims_table(results_dir, targets)
display(Markdown("**What we get.** " + reports.verdict_sentence(claims)))
reports.html_table(claims)

# %% [markdown]
# ## Fig. 5: mean trapping time vs Pe

# %%
reports.figure(results_dir, "fig5")

# %% [markdown]
# ## Fig. 6(b): ten minutes in the circle

# %%
reports.figure(results_dir, "fig6b")

# %% [markdown]
# ## Fig. 7: three regimes in the square

# %%
reports.figure(results_dir, "fig7")

# %% [markdown]
# ## Fig. 2(d), model analogue: where the head is

# %%
reports.figure(results_dir, "fig2d")

# %% [markdown]
# ## Every number of this section

# %%
reports.html_table(reports.metrics_table(metrics), "numbers")
