"""How the movies target is drawn: its plot data and metrics (replicate.figures.movies.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

from .. import plotting
from ..figures import movies as spec
from ..plotdata import PlotData, Tagged


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.movies.measure`` hands the contact sheet and rule render_movies, by movie
    (``S4``, ``S5``, ``S6``): the head and tail at each frame (mm), the frames' times (s), the chamber's spec
    (JSON) and the title; the frame interval (s), d_c (mm), the trail's length (s) and the pixels per mm."""

    head: Tagged
    tail: Tagged
    t: Tagged
    chamber: Tagged
    title: Tagged
    interval: float
    d_c: float
    trail_s: float
    px_per_mm: float



def _share(m: dict) -> str:
    """A time share with its se, or alone where it has no interval (replicate.fits.units)."""
    return f"{m['value']:.2f}" if m["se"] is None else f"{m['value']:.2f} ± {m['se']:.2f}"


def draw(data, metrics):
    """Contact sheet: the three poster frames (the last frame of each movie, trail included)."""
    plt = plotting.pyplot()
    fig, axs = plt.subplots(1, 3, figsize=(12, 4.6))
    for ax, mv in zip(axs, spec.MOVIES):
        sc = spec.scene(data, mv)
        ax.imshow(sc.frame(len(sc.head) - 1), interpolation="antialiased")
        ax.set_axis_off()
        cs, bs = metrics["metrics"].get(f"{mv}_corner_share"), metrics["metrics"][f"{mv}_boundary_share"]
        corners = f"corners {_share(cs)}" if cs else "no corners"
        ax.set_title(f"{mv}: {corners}, boundary {_share(bs)}\n(the head's time shares over the 600 s"
                     + (";\nno interval: one rod, < 16 blocks)" if bs["se"] is None else ")"), fontsize=9)
    fig.suptitle("Movies S4-S6: poster frames (t = 600 s; rod black, head red, head trail of the last 30 s; "
                 "boundary region blue, concave corners orange)", fontsize=10)
    return fig

