"""Numba's on-disk cache (cache=True) survives two processes compiling at once."""
import json
import os
import subprocess
import sys

SCRIPT = r"""
import json, numpy as np
from replicate import dynamics, geometry
tr = dynamics.simulate(geometry.square(40.0), dynamics.RodModel.from_peclet(13.0), 10.0, np.random.default_rng(3))
print(json.dumps([float(tr.centre[-1, 0]), float(tr.theta[-1])]))
"""


def test_two_processes_compile_into_one_cache(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    procs = [subprocess.Popen([sys.executable, "-c", SCRIPT], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    for p, (out, err) in zip(procs, outs):
        assert p.returncode == 0, err
    results = [json.loads(o.strip().splitlines()[-1]) for o, _ in outs]
    assert results[0] == results[1]
    cached = [f for _, _, fs in os.walk(tmp_path / "cache") for f in fs if f.endswith(".nbi")]
    assert cached, "no numba cache index written"
    # a third process loads from the cache and agrees
    out = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout.strip().splitlines()[-1]) == results[0]
