"""Workflow smoke tests on tests/tiny.yaml: dry run, a bad config, one real target, --cores 1 vs 2."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import copy_checkout

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
CONFIGS = ["--configfile", str(ROOT / "config.yaml"), str(ROOT / "tests" / "tiny.yaml")]


def smk(*args, cwd=None, configs=CONFIGS, timeout=900):
    cmd = SNAKEMAKE + ["-s", str(ROOT / "Snakefile"), *configs, *args]
    if cwd is not None:
        cmd += ["--directory", str(cwd)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=ROOT)


def test_dry_run_plans_all_figures_with_the_default_config(tmp_path):
    r = smk("-n", "all_figures", cwd=tmp_path, configs=["--configfile", str(ROOT / "config.yaml")])
    assert r.returncode == 0, r.stderr[-3000:]
    out = r.stdout + r.stderr
    for rule in ("simulate_rod", "analyse_experiment", "measure_target", "plot_target", "all_figures"):
        assert rule in out


def test_bad_config_fails_before_any_job(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("model:\n  dt_s: -1\n")
    r = smk("--cores", "1", "fig5", cwd=tmp_path, configs=CONFIGS + [str(bad)])
    assert r.returncode != 0
    assert "config key model.dt_s: got -1, allowed: a number > 0" in r.stderr + r.stdout
    assert not (tmp_path / "results").exists()


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """fig6b and fig5 from the tiny config, once with --cores 1 and once with --cores 2."""
    dirs = {}
    for cores in (1, 2):
        d = tmp_path_factory.mktemp(f"cores{cores}")
        r = smk("--cores", str(cores), "fig5", "fig6b", cwd=d)
        assert r.returncode == 0, (r.stdout + r.stderr)[-4000:]
        dirs[cores] = d
    return dirs


def test_real_target_outputs(built):
    d = built[2]
    for t in ("fig5", "fig6b"):
        for ext in ("png", "pdf"):
            assert (d / "results" / "figures" / f"{t}.{ext}").stat().st_size > 1000
        m = json.loads((d / "results" / "metrics" / f"{t}.json").read_text())
        assert m["target"] == t and m["seeds"] and m["config_hash"]
        for name, v in m["metrics"].items():
            assert set(v) >= {"value", "ci_low", "ci_high", "se", "n", "unit", "method"}, name
    assert (d / "results" / "benchmarks" / "simulate").exists()
    assert any((d / "results" / "logs" / "simulate").rglob("*.log"))


def test_cores_1_and_2_give_identical_metrics(built):
    for t in ("fig5", "fig6b"):
        a = json.loads((built[1] / "results" / "metrics" / f"{t}.json").read_text())
        b = json.loads((built[2] / "results" / "metrics" / f"{t}.json").read_text())
        assert a["metrics"] == b["metrics"] and a["seeds"] == b["seeds"]


def test_nothing_to_do_when_up_to_date(built):
    r = smk("-n", "fig5", cwd=built[2])
    assert r.returncode == 0
    assert "Nothing to be done" in r.stdout + r.stderr


def test_plot_only_change_reruns_only_the_plot(tmp_path):
    """Restyling (a change to plotting.py) reruns plot jobs only, never a simulation or a fit.

    The copy of the workflow also shows that jobs run their own checkout's code:
    this venv's editable install points at ROOT, yet the copy's jobs import the copy's src/.
    """
    repo = copy_checkout(tmp_path / "copy of repo")  # a space in the path, too
    cfgs = ["--configfile", str(repo / "config.yaml"), str(repo / "tests" / "tiny.yaml")]
    def run(*a):
        return subprocess.run(
            SNAKEMAKE + ["-s", str(repo / "Snakefile"), *cfgs, *a],
            capture_output=True, text=True, cwd=repo, timeout=600,
        )
    r = run("--cores", "2", "fig6b")
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    m = json.loads((repo / "results" / "metrics" / "fig6b.json").read_text())
    assert Path(m["package"]) == (repo / "src" / "replicate").resolve()
    assert m["git_commit"] == "unknown"  # the copy is no git checkout: not this checkout's commit
    r = run("-n", "fig6b")
    assert "Nothing to be done" in r.stdout + r.stderr, (r.stdout + r.stderr)[-3000:]
    plotting = repo / "src" / "replicate" / "plotting.py"
    plotting.write_text(plotting.read_text() + "\n# restyled\n")
    r = run("-n", "fig6b")
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert "plot_target" in out
    for rule in ("simulate_rod", "analyse_experiment", "measure_target", "compile_kernels"):
        assert f"rule {rule}" not in out, out[-3000:]
    # so does a change to the figure's drawing (issue 23: the drawing is no input of its measurement)
    r = run("--cores", "2", "fig6b")
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    drawing = repo / "src" / "replicate" / "drawings" / "fig6b.py"
    drawing.write_text(drawing.read_text() + "\n# restyled\n")
    out = run("-n", "fig6b").stdout
    assert "rule plot_target" in out, out[-3000:]
    for rule in ("simulate_rod", "analyse_experiment", "measure_target"):
        assert f"rule {rule}" not in out, out[-3000:]
    # a change to a figure's module reruns that figure's measurement and plot, nothing else
    r = run("--cores", "2", "fig6b")
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    module = repo / "src" / "replicate" / "figures" / "fig6b.py"
    module.write_text(module.read_text() + "\n# edited\n")
    out = run("-n", "fig6b").stdout
    assert "target=fig6b" in out and "rule measure_target" in out and "rule plot_target" in out, out[-3000:]
    assert "rule simulate_rod" not in out and "rule analyse_experiment" not in out, out[-3000:]
    from replicate import provenance  # the other figures' rules do not depend on it (this checkout's package)

    figs = ROOT / "src" / "replicate" / "figures"
    assert str((figs / "fig6b.py").resolve()) not in provenance.sources(figs / "fig5.py")
    assert str((figs / "fig5.py").resolve()) in provenance.sources(figs / "fig7.py")  # fig7 uses fig5's sweep
    _add_a_toy_figure(repo, cfgs)


TOY = '''"""A toy figure: the fraction of time the head spends in contact, in a circle run of its own."""
import numpy as np

from ..fits import across_shards, metric

SECTION = "diffusion"
CAPTION = "Toy figure: share of the time the head is in contact with the circular wall."
ANALYSED = ("run",)
FRAMES = ()
CONFIG_SCHEMA = {"type": "object", "additionalProperties": False, "required": ["Pe", "duration_s"],
                 "properties": {"Pe": {"type": "number", "exclusiveMinimum": 0},
                                "duration_s": {"type": "number", "exclusiveMinimum": 0}}}


def runs(cfg, add):
    t = cfg["targets"]["toy"]
    circle = cfg["chambers"]["circle20"]
    return {"run": add(f"toy_pe{t['Pe']:g}", chamber=circle, Pe=t["Pe"], length_fluctuations=False, n_shards=1,
                       duration_s=t["duration_s"], record_interval_s="sampling", lanes=2)}


def measure(ctx, A, F):
    a = A["run"]
    est = across_shards(a["contact_fraction"], "", "fraction of samples with the head in contact")
    return {"contact_fraction": metric(est, "toy")}, {"per_rod": np.asarray(a["contact_fraction"], float)}
'''

TOY_DRAWING = '''"""How the toy figure is drawn."""
from dataclasses import dataclass

import numpy as np

from .. import plotting
from ..plotdata import PlotData


@dataclass(frozen=True)
class Plot(PlotData):
    """What the toy's measurement hands its drawing: the contact fraction of each rod."""

    per_rod: np.ndarray


def draw(d, m):
    plt = plotting.pyplot()
    fig, ax = plt.subplots()
    ax.plot(d.per_rod, "o", label="per rod")
    ax.set(xlabel="rod", ylabel="contact fraction")
    ax.legend()
    return fig
'''


def _write_the_toy_figure(repo):
    """The toy's module and drawing; the registry file, its text and the line the toy's goes after."""
    (repo / "src" / "replicate" / "figures" / "toy.py").write_text(TOY)
    (repo / "src" / "replicate" / "drawings" / "toy.py").write_text(TOY_DRAWING)
    reg = repo / "src" / "replicate" / "figures" / "registry.py"
    text = reg.read_text()
    line = '    "fig9": import_module(".fig9", PACKAGE),\n'
    assert line in text
    return reg, text, line


def test_a_toy_figure_builds_under_every_declared_scenario(tmp_path):
    """Issue 52, item 3: a figure whose run records at ``"sampling"`` (replicate.plan.SAMPLING) needs no knowledge
    of the declared scenarios: its figure builds under each of them (one build of every root's toy.png), each
    run recording at that scenario's sampling interval for whole frames."""
    repo = copy_checkout(tmp_path / "repo")
    reg, text, line = _write_the_toy_figure(repo)
    reg.write_text(text.replace(line, line + '    "toy": import_module(".toy", PACKAGE),\n'))
    # its entry in config.yaml itself, as the recipe says (docs/development.md, "Adding a figure", step 4)
    conf = repo / "config.yaml"
    text = conf.read_text()
    assert text.count("\ntargets:\n") == 1
    conf.write_text(text.replace("\ntargets:\n", "\ntargets:\n  toy: {Pe: 30.0, duration_s: 400.0}\n"))
    cfg = yaml.safe_load(conf.read_text())
    roots = ["results"] + [f"results/scenarios/{n}" for n in cfg["scenarios"]]
    assert len(roots) > 10
    figs = [f"{x}/figures/toy.png" for x in roots]
    r = subprocess.run(SNAKEMAKE + ["-s", str(repo / "Snakefile"), "--cores", "2", *figs,
                                    "--configfile", str(conf)],
                       capture_output=True, text=True, cwd=repo, timeout=900)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    specs = [json.loads(p.read_text()) for p in (repo / "results" / "sim").glob("toy_pe30-*/spec.json")]
    for spec in specs:  # whole frames, the duration asked for rounded up
        rec, dur = spec["record_interval_s"], spec["shard_duration_s"]
        assert abs(dur / rec - round(dur / rec)) < 1e-6 and 400.0 <= dur < 400.0 + rec + 1e-9, spec
    for root in roots:
        m = json.loads((repo / root / "metrics" / "toy.json").read_text())
        assert m["metrics"]["contact_fraction"]["n"] == 2
        assert (repo / root / "figures" / "toy.png").stat().st_size > 1000
        # its run recorded at its own sampling interval
        assert m["analysis"]["sample_interval_s"] in {s["record_interval_s"] for s in specs}, root


def _add_a_toy_figure(repo, cfgs):
    """Adding a figure = its module, its drawing, one registry line and one config entry (docs/development.md, "Adding a
    figure")."""
    def run(*a, extra=()):
        return subprocess.run(
            SNAKEMAKE + ["-s", str(repo / "Snakefile"), *a, *cfgs, *extra],
            capture_output=True,
            text=True,
            cwd=repo,
            timeout=600,
        )
    built = run("--cores", "2", "fig6b")  # fig6b up to date (its module was edited above)
    assert built.returncode == 0, (built.stdout + built.stderr)[-3000:]
    reg, text, line = _write_the_toy_figure(repo)
    reg.write_text(text.replace(line, line + '    "toy": import_module(".toy", PACKAGE),\n'))
    entry = repo / "toy.yaml"
    entry.write_text("targets:\n  toy: {Pe: 30.0, duration_s: 400.0}\n")
    # issue 52, item 3: registering a figure reruns no other figure's measurement (nor its plot)
    again = run("-n", "fig6b", extra=[str(entry)])
    assert again.returncode == 0 and "rule measure_target" not in again.stdout, again.stdout[-3000:]
    assert "rule plot_target" not in again.stdout, again.stdout[-3000:]
    bad = run("-n", "toy")  # the figure's config entry is required, and validated by its CONFIG_SCHEMA
    assert bad.returncode != 0 and "config key targets.toy: 'Pe' is a required property" in bad.stdout + bad.stderr
    r = run("--cores", "2", "toy", extra=[str(entry)])  # the three config files in one --configfile
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    m = json.loads((repo / "results" / "metrics" / "toy.json").read_text())
    assert m["roles"] == {"run": "toy_pe30"} and m["metrics"]["contact_fraction"]["n"] == 2
    assert (repo / "results" / "figures" / "toy.png").stat().st_size > 1000


def test_truncated_shard_is_named_removed_and_rebuilt(built, tmp_path):
    """Issue 12, item 7: a shard cut to half its size (old mtime kept) is not trusted: named, rebuilt,
    and the analysis built from it again is the same, sample for sample."""
    from replicate import simio

    d = tmp_path / "run"
    shutil.copytree(built[2], d, ignore=shutil.ignore_patterns(".snakemake"))
    (key,) = [p.name for p in (d / "results" / "sim").glob("sweep_pe4-*")]  # the run's cache key (replicate.scenarios)
    (analysed,) = [p.name for p in (d / "results" / "analysis").glob(f"{key}-a*.npz")]
    shard = d / "results" / "sim" / key / "shard0.npz"
    st = shard.stat()
    data = shard.read_bytes()
    shard.write_bytes(data[: len(data) // 2])
    os.utime(shard, ns=(st.st_atime_ns, st.st_mtime_ns))
    part = shard.parent / ".shard0.npz.k1ll3d.part"  # what a SIGKILL during a save leaves (item 11)
    part.write_bytes(data[:100])
    r = smk("--cores", "2", f"results/analysis/{analysed}", cwd=d)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert f"damaged shard results/sim/{key}/shard0.npz" in out
    assert (
        f"removed results/sim/{key}/.shard0.npz.k1ll3d.part, left by an interrupted write" in out and not part.exists()
    )
    assert simio.shard_damage(shard) is None
    a = simio.load_npz(built[2] / "results" / "analysis" / analysed)
    b = simio.load_npz(d / "results" / "analysis" / analysed)
    for k in a:
        if k != "shard_meta":  # holds the run's wall time
            assert np.array_equal(a[k], b[k]), k


def test_an_edited_spec_record_is_rewritten_by_the_next_run(built, tmp_path):
    """Issue 39, item 12: a shard folder's spec.json, edited to say other physics, is rewritten from the
    plan by the next Snakemake run that has a job to do (onstart: Snakemake runs none when nothing is to
    be done; here the fig5 plot is missing), and the run says so; an intact one is left as it is."""
    d = tmp_path / "run"
    shutil.copytree(built[2], d, ignore=shutil.ignore_patterns(".snakemake"))
    records = sorted((d / "results" / "sim").glob("*/spec.json"))
    assert len(records) >= 2
    edited, intact = records[0], records[1]
    good, before = edited.read_text(), intact.stat().st_mtime_ns
    assert '"lanes": ' in good
    edited.write_text(good.replace('"lanes": ', '"lanes_edited": '))
    (d / "results" / "figures" / "fig5.png").unlink()  # a job to do: the plot
    r = smk("--cores", "1", "fig5", cwd=d)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    rel = edited.relative_to(d)
    assert f"{rel} did not say what its key stands for: rewritten from the plan" in out, out[-3000:]
    assert edited.read_text() == good and intact.stat().st_mtime_ns == before


def test_a_late_writer_of_other_physics_cannot_change_a_later_run(built, tmp_path):
    """Issue 27, item 2: a shard that a killed run's orphaned job wrote for other physics (here: another
    run's shard moved over it, its old mtime kept) is checked against the plan's spec at parse time:
    named, rebuilt, and the analysis is the genuine one, sample for sample.  Read directly, the
    analysis refuses it."""
    from replicate import analysis, simio

    d = tmp_path / "run"
    shutil.copytree(built[2], d, ignore=shutil.ignore_patterns(".snakemake"))
    (key,) = [p.name for p in (d / "results" / "sim").glob("sweep_pe4-*")]
    (other,) = [p.name for p in (d / "results" / "sim").glob("sweep_pe60-*")]
    (analysed,) = [p.name for p in (d / "results" / "analysis").glob(f"{key}-a*.npz")]
    shard = d / "results" / "sim" / key / "shard0.npz"
    st = shard.stat()
    shutil.copyfile(d / "results" / "sim" / other / "shard0.npz", shard)
    os.utime(shard, ns=(st.st_atime_ns, st.st_mtime_ns))
    spec = json.loads((shard.parent / "spec.json").read_text())
    assert "other settings than the plan's run 'sweep_pe4'" in simio.shard_damage(shard, spec, 0)
    with pytest.raises(ValueError, match="is not shard 0 of run 'sweep_pe4'"):
        analysis.analyse_files(spec, [str(shard)], {}, tmp_path / "x.npz")
    r = smk("--cores", "2", f"results/analysis/{analysed}", cwd=d)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert f"damaged shard results/sim/{key}/shard0.npz (it holds run 'sweep_pe60'" in out, out[-3000:]
    assert simio.shard_damage(shard, spec, 0) is None
    a = simio.load_npz(built[2] / "results" / "analysis" / analysed)
    b = simio.load_npz(d / "results" / "analysis" / analysed)
    for k in a:
        if k != "shard_meta":
            assert np.array_equal(a[k], b[k]), k


def test_corrupted_shard_is_named_when_read(tmp_path):
    """A shard whose bytes changed inside a member fails its CRC-32 when read: named and removed."""
    from replicate import simio

    p = tmp_path / "shard0.npz"
    simio.save_npz(p, **{k: np.arange(1000.0) for k in simio.SHARD_ARRAYS[:-1]}, meta=np.array("{}"))
    raw = bytearray(p.read_bytes())
    raw[len(raw) // 3] ^= 0xFF
    p.write_bytes(bytes(raw))
    assert simio.shard_damage(p) is None  # the directory is intact: only reading finds it
    with pytest.raises(simio.DamagedFile, match="shard0.npz: damaged"):
        simio.load_npz(p)
    assert not p.exists()
