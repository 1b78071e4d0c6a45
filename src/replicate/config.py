"""Configuration: validation against the schema, the table of experiments, seeds, hashes.

The workflow calls :func:`load` once at parse time (``workflow/rules/common.smk``),
so a bad config fails before any job starts, with a message naming the key, the
value and what is allowed.  Everything a job needs reaches it through Snakemake
``params:`` built from the dictionaries returned here.

Experiments
-----------
``config["experiments"]`` names the base simulations.  Targets add generated ones
(the fig5 Pe sweep, the fig4e radii, the fig2d chamber sizes, the fig7 Pe values).
A generated experiment whose *physics* (chamber and model) equals that of a named
one, or of one generated earlier, reuses it instead of running again: the Pe = 13
square runs feed fig3b, fig3cd, fig5, fig7, fig8 and fig9 once.
"""
from __future__ import annotations

import copy
import hashlib
import json
import math
import subprocess
from pathlib import Path

import numpy as np
import yaml
from jsonschema import Draft7Validator, validators

from .seeds import shard_seed  # noqa: F401  (re-exported: config.shard_seed)

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"

#: Named experiments the figure targets are wired to.
REQUIRED_EXPERIMENTS = {
    "square_pe13": ("fig3b", "fig3cd", "fig5", "fig8", "fig9"),
    "square_pe13_dl": ("fig8", "fig9"),
    "circle_pe9.5": ("fig4e", "fig6b"),
}


class ConfigError(ValueError):
    """An invalid configuration: the message names the key, the value and what is allowed."""


def read_yaml(path) -> object:
    """Parse one YAML file; a syntax error becomes a ConfigError naming the file, the line and the column."""
    with open(path, encoding="utf-8") as fh:
        try:
            return yaml.safe_load(fh)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            where = f"{path}, line {mark.line + 1}, column {mark.column + 1}" if mark is not None else str(path)
            raise ConfigError(f"{where}: not valid YAML: {getattr(e, 'problem', None) or e}") from None


def _with_defaults(cls):
    validate_props = cls.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for k, sub in properties.items():
                if "default" in sub and k not in instance:
                    instance[k] = copy.deepcopy(sub["default"])
        yield from validate_props(validator, properties, instance, schema)

    return validators.extend(cls, {"properties": set_defaults})


_Validator = _with_defaults(Draft7Validator)


def _allowed(err) -> str:
    v, val = err.validator, err.validator_value
    if v == "enum":
        return "one of " + ", ".join(repr(x) for x in val)
    if v == "type":
        return f"a value of type {val}"
    if v == "minimum":
        return f"a number >= {val}"
    if v == "exclusiveMinimum":
        return f"a number > {val}"
    if v == "maximum":
        return f"a number <= {val}"
    if v == "exclusiveMaximum":
        return f"a number < {val}"
    if v in ("minItems", "maxItems"):
        return f"a list with {'at least' if v == 'minItems' else 'at most'} {val} items"
    if v == "required":
        return f"the keys {val}"
    if v == "minProperties":
        return f"at least {val} entries"
    if v == "oneOf":
        return "a positive number or a list of positive numbers"
    return f"{v} {val!r}"


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _schema_errors(cfg: dict) -> list[str]:
    schema = yaml.safe_load(SCHEMA.read_text())
    msgs = []
    for err in sorted(_Validator(schema).iter_errors(cfg), key=lambda e: list(map(str, e.absolute_path))):
        path = list(err.absolute_path)
        if err.validator == "additionalProperties":
            allowed = sorted(err.schema.get("properties", {}))
            extra = sorted(set(err.instance) - set(allowed))
            for k in extra:
                msgs.append(f"config key {_key(path + [k])}: unknown key, allowed keys here: {allowed}")
        elif err.validator == "required":
            msgs.append(f"config key {_key(path)}: {err.message}; allowed: a mapping with {_allowed(err)}")
        else:
            msgs.append(f"config key {_key(path)}: got {err.instance!r}, allowed: {_allowed(err)}")
    return msgs


def _multiple(x: float, of: float) -> bool:
    n = x / of
    return abs(n - round(n)) <= 1e-9 * max(1.0, n) and round(n) >= 1


def load(config: dict) -> dict:
    """Validate ``config`` (as Snakemake merged it) and return a new dict with defaults filled in.

    Raises ConfigError listing every problem found.
    """
    cfg = copy.deepcopy(dict(config))
    msgs = _nonfinite(cfg) or _schema_errors(cfg)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))
    msgs = _semantic_errors(cfg) + _protocol_errors(cfg)
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))
    return cfg


def _nonfinite(tree, path=()) -> list[str]:
    """Every NaN or infinity in the config (each bound check of the schema is false for NaN)."""
    if isinstance(tree, dict):
        return [m for k, v in tree.items() for m in _nonfinite(v, path + (k,))]
    if isinstance(tree, list):
        return [m for i, v in enumerate(tree) for m in _nonfinite(v, path + (i,))]
    if isinstance(tree, float) and not math.isfinite(tree):
        return [f"config key {_key(path)}: got {tree!r}, allowed: a finite number"]
    return []


def _protocol_errors(cfg: dict) -> list[str]:
    """A protocol overlay is validated as a config: it must exist, and the config with it merged in
    must pass the same checks (an unknown key, say, would otherwise be dropped silently)."""
    msgs = []
    for name, path in cfg["sensitivity"]["protocols"].items():
        key = f"sensitivity.protocols.{name}"
        f = ROOT / path
        if not f.is_file():
            msgs.append(f"config key {key}: got {path!r}, allowed: a YAML file under {ROOT} (no such file)")
            continue
        try:
            over = read_yaml(f) or {}
        except ConfigError as e:
            msgs.append(f"config key {key}: got {path!r}, allowed: a YAML file ({e})")
            continue
        if not isinstance(over, dict) or set(over) - {"model", "analysis"}:
            msgs.append(f"config key {key}: {path} may set only the sections 'model' and 'analysis', got {sorted(over) if isinstance(over, dict) else type(over).__name__}")
            continue
        merged = _merge({k: v for k, v in cfg.items() if k != "sensitivity"}, over)
        merged["sensitivity"] = dict(cfg["sensitivity"], protocols={})
        sub = _nonfinite(over) or _schema_errors(merged)
        sub = sub or _semantic_errors(merged)
        msgs += [f"{m} (in protocol {name!r}, {path})" for m in sub]
    return msgs


def _semantic_errors(cfg: dict) -> list[str]:
    from . import geometry

    msgs = []
    m = cfg["model"]
    dt = m["dt_s"]
    L = m["length"]
    if not L["l_min_mm"] <= m["l_r_mm"] <= L["l_max_mm"]:
        msgs.append(
            f"config key model.length: got l_min_mm={L['l_min_mm']}, l_max_mm={L['l_max_mm']} with l_r_mm={m['l_r_mm']}, "
            "allowed: l_min_mm <= l_r_mm <= l_max_mm"
        )
    for name, spec in cfg["chambers"].items():
        key = f"chambers.{name}"
        if spec["shape"] == "polygon" and "vertices" not in spec:
            msgs.append(f"config key {key}.vertices: missing, allowed: a list of [x, y] vertices (mm) for shape 'polygon'")
            continue
        if spec["shape"] != "polygon" and "size_mm" not in spec:
            msgs.append(f"config key {key}.size_mm: missing, allowed: a positive length (mm) for shape {spec['shape']!r}")
            continue
        try:
            geometry.from_spec(spec)
        except ValueError as e:
            msgs.append(f"config key {key}: {e}")
    for name, users in REQUIRED_EXPERIMENTS.items():
        if name not in cfg["experiments"]:
            msgs.append(f"config key experiments.{name}: missing, allowed: an experiment (it is required by {', '.join(users)})")
    a = cfg["analysis"]
    for name, e in cfg["experiments"].items():
        key = f"experiments.{name}"
        if e["chamber"] not in cfg["chambers"]:
            msgs.append(f"config key {key}.chamber: got {e['chamber']!r}, allowed: one of the chambers {sorted(cfg['chambers'])}")
        for k in ("record_interval_s", "shard_duration_s"):
            if not _multiple(e[k], dt):
                msgs.append(f"config key {key}.{k}: got {e[k]!r}, allowed: a whole multiple of model.dt_s={dt}")
        if not _multiple(a["sample_interval_s"], e["record_interval_s"]):
            msgs.append(
                f"config key analysis.sample_interval_s: got {a['sample_interval_s']!r}, allowed: a whole multiple of "
                f"experiments.{name}.record_interval_s={e['record_interval_s']}"
            )
        if a["burn_in_s"] >= e["shard_duration_s"]:
            msgs.append(f"config key {key}.shard_duration_s: got {e['shard_duration_s']!r}, allowed: longer than analysis.burn_in_s={a['burn_in_s']}")
    s = cfg["sensitivity"]
    if s["circle_n_shards"] * s["circle_lanes"] < 2:
        msgs.append(f"config key sensitivity.circle_lanes: got circle_n_shards={s['circle_n_shards']} x circle_lanes={s['circle_lanes']} rods, "
                    "allowed: at least 2 rods (the circle's mean |psi_b| takes its se from the spread over rods)")
    t = cfg["targets"]
    half = 0.5 * m["l_r_mm"]
    if not t["fig4d"]["R_mm"] > half:
        msgs.append(f"config key targets.fig4d.R_mm: got {t['fig4d']['R_mm']!r}, allowed: a radius > l_r/2 = {half:g} mm "
                    "(Eq. (Stable angle) psi_o = acos(l_r/2R) needs l_r < 2R)")
    f5 = t["fig5"]
    d5 = f5["shard_duration_s"]
    if isinstance(d5, list) and len(d5) != len(f5["Pe"]):
        msgs.append(f"config key targets.fig5.shard_duration_s: got {len(d5)} values, allowed: one number or one per targets.fig5.Pe ({len(f5['Pe'])})")
    for tgt in ("fig5", "fig2d"):
        ri = t[tgt]["record_interval_s"]
        if not _multiple(a["sample_interval_s"], ri):
            msgs.append(f"config key targets.{tgt}.record_interval_s: got {ri!r}, allowed: a divisor of analysis.sample_interval_s={a['sample_interval_s']}")
    return msgs


# ---------------------------------------------------------------------- experiments
def _model_params(m: dict, Pe: float, v_r: float | None, fluct: bool) -> dict:
    """RodModel keyword arguments from the ``model`` config section.

    Without length fluctuations the length bounds and ``dt_follows_length`` cannot
    matter, so they are set to their neutral values: runs that differ only there
    are the same physics and run once.
    """
    v = m["v_r_mm_s"] if v_r is None else v_r
    l_r = m["l_r_mm"]
    return {
        "v_r": float(v),
        "l_r": float(l_r),
        "D_r": float(v / (Pe * l_r)),  # Pe = v_r / (D_r l_r), Sec. simmodel
        "D_t": m["D_t_mm2_s"],
        "D_l": float(m["length"]["D_l_mm2_s"]) if fluct else 0.0,
        "l_min": float(m["length"]["l_min_mm"]) if fluct else None,
        "l_max": float(m["length"]["l_max_mm"]) if fluct else None,
        "dt": float(m["dt_s"]),
        "sliding": m["sliding"],
        "dt_follows_length": bool(m["dt_follows_length"]) if fluct else False,
        "max_retries": int(m["max_retries"]),
    }


def _physics_key(spec: dict) -> str:
    return json.dumps({"chamber": spec["chamber"], "model": spec["model"]}, sort_keys=True)


def _fits(chamber_spec: dict, l_r: float) -> bool:
    """Whether a straight rod of length l_r fits in the chamber (longest vertex distance / diameter)."""
    from . import geometry

    ch = geometry.from_spec(chamber_spec)
    if ch.kind == geometry.KIND_CIRCLE:
        return l_r < 2 * ch.radius
    v = ch.vertices
    return l_r < np.max(np.hypot(*(v[:, None, :] - v[None, :, :]).transpose(2, 0, 1)))


def plan(cfg: dict) -> dict:
    """Every simulation the targets need and which target uses which.

    Returns ``{"experiments": name -> spec (chamber, model, shards, durations, Pe, seed),
    "targets": target -> list of experiment names (None where a run is impossible)}``.
    """
    out: dict[str, dict] = {}
    by_physics: dict[str, list] = {}

    def add(name, chamber_spec, Pe, v_r, fluct, n_shards, duration, record, model=None, lanes=1):
        spec = {
            "name": name,
            "chamber": dict(chamber_spec, name=chamber_spec.get("name", name)),
            "Pe": float(Pe),
            "model": _model_params(model or cfg["model"], Pe, v_r, fluct),
            "n_shards": int(n_shards),
            "lanes": int(lanes),
            "shard_duration_s": float(duration),
            "record_interval_s": float(record),
            "burn_in_s": float(cfg["analysis"]["burn_in_s"]),
            "seed": int(cfg["seed"]),
        }
        spec["chamber"].pop("name")
        key = _physics_key(spec)
        # reuse a run of the same physics whose frames are at least as fine as asked for,
        # with at least as much analysed rod-time (rods x (duration - burn-in)); its rods may
        # be shorter (the sensitivity study's default is the main Pe = 13 run: 16 rods of
        # 12400 s analysed, censoring bias on <tau> ~ 0.1 %)
        burn = spec["burn_in_s"]
        for other in by_physics.get(key, []):
            o = out[other]
            rod_time = o["n_shards"] * o["lanes"] * (o["shard_duration_s"] - burn)
            if _multiple(record, o["record_interval_s"]) and rod_time >= n_shards * lanes * (duration - burn) * (1 - 1e-9):
                return other
        out[name] = spec
        by_physics.setdefault(key, []).append(name)
        return name

    for name, e in cfg["experiments"].items():
        add(name, cfg["chambers"][e["chamber"]], e["Pe"], e.get("v_r_mm_s"), e["length_fluctuations"], e["n_shards"], e["shard_duration_s"], e["record_interval_s"],
            lanes=e["lanes"])
    targets = target_experiments(cfg, add)
    frames = targets.pop("_frames")
    variants = sensitivity_variants(cfg)
    sens = {name: sensitivity_experiments(cfg, name, v, add) for name, v in variants.items()}
    result = {"experiments": out, "targets": targets, "frames": frames, "sensitivity": {"variants": variants, "experiments": sens}}
    msgs = _plan_errors(cfg, result)
    if msgs:
        raise ConfigError("invalid configuration (in the runs it generates):\n  " + "\n  ".join(msgs))
    return result


#: Memory budget of one simulation job: the frames of one shard (checked before any job starts).
MAX_SHARD_BYTES = 4 * 2**30


def _plan_errors(cfg: dict, plan_: dict) -> list[str]:
    """Every run the plan generates (targets' sweeps, the sensitivity study, protocols) checked as a
    named experiment is: a valid model, frames a whole number of time steps, a duration a whole
    number of frames and longer than the burn-in, and every sampling interval that analyses it a
    whole number of frames."""
    from .dynamics import RodModel

    sampling = {e: {cfg["analysis"]["sample_interval_s"]} for e in plan_["experiments"]}
    for name, roles in plan_["sensitivity"]["experiments"].items():
        si = plan_["sensitivity"]["variants"][name]["analysis"]["sample_interval_s"]
        for e in [roles["main"], roles["dl"], roles["circle"]] + list(roles.get("sweep", [])):
            sampling[e].add(si)
    msgs = []
    for e, spec in plan_["experiments"].items():
        where = f"run {e!r} (from {_origin(cfg, e)})"
        try:
            RodModel(**spec["model"]).validate()
        except ValueError as err:
            msgs.append(f"{where}: {err}")
            continue
        l_r = spec["model"]["l_r"]
        if not _fits(spec["chamber"], l_r):
            msgs.append(f"{where}: a rod of l_r = {l_r:g} mm cannot be placed in its chamber {spec['chamber']} (longer than the "
                        "chamber's diameter), allowed: a chamber wider than the rod")
            continue
        dt, rec, dur = spec["model"]["dt"], spec["record_interval_s"], spec["shard_duration_s"]
        nbytes = (int(dur / rec) + 1) * spec["lanes"] * 5 * 8  # frames of one shard (float64, 5 per rod)
        if nbytes > MAX_SHARD_BYTES:
            msgs.append(f"{where}: one shard's frames would take {nbytes / 2**30:.1f} GiB ({int(dur / rec) + 1} frames x {spec['lanes']} "
                        f"rods), allowed: at most {MAX_SHARD_BYTES / 2**30:g} GiB (record less often, shorten or split the shards)")
        if not _multiple(rec, dt):
            msgs.append(f"{where}: record_interval_s = {rec!r} s, allowed: a whole multiple of its dt = {dt!r} s")
        if not _multiple(dur, rec):
            msgs.append(f"{where}: shard_duration_s = {dur!r} s, allowed: a whole multiple of its record_interval_s = {rec!r} s")
        if dur <= spec["burn_in_s"]:
            msgs.append(f"{where}: shard_duration_s = {dur!r} s, allowed: longer than analysis.burn_in_s = {spec['burn_in_s']!r} s")
        for si in sorted(sampling[e]):
            if not _multiple(si, rec):
                msgs.append(f"{where}: analysed every {si!r} s, allowed: a whole multiple of its record_interval_s = {rec!r} s")
    return msgs


def _origin(cfg: dict, name: str) -> str:
    """The config section a generated run comes from, for error messages."""
    if name in cfg["experiments"]:
        return f"experiments.{name}"
    for prefix, section in (("sweep_pe", "targets.fig5"), ("circle_r", "targets.fig4e"), ("traj_pe", "targets.fig7"),
                            ("sens_", "sensitivity"), ("square", "targets.fig2d")):
        if name.startswith(prefix):
            return section
    return f"experiments.{name}"


def _merge(base: dict, over: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


def sensitivity_variants(cfg: dict) -> dict:
    """The one-choice-at-a-time variants of the sensitivity study (issue 5) and the protocols.

    name -> {"choice": what is varied, "label": its value, "overlay": {model/analysis keys},
    "model": merged model section, "analysis": merged analysis section}.
    """
    s = cfg["sensitivity"]
    raw = {"default": ("default", "default", {})}
    for dt in s["dt_s"]:
        raw[f"dt{dt:g}"] = ("time step dt (s)", f"{dt:g}", {"model": {"dt_s": dt}})
    for sl in s["sliding"]:
        raw[f"sliding_{sl}"] = ("head-sliding realisation", sl, {"model": {"sliding": sl}})
    lo, hi = s["length_bounds_si_mm"]
    raw["bounds_si"] = ("length bounds (mm)", f"{lo:g}-{hi:g} (SI)", {"model": {"length": {"l_min_mm": lo, "l_max_mm": hi}}})
    raw["dt_follows_length"] = ("D_t follows l(t)", "yes", {"model": {"dt_follows_length": True}})
    for si in s["sample_interval_s"]:
        raw[f"sample{si:g}"] = ("sampling interval (s)", f"{si:g}", {"analysis": {"sample_interval_s": si}})
    for dc in s["d_c_mm"]:
        raw[f"dc{dc:g}"] = ("corner radius d_c (mm)", f"{dc:g}", {"analysis": {"d_c_mm": dc}})
    for me in s["min_exit_s"]:
        raw[f"minexit{me:g}"] = ("end of a stay: exits shorter than (s) ignored", f"{me:g}", {"analysis": {"stay_end_rule": "min_exit", "min_exit_s": me}})
    for cr in s["contact_rule"]:
        raw[f"contact_{cr}"] = ("boundary contact rule", cr, {"analysis": {"contact_rule": cr}})
    for tf in s["tau_fit"]:
        raw[f"taufit_{tf}"] = ("P(tau) fit method", tf, {"analysis": {"tau_fit": tf}})
    for pf in s["psi_fit"]:
        raw[f"psifit_{pf}"] = ("P(psi_c) fit method", pf, {"analysis": {"psi_fit": pf}})
    for bw in s["tau_bin_s"]:
        raw[f"taubin{bw:g}"] = ("P(tau) bin width (s)", f"{bw:g}", {"analysis": {"tau_bin_s": bw}})
    for bw in s["psi_bin_rad"]:
        raw[f"psibin{bw:g}"] = ("P(psi_c) bin width (rad)", f"{bw:g}", {"analysis": {"psi_bin_rad": bw}})
    for name, path in s["protocols"].items():
        over = read_yaml(ROOT / path) or {}
        raw[f"protocol_{name}"] = ("protocol", name, over)
    out = {}
    for name, (choice, label, over) in raw.items():
        out[name] = {"choice": choice, "label": label, "overlay": over,
                     "model": _merge(cfg["model"], over.get("model", {})), "analysis": _merge(cfg["analysis"], over.get("analysis", {}))}
    return out


def sensitivity_experiments(cfg: dict, name: str, variant: dict, add) -> dict:
    """Runs of one variant: role -> experiment name (a mini Pe sweep, the D_l run, the circle)."""
    s = cfg["sensitivity"]
    m = variant["model"]
    dt = m["dt_s"]
    si = variant["analysis"]["sample_interval_s"]
    rec = max(s["record_interval_s"], dt)
    fine = si < rec
    if fine:  # sampling finer than the usual frames: a shorter run recorded at that interval
        rec = si
    elif m != cfg["model"] and _multiple(si, dt):
        # runs of this variant alone are analysed at its sampling interval only: frames at
        # that interval (the default runs keep the finer frames the sampling variants re-analyse)
        rec = si
    sq = cfg["chambers"].get("square40", {"shape": "square", "size_mm": 40.0})
    dur = s["fine_shard_duration_s"] if fine else s["shard_duration_s"]
    L = s["lanes"]
    roles = {"main": add(f"sens_{name}_pe{s['Pe_main']:g}", sq, s["Pe_main"], None, False, s["n_shards"], dur, rec, model=m, lanes=L)}
    if not fine:  # recording every step for a whole sweep would not fit in memory: no crossing then
        roles["sweep"] = [add(f"sens_{name}_pe{pe:g}", sq, pe, None, False, s["n_shards"], dur, rec, model=m, lanes=L) for pe in s["Pe"]]
    roles["dl"] = add(f"sens_{name}_dl", sq, s["Pe_main"], None, True, s["n_shards"], dur, rec, model=m, lanes=L)
    circ = cfg["chambers"].get("circle20", {"shape": "circle", "size_mm": 20.0})
    roles["circle"] = add(f"sens_{name}_circle", circ, s["circle_Pe"], s["circle_v_r_mm_s"], False, s["circle_n_shards"], s["circle_shard_duration_s"], rec, model=m,
                          lanes=s["circle_lanes"])
    return roles


def target_experiments(cfg: dict, add) -> dict:
    """Experiments of each target, generating (or reusing) the ones the targets add."""
    t = cfg["targets"]
    sq = cfg["chambers"]["square40"] if "square40" in cfg["chambers"] else {"shape": "square", "size_mm": 40.0}
    f5 = t["fig5"]
    d5 = f5["shard_duration_s"]
    d5 = d5 if isinstance(d5, list) else [d5] * len(f5["Pe"])
    fig5 = [add(f"sweep_pe{pe:g}", sq, pe, None, False, f5["n_shards"], d, f5["record_interval_s"], lanes=f5["lanes"]) for pe, d in zip(f5["Pe"], d5)]
    f4 = t["fig4e"]
    circ = cfg["experiments"]["circle_pe9.5"]
    fig4e = [
        add(f"circle_r{R:g}", {"shape": "circle", "size_mm": R}, f4["Pe"], f4["v_r_mm_s"], False, f4["n_shards"], f4["shard_duration_s"], circ["record_interval_s"],
            lanes=f4["lanes"])
        for R in f4["R_mm"]
    ]
    # fig7: trajectories from short runs recorded every 0.1 s, numbers from the sweep's long runs
    fig7_frames = [add(f"traj_pe{pe:g}", sq, pe, None, False, 1, t["fig7"]["duration_s"] + cfg["analysis"]["burn_in_s"], 0.1) for pe in t["fig7"]["Pe"]]
    d5_of = dict(zip(f5["Pe"], d5))
    fig7 = [add(f"sweep_pe{pe:g}", sq, pe, None, False, f5["n_shards"], d5_of.get(pe, max(d5)), f5["record_interval_s"], lanes=f5["lanes"]) for pe in t["fig7"]["Pe"]]
    f2 = t["fig2d"]
    l_r = cfg["model"]["l_r_mm"]
    fig2d = []
    for ratio in f2["lr_over_l"]:
        side = l_r / ratio
        ch = {"shape": "square", "size_mm": side}
        if _fits(ch, l_r):
            fig2d.append(add(f"square{side:g}_pe{f2['Pe']:g}", ch, f2["Pe"], None, False, f2["n_shards"], f2["shard_duration_s"], f2["record_interval_s"],
                             lanes=f2["lanes"]))
        else:
            fig2d.append(None)  # a rigid rod longer than the chamber's diagonal: not simulable
    return {
        "fig3b": ["square_pe13"],
        "fig3cd": ["square_pe13"],
        "fig4d": [],
        "fig4e": fig4e,
        "fig5": fig5,
        "fig6b": ["circle_pe9.5"],
        "fig7": fig7,
        "fig8": ["square_pe13", "square_pe13_dl"],
        "fig9": ["square_pe13", "square_pe13_dl"],
        "fig2d": fig2d,
        "_frames": {"fig6b": ["circle_pe9.5"], "fig7": fig7_frames},
    }


def config_hash(cfg: dict) -> str:
    """First 12 hex digits of the SHA-256 of the validated config as canonical JSON."""
    return hashlib.sha256(json.dumps(cfg, sort_keys=True, default=str).encode()).hexdigest()[:12]


def git_commit() -> str:
    """HEAD commit of the checkout, with '-dirty' when tracked files differ; 'unknown' outside git."""
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
        return (head or "unknown") + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def finite(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)


def main(argv: list[str] | None = None) -> int:
    """``python -m replicate.config [OVERRIDE.yaml ...]``: check config.yaml merged with the overrides
    (in order, as ``--configfile`` merges them) exactly as the workflow will, without running anything.

    Snakemake's own loader reports a YAML syntax error in a ``--configfile`` without the file or the
    line ("Config file is not valid JSON or YAML"); this names both.
    """
    import sys

    files = [ROOT / "config.yaml"] + [Path(a) for a in (sys.argv[1:] if argv is None else argv)]
    try:
        cfg: dict = {}
        for f in files:
            over = read_yaml(f)
            if not isinstance(over, dict):
                raise ConfigError(f"{f}: allowed: a mapping of config keys at the top level, got {type(over).__name__}")
            cfg = _merge(cfg, over)
        p = plan(load(cfg))
    except (ConfigError, OSError) as e:
        print(e, file=sys.stderr)
        return 1
    print(f"valid: {', '.join(map(str, files))} -> {len(p['experiments'])} runs for {len(p['targets'])} targets")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
