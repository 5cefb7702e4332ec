"""The workflow's configuration: JSON-Schema validation with plain messages, and fidelity presets.

``config/config.yaml`` holds every physical and numerical parameter.  The numerical ones sit in
``fidelities.<preset>.<scene>`` and the user picks a preset with ``--config fidelity=...``;
:func:`scene_settings` merges the physical settings of a scene with its preset.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import jsonschema
import yaml

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
CONFIG = ROOT / "config" / "config.yaml"


class ConfigError(ValueError):
    """A config value that is not allowed: names the key, the value and what is allowed."""


def _path(error: jsonschema.ValidationError) -> str:
    out = ""
    for part in error.absolute_path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "<top level>"


def _allowed(error: jsonschema.ValidationError) -> str:
    schema = error.schema if isinstance(error.schema, Mapping) else {}
    bits = []
    if "description" in schema:
        bits.append(schema["description"])
    for key in (
        "type",
        "enum",
        "minimum",
        "exclusiveMinimum",
        "maximum",
        "exclusiveMaximum",
        "minItems",
    ):
        if key in schema:
            bits.append(f"{key} {schema[key]}")
    return "; ".join(bits)


def describe_errors(config: Mapping, schema: Mapping) -> list[str]:
    """One message per violation: the key, the offending value and what is allowed."""
    validator = jsonschema.Draft202012Validator(schema)
    msgs = []
    for err in sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path))):
        if err.validator == "additionalProperties":
            known = sorted((err.schema.get("properties") or {}).keys())
            extra = sorted(set(err.instance) - set(known))
            msgs.append(f"config key '{_path(err)}': unknown key(s) {extra}; allowed keys are {known}")
            continue
        msgs.append(
            f"config key '{_path(err)}' = {err.instance!r} is not allowed: {err.message}."
            + (f" Allowed: {_allowed(err)}." if _allowed(err) else "")
        )
    return msgs


def load_schema(path: str | Path = SCHEMA) -> dict:
    return yaml.safe_load(Path(path).read_text(encoding="utf-8"))


def check_config(config: Mapping, schema: Mapping | None = None) -> None:
    """Raise :class:`ConfigError` listing every violation; return None if the config is valid."""
    msgs = describe_errors(config, schema or load_schema())
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))


def load_config(path: str | Path = CONFIG, **overrides) -> dict:
    """Load and validate a config file (as the workflow does), with top-level overrides."""
    cfg = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    cfg.update(overrides)
    check_config(cfg)
    return cfg


def scene_settings(config: Mapping, scene: str) -> dict:
    """A scene's physical settings merged with its numerical settings at the chosen fidelity."""
    fid = config["fidelity"]
    presets = config["fidelities"]
    if fid not in presets:
        raise ConfigError(f"config key 'fidelity' = {fid!r} is not allowed: choose one of {sorted(presets)}")
    merged = dict(config.get(scene, {}))
    merged.update(presets[fid].get(scene, {}))
    merged["fidelity"] = fid
    return merged
