"""The workflow's configuration: JSON-Schema validation with plain messages, and fidelity presets.

``config/config.yaml`` holds every physical and numerical parameter.  The numerical ones sit in
``fidelities.<preset>.<scene>`` and the user picks a preset with ``--config fidelity=...``;
:func:`scene_settings` merges the physical settings of a scene with its preset.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from pathlib import Path

import jsonschema
import yaml

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
CONFIG = ROOT / "config" / "config.yaml"
EXPECTED = ROOT / "config" / "expected_results.yaml"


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


def _dotted(where: str, key) -> str:
    if isinstance(key, int):
        return f"{where}[{key}]"
    return f"{where}.{key}" if where else str(key)


def non_finite_errors(node, where: str = "") -> list[str]:
    """Every NaN or infinite number in ``node``, by key.  YAML reads ``.nan`` and ``.inf`` as
    floats, and a JSON Schema ``number`` accepts them (NaN passes every bound): they are refused
    here, before any job, and never reach a model."""
    if isinstance(node, Mapping):
        items = node.items()
    elif isinstance(node, list | tuple):
        items = enumerate(node)
    else:
        if isinstance(node, float) and not math.isfinite(node):
            return [f"config key '{where or '<top level>'}' = {node!r} is not allowed: a number must be finite"]
        return []
    msgs = []
    for key, value in items:
        msgs += non_finite_errors(value, _dotted(where, key))
    return msgs


def describe_errors(config: Mapping, schema: Mapping) -> list[str]:
    """One message per violation: the key, the offending value and what is allowed; NaN and
    infinite numbers first (:func:`non_finite_errors`)."""
    msgs = non_finite_errors(config)
    if msgs:  # an infinite value also breaks a bound: one message per key is enough
        return msgs
    validator = jsonschema.Draft202012Validator(schema)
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


#: values that a headline of config/expected_results.yaml or a benchmark target reads
BENCHMARK_N_VALUES = (10, 1000)  # replicate.scenes.chain.benchmark: its two targets


def _ranges(node: Mapping, where: str) -> list[str]:
    msgs = []
    for key, value in node.items():
        here = f"{where}.{key}" if where else key
        if isinstance(value, Mapping):
            msgs += _ranges(value, here)
        elif key.endswith("_min") and key[:-4] + "_max" in node:
            top = node[key[:-4] + "_max"]
            if not value < top:
                msgs.append(f"config key '{here}' = {value!r} must lie below '{key[:-4]}_max' = {top!r}")
    return msgs


def _series(where: str, node) -> list[str]:
    """Refinement series: at least three values (an order needs a stable range), N rising, dt
    falling, and the falling chain's N with a constant ratio (Richardson extrapolation)."""
    msgs = []
    if not isinstance(node, Mapping):
        return msgs
    for key, seq in node.items():
        here = f"{where}.{key}"
        if isinstance(seq, Mapping):
            if key not in ("benchmark", "peers"):  # cost studies, not refinement series
                msgs += _series(here, seq)
            continue
        if key not in ("n_values", "dt_values"):
            continue
        if len(seq) < 3:
            msgs.append(f"config key '{here}' = {seq!r} needs at least three values to measure an order")
        elif key == "n_values" and not all(b > a for a, b in itertools.pairwise(seq)):
            msgs.append(f"config key '{here}' = {seq!r} must rise")
        elif key == "dt_values" and not all(b < a for a, b in itertools.pairwise(seq)):
            msgs.append(f"config key '{here}' = {seq!r} must fall")
        elif here.endswith("falling.n_values") and len({round(b / a, 9) for a, b in itertools.pairwise(seq)}) != 1:
            msgs.append(f"config key '{here}' = {seq!r} needs a constant ratio (Richardson extrapolation)")
    return msgs


CONTACT_SCENES = ("bubble", "lowering", "vibration")


def folded_discrete_sweep(p: Mapping) -> list[tuple[int, float, float, str]]:
    """The releases of the discrete folded chain, (N, gap, dt, scheme): the N series at the
    smallest dt for every gap, and the dt series at ``n_fixed`` and ``gap_fixed``, each once."""
    dt_min = min(p["dt_values"])
    runs = {(n, g, dt_min, s) for n in p["n_values"] for g in p["gaps"] for s in p["schemes"]}
    runs |= {(p["n_fixed"], p["gap_fixed"], dt, s) for dt in p["dt_values"] for s in p["schemes"]}
    return sorted(runs, key=lambda r: (r[3], -r[1], -r[2], r[0]))


def _scene_runs(preset: str, settings: Mapping) -> list[str]:
    """The runs a figure or a dt series reads must be among those a preset runs."""
    msgs = []
    for scene in CONTACT_SCENES:
        p = settings.get(scene, {})
        if "n_fixed" in p and p["n_fixed"] not in p.get("n_values", []):
            msgs.append(f"config key 'fidelities.{preset}.{scene}.n_fixed' = {p['n_fixed']!r} must be one of its "
                        "n_values: the dt series and the snapshots are drawn at it")
        if "dt_fixed" in p and p["dt_fixed"] not in p.get("dt_values", []):
            msgs.append(f"config key 'fidelities.{preset}.{scene}.dt_fixed' = {p['dt_fixed']!r} must be one of "
                        "its dt_values")
    fd = settings.get("folded_discrete", {})
    if {"n_fixed", "gap_fixed", "n_values", "gaps"} <= set(fd):
        if fd["n_fixed"] not in fd["n_values"] or fd["gap_fixed"] not in fd["gaps"]:
            msgs.append(f"config keys 'fidelities.{preset}.folded_discrete.n_fixed' and 'gap_fixed' must be "
                        "among its n_values and gaps")
        run = fd.get("frames_run")
        if run and (run["N"], run["gap"], run["dt"], run["scheme"]) not in folded_discrete_sweep(fd):
            msgs.append(f"config key 'fidelities.{preset}.folded_discrete.frames_run' = {run!r} must be one of "
                        "the releases run")
    return msgs


def cross_key_errors(config: Mapping, expected: Mapping | None = None) -> list[str]:
    """Constraints between keys that a JSON Schema cannot state: each ``*_min`` below its
    ``*_max``; refinement series that can measure an order; and every value that a headline
    (``expected``, as loaded from config/expected_results.yaml) or a benchmark target reads."""
    msgs = _ranges(config, "")
    for preset, settings in config.get("fidelities", {}).items():
        msgs += _series(f"fidelities.{preset}", settings)
        bench = settings.get("chain", {}).get("benchmark", {}).get("n_values", [])
        for n in BENCHMARK_N_VALUES:
            if n not in bench:
                msgs.append(
                    f"config key 'fidelities.{preset}.chain.benchmark.n_values' = {bench!r} must hold {n}: "
                    "a benchmark target reads it"
                )
        msgs += _scene_runs(preset, settings)
    speeds = config.get("lowering", {}).get("speeds", [])
    if not all(b > a for a, b in itertools.pairwise(speeds)):
        msgs.append(f"config key 'lowering.speeds' = {speeds!r} must rise: a threshold is read between them")
    shown = config.get("lowering", {}).get("frames_speed")
    if shown is not None and shown not in speeds:
        msgs.append(f"config key 'lowering.frames_speed' = {shown!r} must be one of lowering.speeds")
    f_values = [float(f) for f in config.get("folded_chain", {}).get("f_values", [])]
    for h in (expected or {}).get("headlines", []):
        src = h["source"]
        reads_f = src.get("csv") == "folded_chain/summary.csv" and "f" in src.get("where", {})
        if reads_f and float(src["where"]["f"]) not in f_values:
            msgs.append(
                f"config key 'folded_chain.f_values' = {f_values!r} must hold f = {src['where']['f']}: "
                f"headline {h['id']} reads it"
            )
    return msgs


def input_errors(config: Mapping, root: str | Path = ".") -> list[str]:
    """Files the config names, checked before any job: a missing or empty paper would otherwise
    pass unnoticed while results exist ("Nothing to be done"), or delete the audit's results
    and then fail.  ``root`` is the folder that relative paths start from (the workflow's)."""
    path = config.get("paper")
    if path is None:
        return []
    full = Path(root) / path
    if not full.is_file():
        return [f"config key 'paper' = {path!r} is not allowed: no such file ({full.resolve()})"]
    if not full.read_text(encoding="utf-8", errors="replace").strip():
        return [f"config key 'paper' = {path!r} is not allowed: the file is empty; the audit reads the paper's LaTeX"]
    return []


def check_config(
    config: Mapping, schema: Mapping | None = None, expected: Mapping | None = None, root: str | Path | None = None
) -> None:
    """Raise :class:`ConfigError` listing every violation; return None if the config is valid.
    With ``root`` (the folder relative paths start from), the files it names are checked too."""
    msgs = describe_errors(config, schema or load_schema())
    if not msgs:
        msgs = cross_key_errors(config, expected) + (input_errors(config, root) if root is not None else [])
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))


def load_config(path: str | Path = CONFIG, expected: str | Path | None = EXPECTED, **overrides) -> dict:
    """Load and validate a config file (as the workflow does, from the project's root), with
    top-level overrides."""
    cfg = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    cfg.update(overrides)
    exp = yaml.safe_load(Path(expected).read_text(encoding="utf-8")) if expected else None
    check_config(cfg, expected=exp, root=ROOT)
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
