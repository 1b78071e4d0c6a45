"""Fig. 8's map keeps every contact sample (issue 38: the wall-aligned band near pi/2 was dropped, and
so were the samples of a head in contact pointing away from the wall, |psi_b| > pi/2)."""
import numpy as np
import pytest

from replicate.figures import fig8


@pytest.mark.parametrize("width", [0.05, 0.1, 0.2, 0.3, 0.7])
def test_every_contact_sample_lands_in_a_psi_bin(width):
    """|psi_b| of a contact sample lies in [0, pi] (psi_b is an atan2): the bins hold every value of
    that range, the ends, pi/2 and the band (1.5, pi/2] that 0.1-rad multiples lost included."""
    edges = fig8.psi_edges(width)
    assert edges[0] == 0.0 and edges[-1] == pytest.approx(np.pi, abs=0) and np.all(np.diff(edges) > 0)
    assert abs(np.diff(edges)[0] - width) <= width / 2  # about the asked width
    psi = np.abs(np.random.default_rng(0).uniform(-np.pi, np.pi, 10_000))
    psi[:5] = [0.0, np.pi / 2, 1.55, 1.7, np.pi]
    H, _, _ = np.histogram2d(np.zeros_like(psi), psi, bins=[np.array([-1.0, 1.0]), edges])
    assert H.sum() == psi.size
