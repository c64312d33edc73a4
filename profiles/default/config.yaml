# Snakemake's workflow profile (used by every `snakemake` run in this directory).
# The per-run jobs are `run:` blocks: with threads they run inside Snakemake's own process,
# so a job costs milliseconds, not a Python start-up (about 1 s with numpy and pandas);
# the engine itself is always a separate process.
force-use-threads: true
# The greedy scheduler: the default ILP one solves a linear program (a CBC process) every time a
# job finishes, over a thousand times in `make figures`, for no gain with jobs of equal priority.
scheduler: greedy
# Each scheduling round looks at no more than 16 of the ready jobs, chosen at random: with a hundred
# and more engine jobs ready (the studies' beds and ensembles), a round re-reads the input sizes of
# every ready job, and the Snakemake process took a fifth to a third of a core (bench/README.md)
scheduler-subsample: 16
# A run is written to a scratch directory and renamed into place when it is whole, and every other
# output is written by one job and removed by Snakemake if that job fails: an output a stopped
# workflow left marked incomplete is always safe to make again, so the next workflow does so without
# asking (docs/running.md, "Interrupted and concurrent workflows")
rerun-incomplete: true
