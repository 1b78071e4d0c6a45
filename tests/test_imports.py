"""The package's floors (issue 23, item 5): its import graph, imports inside functions included, has no cycle.

Edges: every ``import``/``from ... import`` anywhere in a module (functions too, where a cycle hides),
``from . import x`` as an import of the module ``x``, and the figure registry's
``import_module(".x", __name__)`` calls.  Importing ``P.x`` runs the package ``P``'s ``__init__``
first, so it is an edge to ``P`` as well, except from inside ``P`` itself (its own ``__init__`` is
already running).
"""
import ast
from pathlib import Path

from replicate import provenance

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "replicate"


def _module_of(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _graph() -> dict[str, set[str]]:
    files = {_module_of(f): f for f in PACKAGE.rglob("*.py")}
    graph = {}
    for mod, f in files.items():
        pkg = mod.split(".") if f.name == "__init__.py" else mod.split(".")[:-1]
        found = set(provenance._imports(f))  # every import statement, functions included
        for node in ast.walk(ast.parse(f.read_text())):
            if (
                isinstance(node, ast.Call)
                and getattr(node.func, "id", getattr(node.func, "attr", None)) == "import_module"
                and node.args
                and isinstance(node.args[0], ast.Constant)
                and str(node.args[0].value).startswith(".")
            ):
                found.add(".".join(pkg) + node.args[0].value)
        edges = set()
        for m in found:
            parts = m.split(".")
            for i in range(2, len(parts) + 1):  # the module and every package above it that runs first
                name = ".".join(parts[:i])
                if name in files and name != mod and not mod.startswith(name + "."):
                    edges.add(name)
        graph[mod] = edges
    return graph


def _cycle(graph):
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                c = visit(m)
                if c:
                    return c
        state[n] = 2
        stack.pop()
        return None

    for n in sorted(graph):
        if n not in state:
            c = visit(n)
            if c:
                return c
    return None


def test_the_package_import_graph_has_no_cycle():
    g = _graph()
    assert "replicate.base" in g and not g["replicate.base"], "the ground floor imports nothing of the project"
    cycle = _cycle(g)
    assert cycle is None, " -> ".join(cycle)


#: the package's subpackages: each one node of the package-level graph (the modules at the top, one node each)
SUBPACKAGES = ("readings", "records", "figures", "drawings", "dynamics", "fits", "shapes", "dev")


def _package_graph(graph):
    def node(m):
        parts = m.split(".")
        return ".".join(parts[:2]) if len(parts) > 1 and parts[1] in SUBPACKAGES else m

    out = {}
    for m, deps in graph.items():
        out.setdefault(node(m), set()).update(node(d) for d in deps if node(d) != node(m))
    return out


def test_the_package_level_graph_has_no_cycle():
    """Issue 50, item 4: with each subpackage one node, no cycle (the readings search's tools read config.yaml
    through the checker, so the checker imports nothing of replicate.readings: its section's check is in
    replicate.choices)."""
    assert set(SUBPACKAGES) == {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}
    g = _package_graph(_graph())
    cycle = _cycle(g)
    assert cycle is None, " -> ".join(cycle)
    assert _package_graph({"replicate.a": {"replicate.readings.x"}, "replicate.readings.x": {"replicate.a"}}) == {
        "replicate.a": {"replicate.readings"}, "replicate.readings": {"replicate.a"}}  # (the check can fail)


def test_the_search_imports_nothing_of_the_record_that_checks_it():
    """Issue 50, item 4: replicate.readings is the search; its committed record's modules and command-line
    tools are replicate.records, which reads the search, never the other way."""
    g = _package_graph(_graph())
    assert "replicate.readings" in g["replicate.records"]
    assert "replicate.records" not in g["replicate.readings"], g["replicate.readings"]
    tools = {p.stem for p in (PACKAGE / "readings").glob("*.py")}
    assert not tools & {"record", "verify", "families", "sealing", "fingerprints"}, tools


def test_the_cycle_finder_finds_a_cycle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


def _function_imports(source: str, name: str) -> list[str]:
    """The imports of this package's own modules inside a function of ``source`` (the file ``name``)."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for n in ast.walk(node):
                if (isinstance(n, ast.ImportFrom) and (n.level or (n.module or "").startswith("replicate"))) or (
                        isinstance(n, ast.Import) and any(a.name.startswith("replicate") for a in n.names)):
                    out.append(f"{name}:{n.lineno}: {ast.unparse(n)}")
    return out


def test_no_function_imports_a_module_of_the_package():
    """A module's project imports are at its top, where a reader (and the import graph) sees them: an
    import inside a function hid a cycle or a broken floor.  Lazy imports of third-party libraries (to
    cut a job's start-up) are not counted."""
    found = [m for f in sorted(PACKAGE.rglob("*.py")) for m in _function_imports(f.read_text(), f.name)]
    assert not found, "\n".join(found)
    probe = "import numpy\n\ndef f():\n    import scipy\n    from . import geometry\n    import replicate.plan\n"
    assert _function_imports(probe, "probe.py") == ["probe.py:5: from . import geometry",
                                                    "probe.py:6: import replicate.plan"]  # (the check can fail)


def test_config_imports_nothing_above_the_ground_floor():
    """replicate.config holds the schema machinery and the core sections' checks; the whole check
    (each feature's, the scenarios', the plans) is replicate.checker, the top floor of the check."""
    g = _graph()
    floor = {"replicate.base", "replicate.choices", "replicate.geometry", "replicate.walls", "replicate.shapes"}
    assert g["replicate.config"] <= floor, g["replicate.config"]
    assert {"replicate.config", "replicate.figures", "replicate.plan"} <= g["replicate.checker"]
    below = {m for m, deps in g.items() if "replicate.checker" in deps}
    assert below <= {"replicate.records.families", "replicate.records.record", "replicate.records.verify",
                     "replicate.dev.convergence", "replicate.dev.dt_scan", "replicate.workflow_plan"}, below


def test_the_library_never_imports_dev():
    """Issue 50: replicate.dev holds the developers' measurements (bench, scans for a closing note); nothing the
    workflow runs imports them (the coarse-step scan took its stays from dev.realisation)."""
    g = _graph()
    assert "replicate.dev.realisation" in g and "replicate.coarse_step" in g
    found = sorted(f"{m} -> {d}" for m, deps in g.items() if not m.startswith("replicate.dev")
                   for d in deps if d.startswith("replicate.dev"))
    assert not found, found


def test_a_rule_depends_on_the_kernel_only_where_it_runs_it():
    """Issue 23, item 5: file I/O (simio) and running a shard (shards) are apart, so editing the kernel
    reruns no plot, no fit and no analysis of a figure that does not run the kernel itself."""
    scripts = PACKAGE.parents[1] / "workflow" / "scripts"
    figs = PACKAGE / "figures"
    kernel = {str(p) for p in (PACKAGE / "dynamics").glob("*.py")}
    assert len(kernel) >= 5
    for script, module in (
        ("plot.py", "fig9.py"),
        ("measure.py", "fig9.py"),
        ("plot.py", "fig5.py"),
        ("analyse.py", None),
        ("sensitivity_point.py", None),
        ("scorecard.py", None),
    ):
        deps = provenance.sources(scripts / script, *([figs / module] if module else []))
        assert kernel.isdisjoint(deps), (script, module)
    assert kernel <= set(provenance.sources(scripts / "simulate.py"))  # (the check can fail)


def test_a_drawing_is_an_input_of_its_plot_only():
    """Issue 23: editing fig9's drawing reruns fig9's plot, not its measurement, another figure's plot or
    a sensitivity point."""
    scripts = PACKAGE.parents[1] / "workflow" / "scripts"
    figs, drawings = PACKAGE / "figures", PACKAGE / "drawings"
    drawing = str(drawings / "fig9.py")
    for script, modules in (("measure.py", [figs / "fig9.py"]), ("sensitivity_point.py", []), ("sensitivity.py", []),
                            ("readings_refine.py", []), ("scorecard.py", []), ("analyse.py", [])):
        assert drawing not in provenance.sources(scripts / script, *modules), script
    assert str(PACKAGE / "plotting.py") in provenance.sources(drawings / "fig9.py")  # (the check can fail)
    for f in figs.glob("*.py"):  # no figure module draws: matplotlib's toolbox is the drawings' only
        assert str(PACKAGE / "plotting.py") not in provenance.sources(f), f.name


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def _private_uses(path: Path, modules: dict) -> list[str]:
    """``from M import _x`` and ``M._x`` (M a module of the package, imported under any name) in ``path``."""
    try:
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        me = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        pkg = me if path.name == "__init__.py" else me.rpartition(".")[0]
    except ValueError:  # a workflow script or a notebook: absolute imports only
        me = pkg = None
    tree = ast.parse(path.read_text())
    found, aliases = [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")[: len(pkg.split(".")) - node.level + 1]
                src = ".".join(base + ([node.module] if node.module else []))
            else:
                src = node.module or ""
            if src.split(".")[0] != "replicate":
                continue
            for a in node.names:
                if f"{src}.{a.name}" in modules:
                    aliases[a.asname or a.name] = f"{src}.{a.name}"
                if _private(a.name):
                    found.append(f"{node.lineno}: from {src} import {a.name}")
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "replicate":
                    aliases[a.asname or "replicate"] = a.name if a.asname else "replicate"
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            chain, v = [], node.value
            while isinstance(v, ast.Attribute):
                chain.append(v.attr)
                v = v.value
            if isinstance(v, ast.Name) and v.id in aliases:
                owner = ".".join([aliases[v.id], *reversed(chain)])
                if owner in modules and owner != me:
                    found.append(f"{node.lineno}: {owner}.{node.attr}")
    return found


def test_no_module_imports_another_modules_private_names():
    """A name that another module of the package, a workflow script or a notebook uses is part of its module's
    interface, so it has a public name: no ``from M import _x`` and no ``M._x`` across modules (tests may
    still reach into a module's private helpers)."""
    modules = {_module_of(f) for f in PACKAGE.rglob("*.py")}
    root = PACKAGE.parents[1]
    files = [*PACKAGE.rglob("*.py"), *(root / "workflow" / "scripts").glob("*.py"), *(root / "notebooks").glob("*.py")]
    assert len(files) > 100
    found = [f"{f.relative_to(root)}:{use}" for f in sorted(files) for use in _private_uses(f, modules)]
    assert not found, "\n".join(found)


def test_the_private_name_scan_finds_private_imports(tmp_path):
    f = tmp_path / "script.py"
    f.write_text("from replicate.fits import _x\nfrom replicate import lifeline as lf\nlf._y()\nlf.z._w\nself._v\n")
    assert _private_uses(f, {"replicate.fits", "replicate.lifeline"}) == [
        "1: from replicate.fits import _x", "3: replicate.lifeline._y"]


def test_the_tests_import_this_checkouts_package(tmp_path):
    """Issue 52: pytest puts this checkout's src/ first (pyproject.toml's pythonpath), so the suite tests the
    package it runs beside, not another clone's that the environment would import first (an editable install
    pointing there; here a decoy ahead on PYTHONPATH).  Without the setting the decoy wins (the check can fail)."""
    import os
    import subprocess
    import sys

    import replicate

    assert Path(replicate.__file__).resolve().is_relative_to(PACKAGE), replicate.__file__
    decoy = tmp_path / "other_clone" / "replicate"
    decoy.mkdir(parents=True)
    (decoy / "__init__.py").write_text("DECOY = True\n")
    probe = tmp_path / "probe_test.py"
    probe.write_text("import replicate\n\ndef test_probe():\n    assert not hasattr(replicate, 'DECOY'), "
                     "replicate.__file__\n")
    root = PACKAGE.parents[1]
    env = dict(os.environ, PYTHONPATH=str(decoy.parent))

    def run(*extra):
        return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "no:xdist",
                               "-o", "addopts=", *extra, "-c", str(root / "pyproject.toml"), "--rootdir", str(root),
                               str(probe)], cwd=tmp_path, env=env, capture_output=True, text=True)

    ok = run()
    assert ok.returncode == 0, ok.stdout[-2000:]
    bare = run("-o", "pythonpath=")
    assert bare.returncode != 0 and "other_clone" in bare.stdout, bare.stdout[-2000:]
