# Snakemake's workflow profile (used by every `snakemake` run in this directory).
# The per-run jobs are `run:` blocks: with threads they run inside Snakemake's own process,
# so a job costs milliseconds, not a Python start-up (about 1 s with numpy and pandas);
# the engine itself is always a separate process.
force-use-threads: true
# The greedy scheduler: the default ILP one solves a linear program (a CBC process) every time a
# job finishes, over a thousand times in `make figures`, for no gain with jobs of equal priority.
scheduler: greedy
