# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, installed with qsusp).
#   snakemake --profile workflow/profiles/slurm            # submit every job with sbatch
#   snakemake --profile workflow/profiles/slurm -n         # plan only
# Each rule is one job. Set your site's account and partition below (or pass
# --default-resources slurm_account=... slurm_partition=...); omitted, SLURM uses your defaults.
executor: slurm
jobs: 50                     # jobs queued at once
latency-wait: 60             # s to wait for outputs on a shared file system
retries: 1
printshellcmds: true
rerun-incomplete: true
# the chapter target rules and `all` do no work; the report is light: keep them on the login node
local-cores: 1

default-resources:
  # slurm_account: "my_account"
  # slurm_partition: "compute"
  runtime: 15                # minutes of wall time per job
  mem_mb: 2000
  cpus_per_task: 1

# Rules that use more: threads become --cpus-per-task; runtime in minutes.
set-threads:
  semiactive_check: 2
  semiactive_histories: 1
set-resources:
  adjustable_identify:       # least squares over candidate bands (about 20 s on one core)
    runtime: 20
    mem_mb: 2000
  semiactive_check:          # batch simulations (numba) of every table law over every lag placement
    runtime: 30
    mem_mb: 4000
    cpus_per_task: 2
  report_pdf:                # WeasyPrint keeps every page's images in memory
    mem_mb: 4000
