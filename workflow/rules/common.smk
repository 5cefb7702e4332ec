# Shared set-up: validate the config before any job runs, and helpers for thin rules.
import json
import os
from pathlib import Path
import sys

from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

import yaml

from replicate.config import ConfigError, cross_key_errors, describe_errors, load_schema, scene_settings

SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")
EXPECTED = "config/expected_results.yaml"

try:
    validate(config, SCHEMA, set_default=False)
except WorkflowError:
    raise ConfigError(
        "invalid configuration:\n  " + "\n  ".join(describe_errors(config, load_schema(SCHEMA)))
    ) from None
_cross = cross_key_errors(config, yaml.safe_load(Path(EXPECTED).read_text(encoding="utf-8")))
if _cross:
    raise ConfigError("invalid configuration:\n  " + "\n  ".join(_cross))

PY = sys.executable  # the interpreter that runs Snakemake runs the library's tasks
TASK = f"{PY} -m replicate.cli"


def scene_params(scene):
    """A scene's settings at the chosen fidelity, as the JSON its task reads."""
    return json.dumps(scene_settings(config, scene), sort_keys=True)


def code(*modules):
    """Library modules a rule's results depend on (a package counts with all its modules):
    editing one reruns that scene only."""
    out = []
    for m in modules:
        path = Path("src/replicate") / m
        out += sorted(str(p) for p in path.rglob("*.py")) if path.is_dir() else [str(path)]
    return out


def f_tokens():
    return [f"{float(f):g}" for f in config["folded_chain"]["f_values"]]


def fidelity_tolerances(scene):
    return json.dumps(
        {name: preset[scene]["tolerance"] for name, preset in config["fidelities"].items()},
        sort_keys=True,
    )
