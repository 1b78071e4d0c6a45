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
# # Movies S4-S6: the SPR model in the circle, the square and the polygon
#
# **What the paper shows.** Animations of the simulated rod (SI, "Movies"): circle R = 20 mm, square
# l = 40 mm and polygon, l_r = 15 mm, 600 s sampled at 4 fps and played at 40 fps.  No numbers: the
# movies show boundary following (all three), trapping at the concave corners (square, polygon) and,
# in the polygon, that the rod follows the walls but not across the convex corner.
#
# **What we show.** The same, drawn from frames our simulations recorded (one rod each, after its
# burn-in; `replicate.animation`).  The Pe of the paper's animations is not stated: each chamber's
# main simulations' (circle 9.5, square and polygon 13).  The numbers below are what a viewer sees:
# the head's time share in the corner and boundary regions over the 600 s of each movie.

# %% tags=["parameters"]
results_dir = "../../results"
targets = "movies"

# %%
import json
from pathlib import Path

from IPython.display import HTML, display

from replicate import reports

targets = targets.split(",")
metrics = reports.load_metrics(results_dir, targets)
movies = sorted(Path(results_dir, "movies").glob("S*.json"))
rows = []
for f in movies:
    m = json.loads(f.read_text())
    rows.append(
        f"<figure style='display:inline-block;margin:6px'><video controls preload='metadata' width='360' "
        f"poster='../movies/{m['movie']}.png' src='../movies/{m['movie']}.mp4'></video>"
        f"<figcaption>{m['movie']}: {m['read_back_frames']} frames, {m['read_back_s']:.1f} s at {m['fps']:g} fps "
        f"({m['simulated_s']:g} s simulated, a frame every {m['frame_interval_s']:g} s)</figcaption></figure>"
    )
display(HTML("".join(rows)))

# %% [markdown]
# ## Poster frames

# %%
reports.figure(results_dir, "movies")

# %% [markdown]
# ## Every number of this section

# %%
reports.html_table(reports.metrics_table(metrics), "numbers")
