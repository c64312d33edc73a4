# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, in requirements.txt):
#
#   .venv/bin/snakemake --profile profiles/slurm \
#       --default-resources slurm_partition=<partition> slurm_account=<account> [runtime=<minutes>]
#
# Every simulation job is an sbatch job (its MPI ranks as --ntasks, from the rule's
# resources tasks/mpi, config `mpi`); the analyses and figures are local rules that run in the
# submitting Snakemake (they take milliseconds to seconds). The local one-node cluster of
# profiles/slurm/local_cluster.sh has no accounts: add --slurm-no-account there.
#
# A gap-ledger bed and the impacts on it are one sbatch job (the rules' job group `ledger_bed`,
# rules/ledger.smk: its imperfect beds settle in seconds, and a job of their own held a slot for
# some 15 s more). On nodes with many cores, several such groups can share one job:
#   --group-components ledger_bed=<n>    (it asks for n cores)
executor: slurm
jobs: 100
latency-wait: 60
# finished jobs are looked up with squeue (no accounting database needed; MinJobAge must be
# longer than the interval of the checks); a cluster with sacct may drop this line
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
# an interrupted workflow's incomplete outputs are made again (as in profiles/default)
rerun-incomplete: true
default-resources:
  runtime: 60
  mem_mb_per_cpu: 1000
