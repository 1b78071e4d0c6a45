"""Thin adapter: one variant of the sensitivity study -> results/sensitivity/points/{variant}.json."""
import time

from replicate import config, sensitivity, simio

p = snakemake.params.p
t0 = time.perf_counter()
shards = {e: [simio.load_npz(f"results/sim/{e}/shard{k}.npz") for k in range(spec["n_shards"])] for e, spec in p["specs"].items()}
pt = sensitivity.point(p["name"], p["variant"], p["roles"], p["specs"], shards)
pt["config_hash"] = config.hashlib.sha256(repr(sorted(p.items())).encode()).hexdigest()[:12]
simio.save_json(snakemake.output[0], pt)
with open(snakemake.log[0], "w") as log:
    print(f"{p['name']}: {len(shards)} runs analysed in {time.perf_counter() - t0:.1f} s", file=log)
