# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, installed with qsusp).
#   snakemake --profile workflow/profiles/slurm            # submit every job with sbatch
#   snakemake --profile workflow/profiles/slurm -n         # plan only
# Each rule is one job. Set your site's account and partition below (or pass
# --default-resources slurm_account=... slurm_partition=...); omitted, SLURM uses your defaults.
# workflow/profiles/slurm/local-cluster.sh starts a one-node SLURM on this machine to try it on.
executor: slurm
# Job states come from squeue. The plugin would pick sacct whenever the binary exists, and on a cluster without
# job accounting (AccountingStorageType=accounting_storage/none) sacct answers "Slurm accounting storage is
# disabled": the jobs run, but snakemake never learns that they finished and waits for ever. squeue works on
# every cluster as long as it lists finished jobs for MinJobAge >= 180 s (SLURM's default is 300 s; check with
# `scontrol show config | grep MinJobAge`); below 120 s the plugin falls back to sacct by itself. Where job
# accounting is set up, `--slurm-status-command sacct` works as well.
slurm-status-command: squeue
jobs: 50                     # jobs queued at once
cores: 64                    # caps a job's threads (without it Snakemake caps them at 1); not the cluster's size
latency-wait: 60             # s to wait for outputs on a shared file system
retries: 1
printshellcmds: true
rerun-incomplete: true
# the chapter target rules and `all` only collect files and run where snakemake runs
local-cores: 1

default-resources:
  # slurm_account: "my_account"
  # slurm_partition: "compute"
  runtime: 15                # minutes of wall time per job
  mem_mb: 2000

# On a cluster every job has CPUs of its own: the rules running the semi-active simulator's numba kernel get two
# threads each (locally they run on one, NUMBA_THREADS in workflow/rules/common.smk, so that two share the cores
# side by side); the plugin passes a job's threads as --cpus-per-task.
set-threads:
  semiactive_histories: 2
  semiactive_check: 2
  semiactive_sweep: 2
  semiactive_designs: 2
  best_semiactive: 2
  envelope_study: 2

# Rules that use more; runtime is in minutes. Measured on 2 cores (report's
# provenance table): semi-active designs about 15 s per table, active and slow-active designs 12-18 s each,
# the PDF about 14 s; every job fits the default 15 minutes with a wide margin.
set-resources:
  adjustable_identify:       # least squares over candidate bands
    runtime: 20
  semiactive_designs:        # one job per table (6.1, 6.2, 6.3): weight searches over batch simulations
    runtime: 30
    mem_mb: 4000
  report_pdf:                # WeasyPrint keeps every page's images in memory
    mem_mb: 4000
