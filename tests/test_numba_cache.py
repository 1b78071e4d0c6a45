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


HEAL_EVERY = r"""
import numpy as np
from replicate import animation, fits, geometry
x = np.concatenate([np.random.default_rng(1).normal(0.3, 0.1, 400), np.random.default_rng(2).normal(1.2, 0.1, 400)])
mix = fits.normal_mixture(x, 2, seed=3, n_boot=2)
print("mixture", round(float(mix["mu1"].value), 6))
ch = geometry.square(40.0)
t = np.linspace(0, 10, 11)
head = np.stack([np.linspace(-5, 5, 11), np.zeros(11)], 1)
tail = head - np.array([7.5, 0.0])
sc = animation.scene(ch, head, tail, 1.0, 3.0, "t")
print("frame", int(sc.frame(3).sum()))
"""


def test_every_jitted_module_heals_a_damaged_cache(tmp_path):
    """Issue 51, item 5: the animation's kernels and the mixture fit's EM kernel read numba's cache the way the
    simulation does (replicate.kernel_cache.call): a damaged cache is emptied, said in one line, compiled again."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))

    def run():
        return subprocess.run([sys.executable, "-c", HEAL_EVERY], env=env, capture_output=True, text=True, timeout=600)

    first = run()
    assert first.returncode == 0, first.stderr[-3000:]
    want = [ln for ln in first.stdout.splitlines() if ln.startswith(("mixture", "frame"))]
    assert len(want) == 2, first.stdout
    for module in ("animation", "gaussian"):  # each damaged alone: each call site heals its own
        damaged = [f for f in (tmp_path / "cache").rglob("*.nbi") if f.name.startswith(module + ".")]
        assert damaged, module
        for f in damaged:
            f.write_bytes(b"\x80\x04garbage")
        healed = run()
        assert healed.returncode == 0, (module, healed.stderr[-3000:])
        assert [ln for ln in healed.stdout.splitlines() if ln.startswith(("mixture", "frame"))] == want, module
        warned = [ln for ln in healed.stdout.splitlines() if ln.startswith("warning: numba's kernel cache could not")]
        assert len(warned) == 1, (module, healed.stdout)
