"""The coarse-step scan's grid (replicate.coarse_step, issue 48 item 7): at least 20 steps from 0.1 to 4 s,
neighbours at most 1.25x apart, each under two samplings, one of which does not change with dt; and the
same numbers whatever the number of processes."""
import numpy as np

from replicate import coarse_step as cs


def test_the_grid_can_locate_a_window():
    d = np.array(cs.DTS)
    assert len(d) >= 20 and d[0] == 0.1 and d[-1] == 4.0
    assert np.all(d[1:] / d[:-1] <= 1.25)
    assert len(cs.SAMPLINGS) == 2 and len(cs.readings()) == 2 * len(cs.READINGS)


def test_the_fixed_sampling_is_the_whole_multiple_of_dt_nearest_the_stated_interval():
    for dt in cs.DTS:
        assert cs.every(cs.SAMPLINGS[0], dt) == 1
        k = cs.every(cs.SAMPLINGS[1], dt)
        assert k >= 1 and all(abs(k * dt - cs.FIXED_S) <= abs(j * dt - cs.FIXED_S) + 1e-12 for j in range(1, k + 3))
    # where dt is finer than the interval, the sampled interval stays within half a step of it
    assert all(abs(cs.every(cs.SAMPLINGS[1], dt) * dt - cs.FIXED_S) <= dt / 2 + 1e-12
               for dt in cs.DTS if dt < cs.FIXED_S)


def test_the_scan_gives_the_same_numbers_in_one_or_two_processes(monkeypatch):
    monkeypatch.setattr(cs, "DTS", (2.0, 4.0))
    one = cs.as_metrics(cs.measure(rods=2, duration=400.0, resamples=20, seed=5, jobs=1))
    two = cs.as_metrics(cs.measure(rods=2, duration=400.0, resamples=20, seed=5, jobs=2))
    assert one == two and len(one) == 4 * 2 * len(cs.readings())
