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
# # Length fluctuations and corner trapping
#
# **What the paper claims.** At Pe = 13 the orientation at the corner, P(ψ_c), has Gaussian fits of
# mean 0.78 rad and sd 0.52 rad (rigid rod) or 0.44 rad (length fluctuations, D_l = 3.6 mm²/s); P(τ)
# is fitted by two exponentials, τ_a = 15 s below 35 s and τ_b = 58 s above (14 s and 56 s with length
# fluctuations); short stays have ψ_c near 0.18 and 1.39 rad (sd 0.23), long stays near the bisector,
# 0.79 rad (sd 0.45).  Length fluctuations bring the |ψ_b| map closer to the kinematic curve (Fig. 8).

# %% tags=["parameters"]
results_dir = "../../results"
targets = "fig8,fig9"

# %%
from IPython.display import Markdown, display

from replicate import figures, reports

targets = targets.split(",")
metrics = reports.load_metrics(results_dir, targets)
claims = reports.claims_table(results_dir, targets)
display(Markdown("**What we get.** " + reports.verdict_sentence(claims)))
reports.html_table(claims)

# %% [markdown]
# ## Fig. 8(b,c): |ψ_b| vs mod(s, l) without and with length fluctuations

# %%
reports.figure(results_dir, "fig8")

# %% [markdown]
# ## Fig. 9(b, d, e, f): orientation and trapping time at the corners

# %%
reports.figure(results_dir, "fig9")

# %% [markdown]
# ## The polygon chamber, and beyond the paper: the corner's interior angle
#
# The polygon (L-shape) is the model analogue of Fig. 1(d); `corner_angle` asks what the paper leaves
# open: how trapping depends on the corner's interior angle (regular polygons of side 40 mm, 60-150
# degrees, and hexagons with one corner of 90-108 degrees), how the arrival heading enters, and which
# noise frees the rod (docs/model.md, "Beyond the paper").  The escape from the vertex without
# translational noise under every wall rule is the target `corner_escapes`, built by name only
# (`snakemake --cores 2 corner_escapes`); its rows below fill in once it is built.  No paper numbers:
# the scorecard lists ours in its "beyond the paper" section, shown below.

# %%
for t in targets:
    if t not in ("fig8", "fig9"):
        display(Markdown(f"### {figures.heading(t)}\n\n{reports.caption(t, metrics.get(t))}"))
        display(reports.figure(results_dir, t))
        if figures.REGISTRY[t].SUPPLEMENT:  # the study's every panel (its article figure shows three)
            display(reports.figure(results_dir, f"{t}_si"))
display(Markdown(reports.beyond_markdown(results_dir)))

# %% [markdown]
# ## Every number of this section

# %%
reports.html_table(reports.metrics_table(metrics), "numbers")
