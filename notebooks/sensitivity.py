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
# # Which of the paper's unstated choices decide its numbers
#
# The paper leaves open the time step, the sampling interval of the analysis, what ends a corner
# stay, what counts as boundary contact, how the head-sliding rule is realised, the length bounds and
# the fit methods (docs/model.md).  The workflow varies one choice at
# a time around our defaults, everything else fixed, and measures the numbers that matter most.
# Effects under 3 standard errors are labelled "not significant".  This notebook only loads the
# study's results (`results/metrics/sensitivity.json`, `results/sensitivity/ranking.md`).

# %% tags=["parameters"]
results_dir = "../../results"
targets = "sensitivity"

# %%
from pathlib import Path

from IPython.display import Markdown, display

from replicate import reports

sens = reports.sensitivity_summary(results_dir)
tau = reports.variants_reaching(sens, "tau13", 37.0, 8.0)
reach = tau[tau["within"]]
display(
    Markdown(
        "**What the model as written gives, and what moves it.** The paper reports ⟨τ⟩ = 37 ± 8 s at Pe = 13. "
        f"Our default gives {sens['points']['default']['numbers']['tau13']['value']:.3g} s. "
        + (
            "Single choices that bring it into the paper's band: "
            + ", ".join(f"{r.choice} = {r.value} ({r.tau13:.3g} s)" for r in reach.itertuples())
            + "."
            if len(reach)
            else "No single choice in the study brings it into the paper's band."
        )
    )
)
reports.html_table(tau)

# %% [markdown]
# ## Every number under every choice

# %%
reports.figure(results_dir, "sensitivity")

# %% [markdown]
# ## Convergence in the time step

# %%
reports.figure(results_dir, "sensitivity_dt")

# %% [markdown]
# ## Ranking of the choices and every effect

# %%
reports.markdown_html(Path(results_dir, "sensitivity", "ranking.md").read_text())

# %% [markdown]
# ## The scorecard under each protocol

# %%
reports.html_table(reports.scorecard_protocols(results_dir))
