"""How the fig8 target is drawn: its plot data and metrics (replicate.figures.fig8.measure) -> a matplotlib figure.

Apart from the measurement, so restyling a panel reruns the plot only."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData, Tagged


@dataclass(frozen=True)
class Plot(PlotData):
    """What ``replicate.figures.fig8.measure`` hands the drawing: the (s, psi_b) histogram per run (``Dl0``,
    ``Dl3.6``), its bin edges and the kinematic curve."""

    H: Tagged
    bins_p: np.ndarray
    bins_s: np.ndarray
    s_curve: np.ndarray
    psi_curve: np.ndarray



def draw(data, metrics):
    from matplotlib.colors import LogNorm

    plt = plotting.pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(8.6, 3.4), sharey=True)
    # one logarithmic colour scale for both panels (the density spans decades: on a linear scale the
    # corner pixels saturate it and most of the map is white), shown by a colour bar
    Hs = [data.H[t] for t in ("Dl0", "Dl3.6")]
    pos = [h[h > 0] for h in Hs]
    vmin = min(float(p.min()) for p in pos if p.size) if any(p.size for p in pos) else 1e-6
    vmax = max(float(h.max()) for h in Hs) if Hs else 1.0
    norm = LogNorm(vmin=max(vmin, vmax * 1e-4), vmax=vmax)
    for ax, tag, title in ((axs[0], "Dl0", "(b) $D_l$ = 0"), (axs[1], "Dl3.6", "(c) $D_l$ = 3.6 mm$^2$/s")):
        H = data.H[tag]
        mesh = ax.pcolormesh(data.bins_s, data.bins_p, H.T, cmap="Greys", shading="flat", norm=norm)
        ax.plot(
            data.s_curve, data.psi_curve, **plotting.PAPER_STYLE,
            label="paper Eq. (5), $s(0)=0$, $\\psi_b(0)=0.01$",
        )
        f = plotting.value(metrics, f"fraction_below_curve_{tag}")
        ax.set(
            xlabel="mod($s$, $l$) (mm)", title=f"Fig. 8{title}; {100 * f:.0f} % below curve" if f is not None else title
        )
    # up to the top of the highest bin with samples in either panel (the bins reach pi: every sample is
    # in one), with the paper's axis end pi/2 marked
    rows = [i for H in Hs for i in range(H.shape[1]) if H[:, i].any()]
    top = float(data.bins_p[max(rows) + 1]) if rows else 0.5 * float(data.bins_p[-1])
    for ax in axs:
        ax.axhline(0.5 * np.pi, color="tab:cyan", lw=1.2, ls=":",
                   label=r"$|\psi_b| = \pi/2$, the paper's axis end: above it the head points away from the wall")
        ax.set_ylim(0.0, max(top, 0.5 * np.pi))
    axs[0].set_ylabel(r"$|\psi_b|$ (rad)")
    fig.colorbar(mesh, ax=list(axs), label=r"probability density (mm$^{-1}$ rad$^{-1}$)", pad=0.02)
    # below the panels: the map fills them
    fig.legend(*axs[0].get_legend_handles_labels(), loc="outside lower center", ncol=2, fontsize=8)
    return fig

