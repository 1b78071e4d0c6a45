"""Developer tools, apart from the runtime package: the kernel benchmark and the workflow-time summary
(``python -m replicate.dev.bench``), the Slurm profile's sizing (``python -m replicate.dev.resources``),
the time-step convergence study (``python -m replicate.dev.convergence``) and the corner-escape
study (``python -m replicate.dev.corner_escapes``).  No workflow rule imports them."""
