"""The coarse-step scan's grid (replicate.coarse_step, issue 48 item 7): at least 20 steps from 0.1 to 4 s,
neighbours at most 1.25x apart, each under two samplings, one of which does not change with dt; and the
same numbers whatever the number of processes.  The design is config.yaml's (issue 50)."""
from dataclasses import replace

import numpy as np
import yaml

from replicate import checker
from replicate import coarse_step as cs
from replicate.provenance import ROOT

SCAN = cs.Scan.from_config(checker.load(yaml.safe_load((ROOT / "config.yaml").read_text())))


def test_the_grid_can_locate_a_window():
    d = np.array(SCAN.dts)
    assert len(d) >= 20 and d[0] == 0.1 and d[-1] == 4.0
    assert np.all(d[1:] / d[:-1] <= 1.25)
    assert len(SCAN.samplings) == 2 and len(cs.readings(SCAN)) == 2 * len(cs.READINGS)


def test_the_fixed_sampling_is_the_whole_multiple_of_dt_nearest_the_stated_interval():
    fixed = SCAN.fixed_s
    assert fixed == 2.5 and SCAN.samplings == ("every step", "every ~2.5 s")
    for dt in SCAN.dts:
        assert cs.every(SCAN, SCAN.samplings[0], dt) == 1
        k = cs.every(SCAN, SCAN.samplings[1], dt)
        assert k >= 1 and all(abs(k * dt - fixed) <= abs(j * dt - fixed) + 1e-12 for j in range(1, k + 3))
    # where dt is finer than the interval, the sampled interval stays within half a step of it
    assert all(abs(cs.every(SCAN, SCAN.samplings[1], dt) * dt - fixed) <= dt / 2 + 1e-12
               for dt in SCAN.dts if dt < fixed)


def test_the_scan_gives_the_same_numbers_in_one_or_two_processes():
    small = replace(SCAN, dts=(2.0, 4.0), rods=2, duration=400.0, resamples=20, seed=5)
    one = cs.as_metrics(small, cs.measure(small, jobs=1))
    two = cs.as_metrics(small, cs.measure(small, jobs=2))
    assert one == two and len(one) == 4 * 2 * len(cs.readings(small))
