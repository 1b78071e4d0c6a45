"""Research tool: rods started at a corner's vertex with D_t = 0, at several time steps
(``python -m replicate.dev.corner_escapes``; docs/model.md, "Beyond the paper").  Not part of any target."""
from __future__ import annotations

import numpy as np

from .. import dynamics, geometry
from ..figures.corner_angle import _exits, _left_share


def vertex_escapes_by_dt(
    n: int = 4,
    dts=(0.01, 0.005, 0.0025, 0.00125),
    lanes: int = 64,
    duration: float = 300.0,
    seed: int = 7,
    Pe: float = 13.0,
    d_c: float = 3.0,
) -> list[dict]:
    """How many rods started at the vertex with D_t = 0 leave the corner region within ``duration``,
    at several time steps: is the escape without translational noise a property of the model or
    of the discretisation?  (Not part of the target; docs/model.md, "Beyond the paper".)
    ``python -m replicate.dev.corner_escapes``."""
    ch = geometry.square(40.0) if n == 4 else geometry.polygon(geometry.regular_vertices(n, 40.0))
    out = []
    for dt in dts:
        m = dynamics.RodModel.from_peclet(Pe, dt=dt, D_t=0.0)
        run = dynamics.simulate_lanes(ch, m, duration, np.random.default_rng(seed), lanes, record_interval=0.1,
                                      initial=dynamics.start_states(ch, m, "vertex", lanes))
        fr = [
            {"t": r.t, "centre": r.centre, "theta": r.theta, "length": r.length}
            for r in (run.lane(i) for i in range(lanes))
        ]
        first, _ = _exits(fr, ch.vertices[ch.corners[0]], d_c)
        est = _left_share(first, duration)
        out.append(
            {
                "dt": dt,
                "left": int(np.isfinite(first).sum()),
                "lanes": lanes,
                "share": est.value,
                "ci": (est.ci_low, est.ci_high),
            }
        )
    return out


if __name__ == "__main__":
    for row in vertex_escapes_by_dt():
        print(f"dt = {row['dt']:g} s: {row['left']} of {row['lanes']} rods left within 300 s, share {row['share']:.3f} "
              f"[{row['ci'][0]:.3f}, {row['ci'][1]:.3f}]")

