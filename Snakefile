# Replication of H. Singh & J. A. Hanna, "Pick-up and impact of flexible bodies".
# Run:  snakemake --cores 2 [--config fidelity=draft|ci|publication]

from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/symbolic.smk"
include: "workflow/rules/folded_chain.smk"
include: "workflow/rules/peeling.smk"
include: "workflow/rules/admissibility.smk"
include: "workflow/rules/chain.smk"
include: "workflow/rules/folded_discrete.smk"
include: "workflow/rules/bubble.smk"
include: "workflow/rules/lowering_threshold.smk"
include: "workflow/rules/vibration_sweep.smk"
include: "workflow/rules/moving_string.smk"
include: "workflow/rules/impact.smk"
include: "workflow/rules/book.smk"


rule all:
    input:
        "results/symbolic/audit.json",
        "results/symbolic/mutations.csv",
        "results/folded_chain/summary.csv",
        "results/benchmarks/folded_chain.json",
        "results/peeling/checks.json",
        "results/admissibility/checks.json",
        "results/chain_validation/summary.json",
        "results/benchmarks/chain.json",
        "results/folded_discrete/fall.csv",
        "results/benchmarks/peers.json",
        "results/bubble/kinks.csv",
        "results/bubble/characteristics.json",
        "results/bubble/withdrawal.csv",
        "results/bubble/figures/withdrawal_width.png",
        "results/lowering/threshold.csv",
        "results/lowering/figures/threshold.png",
        "results/vibration/sweep.csv",
        "results/impact/summary.json",
        "results/impact/figures/impact.png",
        "results/status/status.json",
        "results/book/html/index.html",
    default_target: True
