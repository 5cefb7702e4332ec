"""The workflow's configuration: JSON-Schema validation with plain messages, and fidelity presets.

``config/config.yaml`` holds every physical and numerical parameter.  The numerical ones sit in
``fidelities.<preset>.<scene>``; the user picks a preset with ``--config fidelity=...``.
:func:`check_config` fills the schema's defaults and validates (the workflow runs it before any
job); :func:`job_params` gives each rule exactly the settings its job reads (:data:`JOB_PARAMS`),
so that a change reruns only the jobs that read it; :func:`contact_sweep` and
:func:`folded_discrete_sweep` give the runs of a refinement study (:mod:`replicate.numerics.refinement`).
"""

from __future__ import annotations

import itertools
import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from replicate.infra.sources import parse as parse_source
from replicate.numerics.refinement import RefinementError, Sweep, sweep_of

if TYPE_CHECKING:
    import jsonschema
# jsonschema (a tenth of a CPU-second) is imported by the validating functions alone: the workflow
# validates once, before any job, and the jobs that read a sweep from here never load it

ROOT = Path(__file__).resolve().parents[3]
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


def _with_defaults(validator_class):
    """A validator that fills in every ``default`` of the schema where the config has no value."""
    import jsonschema

    properties = validator_class.VALIDATORS["properties"]

    def fill(validator, props, instance, schema):
        if isinstance(instance, dict):
            for name, sub in props.items():
                if isinstance(sub, Mapping) and "default" in sub:
                    instance.setdefault(name, sub["default"])
        yield from properties(validator, props, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": fill})


def fill_defaults(config: dict, schema: Mapping) -> dict:
    """Fill in, in place, the schema's defaults where ``config`` has no value; return it."""
    import jsonschema

    for _ in _with_defaults(jsonschema.Draft202012Validator)(schema).iter_errors(config):
        pass
    return config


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
    import jsonschema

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
BENCHMARK_N_VALUES = (10, 1000)  # replicate.tasks.chain.benchmark: its two targets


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


CONTACT_SCENES = ("bubble",)


def contact_sweep(p: Mapping) -> Sweep:
    """A contact scene's runs from its preset ``p``: the N series (``n_values``) at ``dt_fixed``
    and the dt series (``dt_values``) at ``n_fixed`` (:func:`replicate.numerics.refinement.sweep_of`)."""
    return sweep_of(p)


def withdrawal_sweeps(p: Mapping) -> tuple[Sweep, Sweep]:
    """The bubble's withdrawal study (``fidelities.<preset>.bubble_withdrawal``): the ideal chain's
    N series at ``dt_fixed`` (at every withdrawal time where ``cross_withdraw_times``, else at
    ``withdraw_time_fixed``), its dt series at ``n_fixed`` and its withdrawal-time series at
    ``n_fixed``; and the stiffer chains', an N series (``stiff_n_values``) for every case of
    ``stiff_cases`` at the fixed withdrawal time and dt.  Each run: N, dt, withdraw_time,
    bending_stiffness, lock_radius (0: no lock)."""
    ideal = sweep_of({k: p[k] for k in SWEEP_KEYS}, withdraw_time=(p["withdraw_times"], p["withdraw_time_fixed"]),
                     bending_stiffness=([0.0], 0.0), lock_radius=([0.0], 0.0))
    if p["cross_withdraw_times"]:
        ideal = Sweep(ideal.axes, ideal.fixed, across={"N": ["withdraw_time"]})
    cases = p["stiff_cases"]
    stiff = Sweep({"N": p["stiff_n_values"], "dt": [p["dt_fixed"]], "withdraw_time": [p["withdraw_time_fixed"]],
                   "case": [(c["bending_stiffness"], c["lock_radius"]) for c in cases]},
                  {"N": p["stiff_n_values"][-1]})
    return ideal, stiff


def withdrawal_runs(p: Mapping) -> list[dict]:
    """Every run of :func:`withdrawal_sweeps`, each once, as dicts of withdraw_time, N, dt,
    bending_stiffness and lock_radius."""
    ideal, stiff = withdrawal_sweeps(p)
    keys = ("withdraw_time", "N", "dt", "bending_stiffness", "lock_radius")
    out = [{k: r[k] for k in keys} for r in ideal.runs()]
    for r in stiff.runs():
        b, lock = r["case"]
        out.append({"withdraw_time": r["withdraw_time"], "N": r["N"], "dt": r["dt"], "bending_stiffness": b,
                    "lock_radius": lock})
    unique = []
    for r in out:
        if r not in unique:
            unique.append(r)
    return unique


def folded_discrete_sweep(p: Mapping) -> Sweep:
    """The releases of the discrete folded chain: the N series at the smallest dt for every gap,
    and the dt series at ``n_fixed`` and ``gap_fixed``, each for every scheme."""
    return Sweep({"N": p["n_values"], "dt": p["dt_values"], "gap": p["gaps"], "scheme": p["schemes"]},
                 {"N": p["n_fixed"], "dt": min(p["dt_values"]), "gap": p["gap_fixed"]}, across={"N": ["gap"]})


def folded_gap_sweeps(p: Mapping) -> tuple[Sweep, Sweep]:
    """The releases of the finite-gap study (``p['finite_gap']``), all RATTLE: the N series at
    one dt for every gap, and the dt check (``dt_check`` against ``dt``) at the main sweep's
    ``n_fixed`` and ``gap_fixed``."""
    g = p["finite_gap"]
    grid = Sweep({"N": g["n_values"], "gap": sorted(g["gaps"], reverse=True), "dt": [g["dt"]], "scheme": ["rattle"]},
                 {"N": max(g["n_values"]), "gap": min(g["gaps"])}, across={"N": ["gap"]})
    check = Sweep({"N": [p["n_fixed"]], "gap": [p["gap_fixed"]], "dt": [g["dt_check"], g["dt"]], "scheme": ["rattle"]},
                  {"dt": g["dt"]})
    return grid, check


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
    discrete = settings.get("folded_discrete", {})
    if {"n_fixed", "gap_fixed", "n_values", "gaps"} <= set(discrete):
        if discrete["n_fixed"] not in discrete["n_values"] or discrete["gap_fixed"] not in discrete["gaps"]:
            msgs.append(f"config keys 'fidelities.{preset}.folded_discrete.n_fixed' and 'gap_fixed' must be "
                        "among its n_values and gaps")
        run = discrete.get("frames_run")
        try:
            held = run is None or folded_discrete_sweep(discrete).holds(run)
        except RefinementError as exc:
            msgs.append(f"config key 'fidelities.{preset}.folded_discrete' does not make a sweep: {exc}")
        else:
            if not held:
                msgs.append(f"config key 'fidelities.{preset}.folded_discrete.frames_run' = {run!r} must be one "
                            "of the releases run")
    return msgs


def _lowering_threshold_errors(p: Mapping) -> list[str]:
    """The lowering threshold's speeds rise and each protocol axis holds its fixed value."""
    msgs = []
    speeds = p.get("speeds", [])
    if not all(b > a for a, b in itertools.pairwise(speeds)):
        msgs.append(f"config key 'lowering_threshold.speeds' = {speeds!r} must rise: a threshold is read between them")
    for axis in ("initial_height", "length", "ramp_time"):
        a = p.get(axis, {})
        if "fixed" in a and a["fixed"] not in a.get("values", []):
            msgs.append(f"config key 'lowering_threshold.{axis}.fixed' = {a['fixed']!r} must be one of its values "
                        f"{a.get('values')!r}: the other series pass through it")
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
    msgs += _lowering_threshold_errors(config.get("lowering_threshold", {}))
    f_values = [float(f) for f in config.get("folded_chain", {}).get("f_values", [])]
    for h in (expected or {}).get("headlines", []):
        src = parse_source(h["source"])  # either form of replicate.infra.sources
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
    if not (full := Path(root) / path).is_file():
        return [f"config key 'paper' = {path!r} is not allowed: no such file ({full.resolve()})"]
    if not full.read_text(encoding="utf-8", errors="replace").strip():
        return [f"config key 'paper' = {path!r} is not allowed: the file is empty; the audit reads the paper's LaTeX"]
    return []


def check_config(config: dict, schema: Mapping | None = None, expected: Mapping | None = None,
                 root: str | Path | None = None) -> dict:
    """The one merge-and-validate, the one the workflow runs: fill in the schema's defaults (in
    place), then raise :class:`ConfigError` listing every violation of the schema (NaN and
    infinite numbers first) or, if none, of :func:`cross_key_errors` and, with ``root`` (the
    folder relative paths start from), :func:`input_errors`; return the config."""
    schema = schema or load_schema()
    fill_defaults(config, schema)
    msgs = describe_errors(config, schema)  # NaN and infinite numbers first (non_finite_errors)
    if not msgs:
        msgs = cross_key_errors(config, expected) + (input_errors(config, root) if root is not None else [])
    if msgs:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(msgs))
    return config


def load_config(path: str | Path = CONFIG, expected: str | Path | None = EXPECTED, **overrides) -> dict:
    """Load and validate a config file (as the workflow does, from the project's root), with
    top-level overrides."""
    cfg = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    cfg.update(overrides)
    exp = yaml.safe_load(Path(expected).read_text(encoding="utf-8")) if expected else None
    return check_config(cfg, expected=exp, root=ROOT)


# ------------------------------------------------------------------------------------------
# what each job is given: one getter per rule, each job's params what it reads
# ------------------------------------------------------------------------------------------
def fidelity_block(config: Mapping, scene: str) -> dict:
    """A scene's numerical settings at the chosen fidelity."""
    fid = config["fidelity"]
    presets = config["fidelities"]
    if fid not in presets:
        raise ConfigError(f"config key 'fidelity' = {fid!r} is not allowed: choose one of {sorted(presets)}")
    if scene not in presets[fid]:
        raise ConfigError(f"config key 'fidelities.{fid}' has no block '{scene}'")
    return dict(presets[fid][scene])


def _pick(node: Mapping, *keys: str) -> dict:
    return {k: node[k] for k in keys}


SWEEP_KEYS = ("n_values", "n_fixed", "dt_fixed", "dt_values")  # a contact scene's refinement study
AUDIT_BUDGET = "audit_check_budget_s"  # the CPU seconds one audit check may spend (both audit rules read it)


def _with_fidelity(config: Mapping, params: Mapping) -> dict:
    return {**params, "fidelity": config["fidelity"]}


def _folded_chain_solve(c):
    return _with_fidelity(c, {**_pick(c["folded_chain"], "length", "gravity", "mass_per_length"),
                              **_pick(fidelity_block(c, "folded_chain"), "route", "n_output", "n_end", "y_min",
                                      "reference_dps")})


def _folded_chain_pareto(c):
    """The routes' study, and the tolerance of every preset (it names the cheapest route of each)."""
    tolerances = {name: p["folded_chain"]["tolerance"] for name, p in c["fidelities"].items()}
    study = _pick(fidelity_block(c, "folded_chain"), "route", "n_output", "n_end", "y_min", "pareto")
    return _with_fidelity(c, {**study, "tolerances": tolerances})


def _folded_chain_benchmark(c):
    p = fidelity_block(c, "folded_chain")
    return _with_fidelity(c, {**_pick(p, "route", "n_output", "benchmark"),
                              "pareto": _pick(p["pareto"], "f_values")})


def _chain_study(study: str, *physical: str):
    def get(c):
        return {**fidelity_block(c, "chain")[study], **_pick(c["chain"], *physical)}

    return get


def _contact_run(scene: str, *physical: str):
    def get(c):
        return {**_pick(c[scene], *physical), **_pick(fidelity_block(c, scene), "record_dt", "max_halvings")}

    return get


def _contact_summary(scene: str):
    """A contact scene's summary: its refinement study, the refinement gate and the thresholds;
    with the scene's physical settings, which the book quotes from the summary's provenance."""
    def get(c):
        return _with_fidelity(c, {**c[scene], **_pick(fidelity_block(c, scene), *SWEEP_KEYS),
                                  "refinement": c["refinement"]})

    return get


def _impact_summary(c):
    """The bubble's impact read record by record: the bubble's windows, kink angle, force tolerance and
    sweep, the impact's dt series and thresholds, and the refinement gate."""
    return _with_fidelity(c, {"scene": _pick(c["bubble"]["scene"], "blade_window", "free_window"),
                              "thresholds": _pick(c["bubble"]["thresholds"], "kink_deg", "force_rel_tolerance"),
                              **_pick(fidelity_block(c, "bubble"), *SWEEP_KEYS),
                              "impact": {**fidelity_block(c, "impact"), **c["impact"]},
                              "taut_kinked_min": c["taut_impact"]["thresholds"]["taut_kinked_min"],
                              "refinement": c["refinement"]})


def impact_sweep(config: Mapping) -> Sweep:
    """The bubble runs the impact's summary reads: the N series at the bubble's dt_fixed and the dt
    series of ``fidelities.<f>.impact`` at its N."""
    b, i = fidelity_block(config, "bubble"), fidelity_block(config, "impact")
    return Sweep({"N": tuple(b["n_values"]), "dt": tuple(i["dt_values"])}, {"N": i["n"], "dt": b["dt_fixed"]})


JOB_PARAMS = {
    "audit": lambda c: _pick(c, "paper", AUDIT_BUDGET),
    "audit_mutations": lambda c: _with_fidelity(c, {**fidelity_block(c, "symbolic"), **_pick(c, AUDIT_BUDGET)}),
    "folded_chain_solve": _folded_chain_solve,
    "folded_chain_summary": lambda c: _with_fidelity(c, _pick(fidelity_block(c, "folded_chain"), "reference_dps")),
    "folded_chain_pareto": _folded_chain_pareto,
    "folded_chain_benchmark": _folded_chain_benchmark,
    "peeling": lambda c: _with_fidelity(c, {**c["peeling"], **fidelity_block(c, "peeling")}),
    "admissibility": lambda c: _with_fidelity(c, {**c["admissibility"], **fidelity_block(c, "admissibility")}),
    "chain_hanging": _chain_study("hanging", "mode_amplitude"),
    "chain_falling": _chain_study("falling", "falling_fraction"),
    "chain_energy": _chain_study("energy", "swing_angle_deg"),
    "chain_heap": _chain_study("heap", "lift_speed", "pull_speed"),
    "chain_pickup": _chain_study("pickup"),
    "chain_benchmark": lambda c: fidelity_block(c, "chain")["benchmark"],
    "folded_discrete_run": lambda c: _pick(fidelity_block(c, "folded_discrete"), "max_halvings"),
    "folded_discrete_summary": lambda c: _with_fidelity(c, _pick(
        fidelity_block(c, "folded_discrete"), "n_values", "gaps", "dt_values", "schemes", "n_fixed", "gap_fixed",
        "finite_gap")),
    "peers_benchmark": lambda c: fidelity_block(c, "peers"),
    "bubble_run": _contact_run("bubble", "scene"),
    "bubble_summary": lambda c: {k: v for k, v in _contact_summary("bubble")(c).items() if k != "withdrawal"},
    "lowering_threshold_run": lambda c: {**c["lowering_threshold"], **fidelity_block(c, "lowering_threshold")},
    "lowering_threshold_summary": _contact_summary("lowering_threshold"),
    "bubble_withdrawal_run": lambda c: {**_pick(c["bubble"], "scene", "withdrawal"),
                                        **_pick(fidelity_block(c, "bubble_withdrawal"), "record_dt", "max_halvings")},
    "bubble_withdrawal_summary": lambda c: _with_fidelity(c, {**_pick(c["bubble"], "scene", "withdrawal", "thresholds"),
                                                              **fidelity_block(c, "bubble_withdrawal"),
                                                              "refinement": c["refinement"]}),
    "vibration_sweep": lambda c: _with_fidelity(c, {**c["vibration"]["sweep"], **fidelity_block(c, "vibration_sweep"),
                                                    "refinement": c["refinement"]}),
    "moving_string": lambda c: _with_fidelity(c, {**_pick(fidelity_block(c, "bubble"), *SWEEP_KEYS),
                                                  "thresholds": _pick(c["bubble"]["thresholds"],
                                                                      "carried_kink_rel_tolerance", "keeps_fraction",
                                                                      "law_fraction"),
                                                  "refinement": c["refinement"]}),
    "impact_summary": _impact_summary,
    "taut_impact": lambda c: _with_fidelity(c, {**c["taut_impact"], **fidelity_block(c, "taut_impact"),
                                                "refinement": c["refinement"]}),
    "status": lambda c: _with_fidelity(c, {}),
    "book": lambda c: _with_fidelity(c, {}),
}


def canonical(value):
    """Keys sorted at every level: Snakemake compares params as text, so the order in which a
    config file happens to list its keys must not rerun a rule."""
    return json.loads(json.dumps(value, sort_keys=True))


def job_params(config: Mapping, rule: str) -> dict:
    """What the job of ``rule`` reads of the (validated) config, keys sorted (:data:`JOB_PARAMS`)."""
    if rule not in JOB_PARAMS:
        raise ConfigError(f"rule = {rule!r} has no params getter: the rules given params are {sorted(JOB_PARAMS)}")
    return canonical(JOB_PARAMS[rule](config))
