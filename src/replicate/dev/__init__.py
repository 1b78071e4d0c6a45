"""Developer tools, apart from the runtime package: the kernel benchmark and the workflow-time summary
(``python -m replicate.dev.bench``), the Slurm profile's sizing (``python -m replicate.dev.resources``)
and the time-step convergence study (``python -m replicate.dev.convergence``).  No workflow rule
imports them.  (The corner-escape study that was here is the target ``corner_escapes`` now.)"""
