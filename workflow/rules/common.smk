# Shared set-up: validate the config before any job runs, and the helpers of thin rules.
import json
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from replicate.book import files_read as book_files
from replicate.config import (
    ConfigError,
    cross_key_errors,
    describe_errors,
    folded_discrete_sweep,
    input_errors,
    load_schema,
)
from replicate.dependencies import closure
from replicate.status import files_read, load_expected

SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")
EXPECTED = "config/expected_results.yaml"


def _refuse(msgs):
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))


# NaN and infinite numbers (which a JSON Schema number accepts) and the schema, with plain messages
_refuse(describe_errors(config, load_schema(SCHEMA)))
validate(config, SCHEMA, set_default=True)  # the schema holds the defaults
_refuse(
    cross_key_errors(config, yaml.safe_load(Path(EXPECTED).read_text(encoding="utf-8")))
    + input_errors(config, ".")  # a missing or empty paper, before any job
)
if workflow.resource_settings.cores is not None and workflow.resource_settings.cores < 1:
    # --cores 0 would wait forever at "Select jobs to execute"
    raise WorkflowError(f"--cores {workflow.resource_settings.cores}: give at least 1 core (--cores N)")


def canonical(value):
    """Keys sorted at every level: Snakemake compares params as text, so the order in which a
    config file happens to list its keys must not rerun a rule."""
    return json.loads(json.dumps(value, sort_keys=True))


def settings(scene):
    """A scene's physical settings merged with its numerical ones at the chosen fidelity."""
    return canonical({**config.get(scene, {}), **numerics_block(scene), "fidelity": config["fidelity"]})


def physical(scene):
    """A scene's physical settings."""
    return canonical(config[scene])


def numerics(scene, study):
    """The numerical settings of one study of a scene at the chosen fidelity."""
    return canonical(lookup(dpath=f"fidelities/{config['fidelity']}/{scene}/{study}", within=config))


def numerics_block(scene):
    """The numerical settings of a scene at the chosen fidelity."""
    return canonical(lookup(dpath=f"fidelities/{config['fidelity']}/{scene}", within=config))


def code(script):
    """The package modules a rule's script runs (its import closure): editing one reruns exactly
    the rules whose results it can change."""
    return closure(f"workflow/scripts/{script}.py")


def figures(scene, names):
    """The figures of a scene, one named output each."""
    return {name: f"results/{scene}/figures/{name}.png" for name in names}


def animations(scene, names):
    """The animations of a scene (GIF), one named output each."""
    return {name: f"results/{scene}/figures/{name}.gif" for name in names}


def figure_meta(scene, names):
    """Beside each figure, the rule and the files it was drawn from (the book's captions read it)."""
    return [f"results/{scene}/figures/{name}.json" for name in names]


def folded_discrete_runs():
    """The releases: the N series at the smallest dt for every gap, the dt series at one N and gap."""
    return [f"results/folded_discrete/runs/N{n}_gap{g:g}_dt{dt:g}_{s}.json"
            for n, g, dt, s in folded_discrete_sweep(numerics_block("folded_discrete"))]


def contact_runs(scene, pattern):
    """A contact scene's runs: the N series at dt_fixed and the dt series at n_fixed, each once."""
    p = numerics_block(scene)
    pairs = {(n, p["dt_fixed"]) for n in p["n_values"]} | {(p["n_fixed"], dt) for dt in p["dt_values"]}
    return [pattern.format(N=n, dt=f"{dt:g}") for n, dt in sorted(pairs, key=lambda nd: (-nd[1], nd[0]))]


def shown_run(scene, pattern):
    """The run of a contact scene whose frames the snapshots and the animation show."""
    p = numerics_block(scene)
    return pattern.format(N=p["n_fixed"], dt=f"{p['dt_fixed']:g}")


def contact_run_params(scene):
    """What one run of a contact scene depends on (not the list of runs)."""
    keys = ("record_dt", "max_halvings")
    return canonical({**physical(scene), **{k: numerics_block(scene)[k] for k in keys}})


def folded_discrete_frames_run(suffix):
    """The release whose frames the snapshots and the animation of the folded chain show."""
    r = numerics_block("folded_discrete")["frames_run"]
    return f"results/folded_discrete/runs/N{r['N']}_gap{r['gap']:g}_dt{r['dt']:g}_{r['scheme']}{suffix}"


def f_tokens():
    return [f"{float(f):g}" for f in config["folded_chain"]["f_values"]]


def fidelity_tolerances(scene):
    return canonical({name: preset[scene]["tolerance"] for name, preset in config["fidelities"].items()})


STATUS_FILES = files_read(load_expected(EXPECTED))  # results files the status reads, by name
