"""Bad config is refused with one message naming the key, the value and what is allowed."""

import copy

import numpy as np
import pytest
import yaml

from replicate.infra.config import (
    CONFIG,
    ConfigError,
    check_config,
    describe_errors,
    input_errors,
    job_params,
    load_config,
    load_schema,
)

ROOT = CONFIG.parents[1]
EXPECTED = yaml.safe_load((ROOT / "config/expected_results.yaml").read_text())


@pytest.fixture(scope="session")
def _loaded():
    """The shipped config, loaded and validated once (a YAML parse and a validation take a
    tenth of a second or more each)."""
    return load_config(), load_schema()


@pytest.fixture
def cfg(_loaded):
    return copy.deepcopy(_loaded[0])


@pytest.fixture
def schema(_loaded):
    """The config's schema (load_schema), a fresh copy for each test."""
    return copy.deepcopy(_loaded[1])


@pytest.mark.parametrize(
    ("edit", "key", "words"),
    [
        (
            lambda c: c["folded_chain"].__setitem__("f_values", [0.0, 1.5]),
            "folded_chain.f_values[1]",
            ["1.5", "maximum of 1", "f in [0, 1]"],
        ),
        (
            lambda c: c["folded_chain"].__setitem__("f_values", [-0.2]),
            "folded_chain.f_values[0]",
            ["-0.2", "minimum of 0"],
        ),
        (lambda c: c["folded_chain"].__setitem__("length", -1.0), "folded_chain.length", ["-1.0", "l > 0", "1e-50"]),
        (
            lambda c: c["folded_chain"].__setitem__("gravity", "strong"),
            "folded_chain.gravity",
            ["'strong'", "not of type 'number'"],
        ),
        (lambda c: c.__setitem__("speed", 3), "<top level>", ["unknown key(s) ['speed']"]),
        (
            lambda c: c["fidelities"]["ci"]["folded_chain"].__setitem__("n_output", 3),
            "fidelities.ci.folded_chain.n_output",
            ["3", "at least 10"],
        ),
        (lambda c: c.__setitem__("fidelity", "fast"), "fidelity", ["'fast'", "draft, ci or publication"]),
    ],
)
def test_bad_values_are_named(cfg, schema, edit, key, words):
    bad = copy.deepcopy(cfg)
    edit(bad)
    with pytest.raises(ConfigError) as err:
        check_config(bad, schema)
    msg = str(err.value)
    assert f"'{key}'" in msg
    for w in words:
        assert w in msg


def test_the_shipped_config_is_valid_and_each_job_is_given_its_preset(cfg):
    check_config(cfg)
    for fid in ("draft", "ci", "publication"):
        p = job_params({**cfg, "fidelity": fid}, "folded_chain_solve")
        assert p["fidelity"] == fid
        assert p["n_output"] == cfg["fidelities"][fid]["folded_chain"]["n_output"]
        assert p["length"] == cfg["folded_chain"]["length"]
    assert cfg["fidelity"] == "publication"
    assert job_params(cfg, "folded_chain_pareto")["tolerances"]["publication"] <= 1e-10
    with pytest.raises(ConfigError, match="'fast'"):
        job_params({**cfg, "fidelity": "fast"}, "bubble_run")
    with pytest.raises(ConfigError, match="no params getter"):
        job_params(cfg, "no_such_rule")


def test_the_schema_defaults_are_filled_in_by_the_one_validation(cfg):
    raw = yaml.safe_load(CONFIG.read_text())
    del raw["fidelity"]
    given = copy.deepcopy(raw)
    del raw["vibration"]["sweep"]["line"]["anchored"]
    checked = check_config(raw)
    assert checked["fidelity"] == "publication"
    assert checked["vibration"]["sweep"]["line"]["anchored"] is False  # inside a $ref
    given["vibration"]["sweep"]["line"]["anchored"] = True
    assert check_config(given)["vibration"]["sweep"]["line"]["anchored"] is True  # a value given is kept


def _changed(cfg, edit):
    """The rules whose params an edit of the config changes."""
    new = copy.deepcopy(cfg)
    edit(new)
    from replicate.infra.config import JOB_PARAMS

    return {rule for rule in JOB_PARAMS if job_params(cfg, rule) != job_params(new, rule)}


def test_each_job_is_given_what_it_reads_and_no_more(cfg):
    # one more f value: no solve's params change (the new solve is a new job), nor any other rule's
    assert _changed(cfg, lambda c: c["folded_chain"]["f_values"].append(0.1)) == set()
    # a threshold of the kink call: the summary only, not the runs
    # (and the withdrawal study's and the impact's, which read the bubble's records by the same kink angle)
    assert _changed(cfg, lambda c: c["bubble"]["thresholds"].__setitem__("kink_deg", 20.0)) == {
        "bubble_summary", "bubble_withdrawal_summary", "impact_summary"}
    assert _changed(cfg, lambda c: c["bubble"]["thresholds"].__setitem__("smooth_width", 0.05)) == {
        "bubble_summary", "bubble_withdrawal_summary"}
    # the withdrawal study's band: its runs (they read the turn at every record) and its summary
    assert _changed(cfg, lambda c: c["bubble"]["withdrawal"].__setitem__("band", [0.05, 0.12])) == {
        "bubble_withdrawal_run", "bubble_withdrawal_summary"}
    assert _changed(cfg, lambda c: c["refinement"].__setitem__("order_max", 8.0)) == {
        "bubble_summary", "moving_string", "bubble_withdrawal_summary", "lowering_threshold_summary",
        "vibration_sweep", "impact_summary", "taut_impact"}
    # the lowering threshold's reaction cut: its runs (the per-speed tallies) and its summary
    assert _changed(cfg, lambda c: c["lowering_threshold"]["thresholds"].__setitem__("reaction_min", 0.04)) == {
        "lowering_threshold_run", "lowering_threshold_summary"}
    # the taut sweep's reaction threshold: its one job
    assert _changed(cfg, lambda c: c["vibration"]["sweep"]["thresholds"].__setitem__("reaction_min", 0.06)) == {
        "vibration_sweep"}
    assert _changed(cfg, lambda c: c["impact"]["thresholds"].__setitem__("smooth_fraction", 0.2)) == {
        "impact_summary"}
    assert _changed(cfg, lambda c: c["fidelities"]["publication"]["impact"]["dt_values"].append(3.125e-5)) == {
        "impact_summary"}
    # the taut impact's tension ratios: its own runs, not the bubble's
    assert _changed(cfg, lambda c: c["taut_impact"]["tension_ratios"].append(0.9)) == {"taut_impact"}
    # one physical setting of the chain: its one study
    assert _changed(cfg, lambda c: c["chain"].__setitem__("pull_speed", 3.0)) == {"chain_heap"}
    # another N in the bubble's N series: its summary (the new run is a new job), not the runs
    assert _changed(cfg, lambda c: c["fidelities"]["publication"]["bubble"]["n_values"].append(7200)) == {
        "bubble_summary", "moving_string", "impact_summary"}
    # a preset's tolerance: only the routes' study, which names the cheapest route of every preset
    assert _changed(cfg, lambda c: c["fidelities"]["draft"]["folded_chain"].__setitem__("tolerance", 1e-5)) == {
        "folded_chain_pareto"}
    fc = job_params(cfg, "folded_chain_solve")
    assert set(fc) == {"fidelity", "length", "gravity", "mass_per_length", "route", "n_output", "n_end", "y_min",
                       "reference_dps"}


NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize(
    ("edit", "key", "shown"),
    [
        (lambda c: c["folded_chain"].__setitem__("gravity", NAN), "folded_chain.gravity", "nan"),
        (lambda c: c["folded_chain"].__setitem__("length", INF), "folded_chain.length", "inf"),
        (lambda c: c["folded_chain"].__setitem__("f_values", [0.0, NAN]), "folded_chain.f_values[1]", "nan"),
        (lambda c: c["fidelities"]["ci"]["folded_chain"].__setitem__("y_min", -INF),
         "fidelities.ci.folded_chain.y_min", "-inf"),
        (lambda c: c["chain"].__setitem__("lift_speed", INF), "chain.lift_speed", "inf"),  # no upper bound
        (lambda c: c["bubble"]["scene"].__setitem__("chain_start", NAN), "bubble.scene.chain_start", "nan"),
    ],
)
def test_non_finite_numbers_are_refused_by_key(cfg, schema, edit, key, shown):
    bad = copy.deepcopy(cfg)
    edit(bad)
    msgs = describe_errors(bad, schema)
    assert msgs == [f"config key '{key}' = {shown} is not allowed: a number must be finite"]
    with pytest.raises(ConfigError, match="finite"):
        check_config(bad, schema)


def test_the_schemas_bounds_are_the_librarys(schema):
    from replicate.continuum import folded_chain as fc

    numerics = schema["$defs"]["folded_chain_numerics"]["properties"]
    assert numerics["y_min"]["minimum"] == fc.Y_FLOOR
    assert numerics["y_min"]["exclusiveMaximum"] == 1e-2
    rtols = numerics["pareto"]["properties"]["rtols"]["items"]
    assert (rtols["minimum"], rtols["maximum"]) == (100 * np.finfo(float).eps, 1e-3)
    scene = schema["properties"]["folded_chain"]["properties"]
    for key in ("length", "gravity", "mass_per_length"):
        assert (scene[key]["minimum"], scene[key]["maximum"]) == fc.SCALE_RANGE, key
    # the ends themselves are solved; a value the schema refuses, the library refuses too
    fc.solve(0.5, n_output=10, n_end=3, y_min=fc.Y_FLOOR, length=fc.SCALE_RANGE[1])
    with pytest.raises(fc.FoldedChainError, match="y_min"):
        fc.solve(0.5, n_output=10, n_end=3, y_min=1e-200)


def test_y_min_far_below_the_library_floor_is_refused(cfg, schema):
    bad = copy.deepcopy(cfg)
    bad["fidelities"]["draft"]["folded_chain"]["y_min"] = 1e-200
    (msg,) = describe_errors(bad, schema)
    assert "'fidelities.draft.folded_chain.y_min' = 1e-200" in msg
    assert "minimum of 1e-100" in msg


def test_the_paper_must_exist_and_hold_text(tmp_path):
    assert input_errors({"paper": "paper/singh-hanna-pickup-and-impact.extract.tex"}, ROOT) == []
    (msg,) = input_errors({"paper": "missing.tex"}, tmp_path)
    assert "'paper' = 'missing.tex'" in msg
    assert "no such file" in msg
    (tmp_path / "empty.tex").write_text("  \n")
    (msg,) = input_errors({"paper": "empty.tex"}, tmp_path)
    assert "'paper' = 'empty.tex'" in msg
    assert "empty" in msg
    with pytest.raises(ConfigError, match="no such file"):
        load_config(paper="missing.tex")


# Snakemake runs the one validation (check_config, in workflow/rules/common.smk) before any job:
# one bad config file, one bad file named on the command line and one bad number of cores, each
# refused by snakemake itself; the other refusals of the same validation are asserted in-process
# below, with the arguments common.smk passes (a snakemake run costs seconds of CPU).
@pytest.mark.workflow
@pytest.mark.parametrize(
    "words",
    [
        # YAML's own spelling of NaN, as a user would type it in a config file
        pytest.param(["folded_chain.gravity", "nan", "finite"],
                     marks=pytest.mark.snakemake("-n", "--cores", "1", "--configfile", "tests/data/nan-gravity.yaml"),
                     id="nan"),
        pytest.param(["'paper' = 'tests/data/blank-paper.tex'", "empty"],
                     marks=pytest.mark.snakemake("-n", "--cores", "1", "--config", "paper=tests/data/blank-paper.tex"),
                     id="empty-paper"),
        pytest.param(["--cores 0", "at least 1 core"], marks=pytest.mark.snakemake("-n", "--cores", "0"),
                     id="cores-0"),
    ],
)
def test_snakemake_refuses_bad_config_before_any_job(snakemake_run, words):
    text = snakemake_run.stdout + snakemake_run.stderr
    assert snakemake_run.returncode != 0
    for w in words:
        assert w in text, w
    assert "Job stats" not in text


def _merged(base, overlay):
    """``overlay`` merged into ``base`` key by key, as snakemake merges --configfile and --config
    into the Snakefile's configfile."""
    for key, value in overlay.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _merged(base[key], value)
        else:
            base[key] = value
    return base


@pytest.mark.parametrize(
    ("overlay", "words"),
    [
        pytest.param(yaml.safe_load((ROOT / "tests/data/f-value-above-one.yaml").read_text()),
                     ["folded_chain.f_values[1]", "2.0", "maximum of 1"], id="f_values"),
        pytest.param({"paper": "missing.tex"}, ["'paper' = 'missing.tex'", "no such file"], id="missing-paper"),
    ],
)
def test_the_workflows_validation_refuses_bad_config(schema, overlay, words):
    """What snakemake is given in ``snakemake -n --configfile tests/data/f-value-above-one.yaml``
    and ``--config paper=missing.tex``, checked as common.smk checks it."""
    config = _merged(yaml.safe_load(CONFIG.read_text()), overlay)
    with pytest.raises(ConfigError) as err:
        check_config(config, schema, EXPECTED, root=ROOT)
    for w in words:
        assert w in str(err.value), w


@pytest.mark.parametrize(
    ("edit", "key", "words"),
    [
        (lambda c: c["admissibility"].__setitem__("a_over_h_min", 200.0), "admissibility.a_over_h_min", ["below"]),
        (lambda c: c["folded_chain"].__setitem__("f_values", [0.25, 0.5, 1.0]), "folded_chain.f_values", ["f = 0.0"]),
        (
            lambda c: c["fidelities"]["ci"]["chain"]["benchmark"].__setitem__("n_values", [10, 100]),
            "fidelities.ci.chain.benchmark.n_values",
            ["1000", "benchmark target"],
        ),
        (
            lambda c: c["fidelities"]["draft"]["chain"]["falling"].__setitem__("n_values", [50, 100]),
            "fidelities.draft.chain.falling.n_values",
            ["three values"],
        ),
        (
            lambda c: c["fidelities"]["ci"]["chain"]["falling"].__setitem__("n_values", [50, 100, 300]),
            "fidelities.ci.chain.falling.n_values",
            ["constant ratio"],
        ),
        (
            lambda c: c["fidelities"]["ci"]["chain"]["heap"].__setitem__("dt_values", [1e-4, 2e-4, 4e-4]),
            "fidelities.ci.chain.heap.dt_values",
            ["must fall"],
        ),
        (lambda c: c["fidelities"]["ci"]["bubble"].__setitem__("n_fixed", 700), "fidelities.ci.bubble.n_fixed",
         ["n_values"]),
        (lambda c: c["fidelities"]["ci"]["bubble"].__setitem__("dt_fixed", 3e-4), "fidelities.ci.bubble.dt_fixed",
         ["dt_values"]),
        (lambda c: c["refinement"].__setitem__("order_min", 20.0), "refinement.order_min", ["below", "order_max"]),
        (lambda c: c["lowering_threshold"].__setitem__("speeds", [0.7, 0.9, 0.8]), "lowering_threshold.speeds",
         ["must rise"]),
        (lambda c: c["lowering_threshold"]["length"].__setitem__("fixed", 4.7), "lowering_threshold.length.fixed",
         ["one of its values"]),
        (
            lambda c: c["fidelities"]["ci"]["folded_discrete"]["frames_run"].update(N=50, dt=4e-4),
            "fidelities.ci.folded_discrete.frames_run",
            ["releases run"],
        ),
    ],
)
def test_cross_key_constraints_are_named(cfg, schema, edit, key, words):
    bad = copy.deepcopy(cfg)
    edit(bad)
    assert describe_errors(bad, schema) == []  # the schema alone accepts it
    with pytest.raises(ConfigError) as err:
        check_config(bad, schema, expected=EXPECTED)
    msg = str(err.value)
    assert f"'{key}'" in msg
    for w in words:
        assert w in msg


def test_the_folded_discrete_sweep_is_an_n_series_and_a_dt_series():
    from replicate.infra.config import folded_discrete_sweep

    p = {"n_values": [50, 100, 200], "gaps": [0.02, 0.01], "dt_values": [4e-4, 2e-4, 1e-4], "schemes": ["rattle"],
         "n_fixed": 100, "gap_fixed": 0.01}
    runs = folded_discrete_sweep(p).runs()
    assert len(runs) == 3 * 2 + 2  # every N and gap at the smallest dt, and two more dt at (100, 0.01)
    assert {(r["N"], r["gap"]) for r in runs if r["dt"] == 4e-4} == {(100, 0.01)}
    assert [r["scheme"] for r in runs] == ["rattle"] * 8


def test_the_contact_sweep_is_the_n_series_at_dt_fixed_and_the_dt_series_at_n_fixed(cfg):
    from replicate.infra.config import contact_sweep, fidelity_block

    runs = contact_sweep(fidelity_block({**cfg, "fidelity": "ci"}, "bubble")).runs()
    assert [(r["N"], r["dt"]) for r in runs] == [(900, 1e-3), (900, 5e-4), (450, 2.5e-4), (900, 2.5e-4),
                                                 (1800, 2.5e-4)]
