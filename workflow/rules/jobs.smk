# The job layout, decided once by replicate.batching.layout from the plans and caches of common.smk:
# which rule makes which cache key (simulations, analyses, the sensitivity study's analyses and
# points), which jobs go first, what a cluster is asked for.  The rule files only read LAYOUT's
# attributes.  Who makes a file is Snakemake's own choice, not a regex over the keys (a batch
# rule lists its outputs, with no wildcard, and Snakemake prefers a rule without wildcards to the
# one-run rules simulate_rod and analyse_experiment, whose key matches any, where both could make
# a file); only simulate_rod_long, a wildcard rule beside simulate_rod, lists its keys (simulate.smk;
# replicate.batching's docstring says why, and tests/test_batching.py pins the behaviour).
# Included after common.smk.

#: The readings search's screening runs are simulated in batches, one job per screening group
#: (workflow/rules/readings.smk)
READINGS_CFG = {k: CFG[k] for k in ("seed", "model", "analysis", "chambers", "readings", "choices", "targets")}
READINGS_GROUPS = rreadings.screening_groups(READINGS_CFG)
LAYOUT = batching.layout(
    PLANS,
    ACTIVE,
    DEFAULT_ROOT,
    TARGETS,
    SIMKEY,
    ANAKEY,
    SPECS,
    ANALYSES,
    READINGS_GROUPS,
    dt_values=(CFGS[DEFAULT_ROOT]["choices"].get("dt_s") or {}).get("values") or [],
)
# the sensitivity study's analyses that no root has: keyed like every analysis
ANALYSES.update(LAYOUT.sens_new_analyses)


def shards_of_key(key):
    return [f"results/sim/{key}/shard{k}.npz" for k in range(SPECS[key]["n_shards"])]
