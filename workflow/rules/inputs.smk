# The input functions that need Snakemake's own objects (the wildcards, the checkpoints): each reads
# the plan and a checkpoint's output, and changes nothing (replicate.workflow_plan).  Functions only:
# a rule file holds rules, so that `snakemake --lint` finds no file mixing the two.


def measure_inputs(wildcards):
    return P.measure_inputs(wildcards.target, wildcards.root)


# ---------------------------------------------------------------------- the readings search (readings.smk)
def readings_plan():
    """The refinement's cells (after the checkpoint readings_calibrated)."""
    return P.readings_plan(checkpoints.readings_calibrated.get().output[0])


def readings_topup_shards(group):
    """Run -> its shard files, of the top-up runs of one screening job's cells (after readings_topup)."""
    return P.topup_shards(checkpoints.readings_topup.get().output[0], group)


def readings_topups(group):
    return P.readings_topups(checkpoints.readings_topup.get().output[0], group)


def readings_round2(c):
    """Refined cell ``c`` in its second round (after the checkpoint readings_refine_more)."""
    more = checkpoints.readings_refine_more.get().output[0]  # (the later checkpoint first: it needs the other)
    return P.readings_round2(c, checkpoints.readings_calibrated.get().output[0], more)


def readings_refined():
    """The refined rows of every cell: its second round's where it has one."""
    more = checkpoints.readings_refine_more.get().output[0]  # (the later checkpoint first: it needs the other)
    return P.readings_refined(checkpoints.readings_calibrated.get().output[0], more)
