# Run the workflow on a SLURM cluster (parameter sweeps that outgrow one machine):
#   pip install -c requirements.lock -e ".[workflow,slurm]"
#   snakemake --profile workflow/profiles/slurm
# Adjust the account and partition for your site (or pass --default-resources on the command line).
executor: slurm
jobs: 50
latency-wait: 60
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
default-resources:
  slurm_account: "replicate"
  slurm_partition: "standard"
  runtime: 30
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  book:
    runtime: 20
