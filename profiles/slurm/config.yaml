# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, in requirements.txt):
#
#   .venv/bin/snakemake --profile profiles/slurm \
#       --default-resources slurm_partition=<partition> slurm_account=<account> [runtime=<minutes>]
#
# Every simulation job is an sbatch job (its MPI ranks as --ntasks, from the rule's
# resources tasks/mpi, config `mpi`); the analyses and figures are local rules that run in the
# submitting Snakemake (they take milliseconds to seconds). The local one-node cluster of
# profiles/slurm/local_cluster.sh has no accounts: add --slurm-no-account there.
executor: slurm
jobs: 100
latency-wait: 60
# finished jobs are looked up with squeue (no accounting database needed; MinJobAge must be
# longer than the interval of the checks); a cluster with sacct may drop this line
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
default-resources:
  runtime: 60
  mem_mb_per_cpu: 1000
