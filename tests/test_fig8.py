"""Fig. 8's map keeps every contact sample (issue 38: the wall-aligned band near pi/2 was dropped)."""
import numpy as np
import pytest

from replicate.figures import fig8


@pytest.mark.parametrize("width", [0.05, 0.1, 0.2, 0.3])
def test_the_psi_bins_cover_zero_to_pi_over_two(width):
    edges = fig8.psi_edges(width)
    assert edges[0] == 0.0 and edges[-1] == pytest.approx(np.pi / 2, abs=0) and np.all(np.diff(edges) > 0)
    assert abs(np.diff(edges)[0] - width) <= width / 2  # about the asked width
    psi = np.random.default_rng(0).uniform(0.0, np.pi / 2, 10_000)
    psi[:3] = [0.0, np.pi / 2, 1.55]  # the ends and the band that 0.1-rad multiples lost (1.5, pi/2]
    H, _, _ = np.histogram2d(np.zeros_like(psi), psi, bins=[np.array([-1.0, 1.0]), edges])
    assert H.sum() == psi.size
