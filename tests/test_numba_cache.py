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
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", SCRIPT], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
        )
        for _ in range(2)
    ]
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


KMOD = """
from numba import njit


@njit(cache=True)
def f(x):
    return x * 2.0 + 1.0
"""

HEAL = r"""
import sys
sys.path.insert(0, sys.argv[1])
import kmod
from replicate import kernel_cache
print(kernel_cache.call(kmod.f, 2.0, modules=[kmod]))
"""


def test_a_damaged_kernel_cache_heals_itself(tmp_path):
    """Issue 27, item 9: a cache file cut short or overwritten made every later call fail with numba's
    raw pickle error; replicate.kernel_cache empties the index, warns in one line and compiles again."""
    (tmp_path / "kmod.py").write_text(KMOD)
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    def run(code):
        return subprocess.run(
            [sys.executable, "-c", code, str(tmp_path)], env=env, capture_output=True, text=True, timeout=300
        )
    assert run(HEAL).stdout.strip() == "5.0"
    for damage in (b"", b"\x80\x04garbage"):
        for f in (tmp_path / "cache").rglob("*.nbi"):
            f.write_bytes(damage)
        plain = run("import sys; sys.path.insert(0, sys.argv[1]); import kmod; kmod.f(2.0)")
        assert plain.returncode != 0 and "caching.py" in plain.stderr  # the failure healed below (the check can fail)
        healed = run(HEAL)
        assert healed.returncode == 0, healed.stderr
        lines = healed.stdout.strip().splitlines()
        assert (
            len(lines) == 2
            and lines[0].startswith("warning: numba's kernel cache could not be read (")
            and lines[1] == "5.0"
        ), lines
        assert lines[0].endswith("emptied the cache index of 1 kernels, compiling them again")
        assert run(HEAL).stdout.strip() == "5.0"  # rewritten: the next process loads it again
