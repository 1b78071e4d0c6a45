# Which runs share a job, which go first, what a cluster is asked for: decided by replicate.batching
# from the active root's plan (and the sensitivity study's, when that is results/); this file turns its
# answers into cache keys and the wildcard patterns of the one-run rules.  Included after common.smk.


SENS = PLANS[DEFAULT_ROOT]["sensitivity"]
SENS_SRC = sources("sensitivity_point.py")
SENS_SUMMARY_SRC = sources("sensitivity.py", figures.STUDIES["sensitivity"].drawing_file()) + [str(SCRIPTS / "matplotlibrc")]
PROTOCOLS = [v for v, variant in SENS["variants"].items() if variant["choice"] == "protocol"]
#: the study's finest time step, against which the default's convergence is judged
_DT_VALUES = (CFGS[DEFAULT_ROOT]["choices"].get("dt_s") or {}).get("values") or []
SENS_FINEST_DT = f"dt{min(_DT_VALUES):g}" if _DT_VALUES else "default"
#: variants re-analysing the default runs (one job for all) and variants with runs of their own
SENS_SHARED = [v for v, r in SENS["experiments"].items() if r == SENS["experiments"]["default"]]
SENS_OWN = [v for v in SENS["variants"] if v not in SENS_SHARED]


def sens_experiments(variant):
    roles = SENS["experiments"][variant]
    exps = [roles["main"], roles["dl"], roles["circle"]] + list(roles.get("sweep", []))
    return sorted(set(exps))


def sens_point_params(variant):
    return {
        "name": variant,
        "variant": SENS["variants"][variant],
        "roles": SENS["experiments"][variant],
        "specs": {e: PLANS[DEFAULT_ROOT]["experiments"][e] for e in sens_experiments(variant)},
        "analyses": {e: f"results/analysis/{SENS_AKEY[(variant, e)]}.npz" for e in sens_experiments(variant)},
    }


#: Cluster runtime of simulation jobs (profiles/slurm): ns per rod-step asked for, against 27-60 ns
#: measured on the 2-core machine (docs/performance.md), a margin for a slower node and a busy one
SIM_NS_PER_ROD_STEP = 250.0


def sim_runtime_min(keys, per_shard=False):
    """Minutes to ask a scheduler for the simulation of the runs ``keys`` (one shard each if
    ``per_shard``, else all their shards): rod-steps x SIM_NS_PER_ROD_STEP + 1 min for the start,
    at least 5.  Local runs ignore it."""
    steps = 0.0
    for k in keys:
        spec = SPECS[k]
        shards = 1 if per_shard else spec["n_shards"]
        steps += shards * spec["lanes"] * spec["shard_duration_s"] / spec["model"]["dt"]
    return max(5, math.ceil(steps * SIM_NS_PER_ROD_STEP * 1e-9 / 60.0 + 1.0))


# ---------------------------------------------------------------------- batches (fewer, fatter jobs)
# Decided by replicate.batching from the active root's plan (and the sensitivity study's, when that
# is results/), by run name, then turned into cache keys: a batch rule writes the keyed shards of its runs.
_SENS_RUNS = {v: sens_experiments(v) for v in SENS["variants"]} if ACTIVE == DEFAULT_ROOT else {}
_TARGET_RUNS = {t: target_experiments(t) for t in TARGETS}
SIM_BATCHES = batching.simulation_batches(_TARGET_RUNS, PLAN["frames"], _SENS_RUNS, SENS_OWN if _SENS_RUNS else [], EXPERIMENTS)
rod_steps, LONG_ROD_STEPS = batching.rod_steps, batching.LONG_ROD_STEPS
#: batch -> the cache keys of its runs
SIM_BATCH_KEYS = {b: [SIMKEY[ACTIVE][e] for e in es] for b, es in SIM_BATCHES.items()}
BATCHED = sorted({k for ks in SIM_BATCH_KEYS.values() for k in ks})
LONG = batching.long_keys(SPECS, BATCHED)


def shards_of_key(key):
    return [f"results/sim/{key}/shard{k}.npz" for k in range(SPECS[key]["n_shards"])]


def _any_of(names):
    return "(?:" + "|".join(re.escape(e) for e in names) + ")"


#: The readings search's screening runs, simulated in batches (one job per screening group, rules in
#: workflow/rules/readings.smk): their cache keys, listed (a run's name carries no meaning decoded here)
READINGS_CFG = {k: CFG[k] for k in ("seed", "model", "analysis", "chambers", "readings", "choices", "targets")}
READINGS_GROUPS = rreadings.screening_groups(READINGS_CFG)
SCREEN_KEYS = sorted({rscen.sim_key(s) for _g in READINGS_GROUPS for _runs in _g["runs"] for s in _runs.values()})
#: simulate_rod matches any key but the batched, the long and the screening ones; simulate_rod_long the long
_NOT_SINGLE = BATCHED + LONG + SCREEN_KEYS
SINGLE_EXPERIMENT = "(?!{}/)[^/]+".format(_any_of(_NOT_SINGLE)) if _NOT_SINGLE else "[^/]+"
LONG_EXPERIMENT = _any_of(LONG) if LONG else r"(?!)"


#: The analysed runs of a simulation batch are analysed in one job too, by analyse_batch_<batch>;
#: every other analysis has its own analyse_experiment job.
ANALYSIS_BATCHES = batching.analysis_batches(SIM_BATCHES, {e for _t in TARGETS for e in target_experiments(_t)}, ANAKEY[ACTIVE])
ANALYSIS_BATCHED = sorted({a for es in ANALYSIS_BATCHES.values() for a in es})
#: The sensitivity study's analyses: each (variant, run) is the run under the variant's analysis
#: choices, keyed like every analysis (shared with any scenario that needs the same).  Those no
#: target uses are made in groups, one job each: the default runs' re-analyses by run (its frames
#: read once for every re-analysis variant), a variant's own runs by variant.
SENS_AKEY = {}
for _v, _variant in SENS["variants"].items():
    for _e in sens_experiments(_v):
        _spec = PLANS[DEFAULT_ROOT]["experiments"][_e]
        _a = rscen.analysis_key(_spec, _variant["analysis"])
        _an = {k: _variant["analysis"][k] for k in rscen.ANALYSIS_KEYS}  # what the key stands for only
        ANALYSES.setdefault(_a, {"spec": _spec, "analysis": _an, "sim": SIMKEY[DEFAULT_ROOT][_e]})
        SENS_AKEY[(_v, _e)] = _a
_ROOT_AKEYS = {ANAKEY[r][e] for r in ROOTS for t in TARGETS for e in target_experiments(t, r)}  # what the figures analyse
#: a run -> its analyses that nothing else makes, in the order of the variants
_BY_RUN = {}
_claimed = set()
for _v in SENS["variants"]:
    for _e in sens_experiments(_v):
        _a = SENS_AKEY[(_v, _e)]
        if _a in _ROOT_AKEYS or _a in _claimed:
            continue
        _BY_RUN.setdefault(("own" if _v in SENS_OWN else "default", _e), []).append(_a)
        _claimed.add(_a)
#: in four jobs (a job pays ~1-2 s to start and read its runs): replicate.batching
SENS_ANALYSIS_GROUPS = batching.sensitivity_analysis_groups(
    _BY_RUN, lambda a: rod_steps(SPECS[ANALYSES[a]["sim"]]) * SPECS[ANALYSES[a]["sim"]]["model"]["dt"] / ANALYSES[a]["analysis"]["sample_interval_s"]
)
#: analyse_experiment matches any analysis key but those made in batches or groups
_NOT_SINGLE_ANALYSIS = sorted(set(ANALYSIS_BATCHED) | _claimed)
SINGLE_ANALYSIS = r"(?!{}\.npz$)[^/]+".format(_any_of(_NOT_SINGLE_ANALYSIS)) if _NOT_SINGLE_ANALYSIS else r"[^/]+"


#: Sensitivity points (fits only: their analyses come from the rules above) in four jobs, the
#: imports paid four times instead of once per variant: the re-analysis variants split by cost (a
#: fit per variant, ~1-1.5 s, its samples scaling as 1 / sampling interval: measured 21 s for the
#: 0.1 s sampling), the variants with runs of their own alternately.
_RA, _RB = batching.two_bins(SENS_SHARED, lambda v: 1.0 + 1.0 / SENS["variants"][v]["analysis"]["sample_interval_s"])
SENS_BATCHES = {"reanalysis_a": _RA, "reanalysis_b": _RB, "own_a": SENS_OWN[0::2], "own_b": SENS_OWN[1::2]}
SENS_BATCHES = {k: v for k, v in SENS_BATCHES.items() if v}


def sens_batch_analyses(batch):
    return sorted({f"results/analysis/{SENS_AKEY[(v, e)]}.npz" for v in SENS_BATCHES[batch] for e in sens_experiments(v)})
