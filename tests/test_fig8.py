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


@pytest.mark.parametrize("width", [0.05, 0.1, 0.3, 5.0])
def test_covering_edges_hold_every_value_of_the_other_histograms(width):
    """fig9's P(psi_c) and P(tau) and corner_angle's P(psi_c - psi_bis) bins (fits.covering_edges): the
    paper's range, extended by whole bins until every value is in one; the same width throughout."""
    from replicate import fits

    rng = np.random.default_rng(1)
    data = np.concatenate([rng.uniform(-np.pi, np.pi, 5000), [-np.pi, np.pi, 1e3 * width, -2.0]])
    e = fits.covering_edges(-np.pi / 2, np.pi, width, data)
    assert e[0] <= data.min() and e[-1] >= data.max() and np.allclose(np.diff(e), width)
    assert np.histogram(data, bins=e)[0].sum() == data.size
    inside = fits.covering_edges(0.0, 200.0, 5.0, [3.0, 107.0])  # data inside the range: the range itself
    assert inside[0] == 0.0 and inside[-1] == 200.0 and len(inside) == 41
