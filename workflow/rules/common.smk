# Shared set-up: validate the config before any job runs, and the helpers of thin rules.
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError

from replicate.reporting.book import files_read as book_files
from replicate.infra.config import (
    canonical,
    check_config,
    contact_sweep,
    fidelity_block,
    folded_discrete_sweep,
    folded_gap_sweeps,
    withdrawal_runs,
    impact_sweep,
    job_params,
    load_schema,
)
from replicate.infra.dependencies import closure
from replicate.reporting.status import audit_groups, files_read, load_claims, load_expected

SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")
EXPECTED = "config/expected_results.yaml"
CLAIMS = "config/claims.yaml"

# the one merge-and-validate: NaN and infinite numbers refused by key (a JSON Schema number accepts
# them), the schema's defaults filled in, every violation named, a missing or empty paper refused
check_config(config, load_schema(SCHEMA), yaml.safe_load(Path(EXPECTED).read_text(encoding="utf-8")), root=".")
if workflow.resource_settings.cores is not None and workflow.resource_settings.cores < 1:
    # --cores 0 would wait forever at "Select jobs to execute"
    raise WorkflowError(f"--cores {workflow.resource_settings.cores}: give at least 1 core (--cores N)")


def job(rule):
    """What the job of ``rule`` reads of the config (replicate.infra.config.job_params)."""
    return lambda wildcards: job_params(config, rule)


# the chain's stepping kernels, compiled by the rule chain_kernels into numba's cache
KERNELS = "results/benchmarks/chain_kernels.json"
ENGINE = "src/replicate/chain/engine.py"


def code(script):
    """The package modules a rule's script runs (its import closure): editing one reruns exactly
    the rules whose results it can change.  A script that steps a chain (its closure holds the
    engine) also reads the compiled kernels, so that they are compiled once, not in every job
    that starts before numba's cache has them."""
    modules = closure(f"workflow/scripts/{script}.py")
    return modules + [KERNELS] if ENGINE in modules and script != "chain_kernels" else modules


def figures(scene, names):
    """The figures of a scene, one named output each."""
    return {name: f"results/{scene}/figures/{name}.png" for name in names}


def animations(scene, names):
    """The animations of a scene (GIF), one named output each."""
    return {name: f"results/{scene}/figures/{name}.gif" for name in names}


def figure_meta(scene, names):
    """Beside each figure, the rule and the files it was drawn from (the book's captions read it)."""
    return [f"results/{scene}/figures/{name}.json" for name in names]


def withdrawal_files():
    """The bubble's withdrawal runs (replicate.infra.config.withdrawal_runs), one file each."""
    return [f"results/bubble/withdrawal/tau{r['withdraw_time']:g}_N{r['N']}_dt{r['dt']:g}"
            f"_B{r['bending_stiffness']:g}_R{r['lock_radius']:g}.json"
            for r in withdrawal_runs(fidelity_block(config, "bubble_withdrawal"))]


def folded_discrete_runs():
    """The releases: the N series at the smallest dt for every gap, the dt series at one N and gap."""
    return [f"results/folded_discrete/runs/N{r['N']}_gap{r['gap']:g}_dt{r['dt']:g}_{r['scheme']}.json"
            for r in folded_discrete_sweep(fidelity_block(config, "folded_discrete")).runs()]


def folded_discrete_gap_runs():
    """The finite-gap releases (replicate.infra.config.folded_gap_sweep); runs shared with the main
    sweep are the same files."""
    return [f"results/folded_discrete/runs/N{r['N']}_gap{r['gap']:g}_dt{r['dt']:g}_{r['scheme']}.json"
            for sweep in folded_gap_sweeps(fidelity_block(config, "folded_discrete")) for r in sweep.runs()]


def contact_runs(scene, pattern):
    """A contact scene's runs: the N series at dt_fixed and the dt series at n_fixed, each once."""
    return [pattern.format(N=r["N"], dt=f"{r['dt']:g}") for r in contact_sweep(fidelity_block(config, scene)).runs()]


def impact_runs(suffix):
    """The bubble runs the impact's summary reads (replicate.infra.config.impact_sweep)."""
    return [f"results/bubble/runs/N{r['N']}_dt{r['dt']:g}{suffix}" for r in impact_sweep(config).runs()]


def shown_run(scene, pattern):
    """The run of a contact scene whose frames the snapshots and the animation show."""
    p = fidelity_block(config, scene)
    return pattern.format(N=p["n_fixed"], dt=f"{p['dt_fixed']:g}")


def folded_discrete_frames_run(suffix):
    """The release whose frames the snapshots and the animation of the folded chain show."""
    r = fidelity_block(config, "folded_discrete")["frames_run"]
    return f"results/folded_discrete/runs/N{r['N']}_gap{r['gap']:g}_dt{r['dt']:g}_{r['scheme']}{suffix}"


def f_tokens():
    """The f values as the solves' file names spell them (``0.25``, ``1e-12``)."""
    return [f"{float(f):g}" for f in config["folded_chain"]["f_values"]]


def claim_thresholds(scene):
    """The thresholds that decide the verdicts of the claims a scene's summary measures."""
    return canonical(config["claims"][scene])


def audit_claim_groups():
    """The audit records each audit claim of config/claims.yaml reads (its labels or sections)."""
    return canonical(audit_groups(load_claims(CLAIMS), "symbolic/mutations.json"))


STATUS_FILES = files_read(load_expected(EXPECTED), load_claims(CLAIMS))  # results files the status reads, by name
