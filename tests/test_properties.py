"""Property-based tests of the public functions over their whole domain.

Each function is called with one argument drawn from anything (NaN, infinities, huge and tiny
numbers, bools, strings, None, lists) and the others valid: it returns finite numbers or raises
its module's error with a message that names the argument.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from replicate.chain import ChainError, ChainModel, simulate
from replicate.chain_scenes import bubble as bb
from replicate.chain_scenes import contact_points as cp
from replicate.chain_scenes import touchdown as td
from replicate.continuum import admissibility as ad
from replicate.continuum import folded_chain as fc
from replicate.continuum import peeling as pe
from replicate.continuum import steady_arch as sa

ANYTHING = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=-1e3, max_value=1e3),
    st.integers(min_value=-(10**6), max_value=10**6),
    st.booleans(),
    st.none(),
    st.text(max_size=3),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=3),
)
FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _finite(value) -> bool:
    """Every number inside a result (dicts, arrays, scalars) is finite."""
    if isinstance(value, dict):
        return all(_finite(v) for v in value.values())
    if isinstance(value, (str, bool)) or value is None:
        return True
    arr = np.asarray(value)
    if arr.dtype.kind in "fiuc":
        return bool(np.all(np.isfinite(arr)))
    return True


def _holds(call, error, names):
    """``call()`` gives finite numbers, or raises ``error`` naming one of ``names``."""
    try:
        out = call()
    except error as exc:
        message = str(exc)
    else:
        assert _finite(out), out
        return out
    assert any(n in message for n in names), f"{error.__name__} does not name {names}: {message}"
    return None


# ------------------------------------------------------------------------------------------
# appendix B: the folded chain
# ------------------------------------------------------------------------------------------
@FAST
@given(f=ANYTHING)
def test_check_f(f):
    out = _holds(lambda: fc.check_f(f), fc.FoldedChainError, ["f"])
    if out is not None:
        assert 0.0 <= out <= 1.0


@FAST
@given(f=ANYTHING, length=ANYTHING, gravity=ANYTHING)
def test_fall_time_exact(f, length, gravity):
    out = _holds(lambda: fc.fall_time_exact(f, length, gravity), fc.FoldedChainError, ["f", "length", "gravity"])
    if out is not None:
        assert out > 0


@FAST
@given(value=ANYTHING, name=st.sampled_from(["f", "length", "gravity", "mass_per_length", "n_output", "n_end",
                                              "y_min", "t_eval", "rtol", "atol", "route"]))
def test_solve_one_bad_argument(value, name):
    kw = {"f": 0.5, "n_output": 20, "n_end": 5, "route": "ivp:RK45" if name in ("rtol", "atol") else "first-integral"}
    kw[name] = value
    res = _holds(lambda: fc.solve(**kw), fc.FoldedChainError, [name])
    if res is not None:
        assert res.success
        assert _finite({k: res[k] for k in fc.UNITS})


@FAST
@given(y=ANYTHING, f=st.floats(min_value=0.0, max_value=1.0))
def test_exact_state_and_quadrature(y, f):
    for fn in (fc.exact_at_falling_length, fc.elapsed_time_quadrature, fc.speed_first_integral):
        _holds(lambda fn=fn: fn(f, y), fc.FoldedChainError, ["falling length"])


@settings(max_examples=20, deadline=None)
@given(dps=ANYTHING)
def test_mpmath_references_take_only_sensible_digits(dps):
    for fn in (fc.fall_time_beta_mp, fc.fall_time_quadrature):
        out = _holds(lambda fn=fn: float(fn(0.5, dps)) if isinstance(dps, int) and dps < 60 else fn(0.5, "x"),
                     fc.FoldedChainError, ["dps"])
        if out is not None:
            assert out == pytest.approx(fc.fall_time_exact(0.5), rel=1e-14)


# ------------------------------------------------------------------------------------------
# section VI: admissibility and the kink criterion
# ------------------------------------------------------------------------------------------
@FAST
@given(value=ANYTHING, name=st.sampled_from(["kind", "theta", "speed_ratio", "sigma_free", "mu"]))
def test_supplies_one_bad_argument(value, name):
    kw = {"kind": "impact", "theta": 0.7, "speed_ratio": 1.3, "sigma_free": 1.0, "mu": 1.0}
    kw[name] = value
    s = _holds(lambda: ad.supplies(**kw), ad.InadmissibleState, [name])
    if s is not None:
        classes = ad.classify(s)
        assert set(np.unique(classes)) <= set(ad.CLASS_NAMES)


@FAST
@given(
    theta=st.one_of(st.just(0.0), st.floats(ad.THETA_MIN, math.pi, exclude_max=True)),
    r=st.floats(0.0, 1e6),
    sigma=st.floats(1e-6, 1e6),
    mu=st.floats(1e-6, 1e6),
    kind=st.sampled_from(["impact", "pickup"]),
)
def test_supplies_over_the_whole_domain(theta, r, sigma, mu, kind):
    s = ad.supplies(kind, theta, r, sigma, mu)
    assert _finite(s)
    scale = max(1.0, abs(float(s["sigma_minus"])) + abs(float(s["sigma_plus"])))
    # the two routes to E agree (energy_measure_final and compatibility_relation)
    assert float(s["E"]) == pytest.approx(float(s["E_compatibility"]), abs=1e-9 * scale * max(1.0, r) ** 2)
    cls = int(ad.classify(s))
    if kind == "pickup" and cls == ad.ADMISSIBLE:
        pytest.fail(f"an admissible kink at pick-up off the lariat: {s}")


@FAST
@given(tol=ANYTHING)
def test_classify_tolerance(tol):
    s = ad.supplies("impact", 0.5, 2.0)
    _holds(lambda: ad.classify(s, tol), ad.InadmissibleState, ["tol"])


@FAST
@given(value=ANYTHING)
def test_kinematics_and_lowering(value):
    _holds(lambda: ad.impact_kinematics(value, 1.0), ad.InadmissibleState, ["T2"])
    _holds(lambda: ad.pickup_kinematics(1.0, value), ad.InadmissibleState, ["V"])
    _holds(lambda: ad.lowering_critical_speed(value), ad.InadmissibleState, ["a_over_h"])
    _holds(lambda: ad.catenary_arch_criterion(value, 0.3), ad.InadmissibleState, ["froude", "no steady arch"])


@settings(max_examples=25, deadline=None)
@given(height=ANYTHING)
def test_steady_arch_heights(height):
    if isinstance(height, (int, float)) and not isinstance(height, bool) and not 1e-3 <= height <= 3:
        height = "out of the solved range" if math.isfinite(height) and height > 0 else height
    arch = _holds(lambda: sa.solve_arch(height, tol=1e-6), sa.ArchError, ["height"])
    if arch is not None:
        assert arch.tau_minus < 0
        assert arch.catenary_error < 1e-4


@FAST
@given(speed=ANYTHING)
def test_steady_arch_criterion_ratio(speed):
    arch = _ARCH
    ratio = _holds(lambda: sa.criterion_ratio(arch, speed), sa.ArchError, ["flow_speed"])
    if ratio is not None:
        assert ratio >= 1
        assert sa.criterion_margin(arch, speed) > 0


_ARCH = sa.solve_arch(0.3, tol=1e-8)


# ------------------------------------------------------------------------------------------
# appendix C: peeling
# ------------------------------------------------------------------------------------------
@FAST
@given(value=ANYTHING)
def test_peeling_functions(value):
    err = pe.InadmissiblePeel
    _holds(lambda: pe.one_minus_cos(value), err, ["theta"])
    _holds(lambda: pe.rivlin_force(value), err, ["theta", "zero angle"])
    _holds(lambda: pe.inertial_force(1.0, value), err, ["m"])
    _holds(lambda: pe.adhesion_at_given_pull(1.0, value), err, ["beta", "wave speed"])
    _holds(lambda: pe.kendall_force(1.0, value), err, ["stiffness"])
    _holds(lambda: pe.kendall_gap(1.0, value), err, ["stiffness"])
    _holds(lambda: pe.rivlin_angle(value), err, ["force", "pull"])
    _holds(lambda: float(pe.kendall_force_mp(1.0, value, dps=20)), err, ["stiffness"])
    _holds(lambda: float(pe.kendall_force_mp(value, 100.0, dps=20)), err, ["theta"])


# ------------------------------------------------------------------------------------------
# the discrete chain
# ------------------------------------------------------------------------------------------
@FAST
@given(value=ANYTHING, name=st.sampled_from(["n_links", "length", "mass_per_length", "gravity", "links"]))
def test_chain_construction(value, name):
    kw = {"n_links": 4}
    kw[name] = value
    names = {"n_links": ["n_links"], "length": ["length"], "mass_per_length": ["mass per length"],
             "gravity": ["gravity"], "links": ["links"]}[name]
    c = _holds(lambda: ChainModel(**kw), ChainError, names)
    if c is not None:
        assert c.n_links >= 1
        assert c.h > 0
        assert np.all(c.mass > 0)


@FAST
@given(value=ANYTHING, name=st.sampled_from(["height", "restitution"]))
def test_chain_floor(value, name):
    names = ["floor height" if name == "height" else "restitution"]
    _holds(lambda: ChainModel(3).with_floor(**{name: value}), ChainError, names)


@settings(max_examples=30, deadline=None)
@given(value=ANYTHING, name=st.sampled_from(["t_end", "dt", "record_every", "method"]))
def test_chain_simulate(value, name):
    kw = {"t_end": 0.01, "dt": 1e-3, "record_every": 1, "method": "moreau"}
    kw[name] = value
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if name in ("t_end", "dt") and number and math.isfinite(value) and value > 0 and not 1e-4 <= value <= 0.05:
        kw[name] = "too many or too few steps for a unit test"
    names = {"t_end": ["end time", "whole number"], "dt": ["dt", "whole number"], "record_every": ["record_every"],
             "method": ["method"]}[name]
    c = ChainModel(3).with_pin(0)
    r = _holds(lambda: simulate(c, c.straight((0, 0), 0.0), **kw), ChainError, names)
    if r is not None:
        assert r.success
        assert _finite({k: r[k] for k in ("x", "v", "tension", "kinetic_energy")})


@FAST
@given(value=ANYTHING, name=st.sampled_from(["radius", "center", "t_on", "t_off", "contact"]))
def test_chain_disc(value, name):
    kw = {"radius": 0.1, "center": (0.5, 0.5), "t_on": 0.0, "t_off": 1.0, "contact": "links"}
    kw[name] = value
    names = {"radius": ["disc radius", "thinner"], "center": ["center"], "t_on": ["t_on"],
             "t_off": ["t_off", "t_on < t_off"], "contact": ["contact"]}[name]
    c = _holds(lambda: ChainModel(4).with_disc(**kw), ChainError, names)
    if c is not None:
        assert c.discs[-1].contact in ("links", "nodes")


# ------------------------------------------------------------------------------------------
# the contact scenes
# ------------------------------------------------------------------------------------------
@FAST
@given(value=ANYTHING, name=st.sampled_from(["degree", "t", "s0"]), at=st.integers(0, 9))
def test_window_speed(value, name, at):
    kw = {"t": np.linspace(0.0, 0.3, 10), "s0": np.linspace(0.0, 0.2, 10), "degree": 2}
    if name == "degree":
        kw["degree"] = value
    else:
        arr = kw[name].astype(object)
        arr[at] = value
        kw[name] = arr
    names = {"degree": ["degree"], "t": ["t and s0", "times t", "records"],
             "s0": ["t and s0", "s0 finite", "records"]}[name]
    if name == "degree" and isinstance(value, int) and not isinstance(value, bool) and value > 8:
        names.append("records")  # more coefficients than records
    _holds(lambda: cp.window_speed(**kw), cp.ContactError, names)

@FAST
@given(value=ANYTHING, name=st.sampled_from(["back_tension", "blade_radius", "window", "t_end"]))
def test_bubble_scene(value, name):
    _holds(lambda: bb.BubbleScene(**{name: value}).flank_angle, bb.BubbleError, [name, "blade", "t_end", "chain"])


@FAST
@given(value=ANYTHING, name=st.sampled_from(["length", "height", "fairlead", "window", "anchored"]))
@example(value=1.7976931348623157e308, name="length")  # once accepted: its product with the height overflowed
@example(value=1.0e300, name="window")
def test_touchdown_line(value, name):
    _holds(lambda: (lambda line: line.length * line.height * line.window)(td.Line(**{name: value})),
           td.TouchdownError, [name, "reach"])


# ------------------------------------------------------------------------------------------
# extremes probed in tests/test_probes.py, over their whole domain
# ------------------------------------------------------------------------------------------
@FAST
@given(theta=st.floats(1e-3, math.pi), log_lam=st.floats(3.0, 300.0))
def test_kendall_force_mp_against_its_series_in_one_over_lambda(theta, log_lam):
    import mpmath as mp

    lam = 10.0**log_lam
    with mp.workdps(60):
        a = 2 * mp.sin(mp.mpf(theta) / 2) ** 2
        x = 1 / (2 * mp.mpf(lam) * a * a)
        if 4 * x >= mp.mpf(1) / 4:
            return  # the series converges slowly there; test_probes checks the textbook form instead
        # phi = (1/a) sum_n C_n (-x)^n, the Catalan numbers' generating function
        total, term, n = mp.mpf(0), mp.mpf(1), 0
        while n == 0 or abs(term) > mp.mpf(10) ** -65:
            total += term
            term *= -x * 2 * (2 * n + 1) / (n + 2)
            n += 1
        ref = total / a
        assert abs(pe.kendall_force_mp(theta, lam) - ref) <= mp.mpf(10) ** -45 * ref


@FAST
@given(kind=ANYTHING | st.sampled_from(["impact", "pickup", "Impact"]), n=ANYTHING | st.integers(-3, 40))
def test_sign_map(kind, n):
    out = _holds(lambda: dict(zip(("a", "proj", "allowed"), ad.sign_map(kind, n), strict=True)),
                 ad.InadmissibleState, ["kind", "n must"])
    if out is not None:
        a, proj, allowed = out["a"], out["proj"], out["allowed"]
        assert a.shape == (n,)
        assert proj.shape == allowed.shape == (n, n)
        assert np.all(np.abs(proj) <= 2.0)


def test_sign_map_refuses_a_grid_it_cannot_hold():
    with pytest.raises(ad.InadmissibleState, match="n must be at most"):
        ad.sign_map("impact", ad.MAX_ANGLES + 1)
    assert ad.sign_map("impact", 5)[1].shape == (5, 5)


@FAST
@given(height=st.floats(1e-100, 1e100))
def test_catenary_parameter_solves_its_equation(height):
    import mpmath as mp

    a = sa.catenary_parameter(height)
    with mp.workdps(60):  # H = a (cosh(1/(2a)) - 1) = 2 a sinh^2(1/(4a)), without cancellation
        A = mp.mpf(a)
        implied = 2 * A * mp.sinh(1 / (4 * A)) ** 2
        # a is rounded to double: the implied height moves by |d ln H / d ln a| eps
        b = 1 / (2 * A)
        sensitivity = abs(b * mp.coth(b / 2) - 1)  # d ln H / d ln b, H = sinh^2(b/2) / b
        assert abs(implied - height) / height <= 4e-16 * (1 + sensitivity)


@FAST
@given(height=ANYTHING)
def test_catenary_parameter_domain(height):
    a = _holds(lambda: sa.catenary_parameter(height), sa.ArchError, ["height"])
    if a is not None:
        assert a > 0


@settings(max_examples=15, deadline=None)
@given(tol=ANYTHING | st.floats(1e-14, 10.0))
def test_solve_arch_meets_the_tol_it_accepts(tol):
    if isinstance(tol, float) and sa.TOL_RANGE[0] <= tol <= sa.TOL_RANGE[1] and tol < 1e-8:
        tol = 1e-8  # keep the solve fast; the finest tolerances are tested in test_admissibility
    arch = _holds(lambda: sa.solve_arch(0.7, tol=tol), sa.ArchError, ["tol"])
    if arch is not None:
        assert arch.success
        assert arch.catenary_error <= tol


@FAST
@given(value=ANYTHING, name=st.sampled_from(["n_links", "length", "height", "fairlead", "a"]))
def test_catenary_line_one_bad_argument(value, name):
    kw = {"n_links": 6, "length": 6.0, "height": 1.5, "fairlead": 3.0, "a": 1.0}
    kw[name] = value
    x = _holds(lambda: td.catenary_line(**kw), td.TouchdownError, [name, "reach", "overflow"])
    if x is not None:
        assert x.shape == (kw["n_links"] + 1, 2)
        # the nodes' arclength is counted from the floor end: it carries a rounding of eps * length
        scale = max(abs(kw["fairlead"]), kw["length"], kw["a"])
        assert abs(x[-1, 0] - kw["fairlead"]) <= 16 * np.finfo(float).eps * scale


@FAST
@given(value=ANYTHING, name=st.sampled_from(["n_links", "length", "height", "speed", "a"]))
def test_lowering_velocity_one_bad_argument(value, name):
    kw = {"n_links": 6, "length": 6.0, "height": 1.5, "speed": 0.5, "a": 1.0}
    kw[name] = value
    v = _holds(lambda: td.lowering_velocity(**kw), td.TouchdownError, [name, "reach", "overflow"])
    if v is not None:
        # the fairlead moves at -speed, to the rounding eps * length of the arclength from the floor end,
        # relative to the suspended length sqrt(h (h + 2a))
        h, a = kw["height"], kw["a"]
        rel = 16 * np.finfo(float).eps * kw["length"] / (math.sqrt(h) * math.sqrt(h + 2 * a))
        assert abs(v[-1, 1] + kw["speed"]) <= max(rel, 1e-14) * abs(kw["speed"])


_X = np.column_stack([np.linspace(0.0, 1.0, 11), np.r_[np.zeros(5), np.linspace(0.1, 0.6, 6)]])


@FAST
@given(value=ANYTHING, name=st.sampled_from(["x", "contact", "direction", "window", "h"]))
def test_contact_angle_one_bad_argument(value, name):
    kw = {"x": _X, "contact": 4, "direction": 1, "window": 0.3, "h": 0.1}
    kw[name] = value
    angle = _holds(lambda: cp.contact_angle(**kw), cp.ContactError,
                   [f"{name} must", "fewer than two links", "not finite", "more than 1e9"])
    if angle is not None:
        assert -math.pi <= angle <= math.pi


@FAST
@given(value=ANYTHING, name=st.sampled_from(["impulse", "interval", "contact", "window", "h", "weight"]))
def test_floor_reaction_one_bad_argument(value, name):
    kw = {"impulse": np.ones(11), "interval": 0.01, "contact": 4, "direction": 1, "window": 0.3, "h": 0.1,
          "weight": np.ones(11)}
    kw[name] = value
    _holds(lambda: cp.floor_reaction(**kw), cp.ContactError, [f"{name} must", "weight must", "interval",
                                                               "more than 1e9"])


@FAST
@given(value=ANYTHING, name=st.sampled_from(["t", "s0", "span"]))
def test_material_speed_one_bad_argument(value, name):
    kw = {"t": np.linspace(0.0, 1.0, 11), "s0": np.linspace(0.0, 2.0, 11), "span": 2}
    kw[name] = value
    names = {"t": ["t and s0", "records"], "s0": ["t and s0", "records"], "span": ["span", "records"]}[name]
    speed = _holds(lambda: cp.material_speed(**kw), cp.ContactError, names)
    if speed is not None and name == "span":
        assert np.allclose(speed, 2.0)


@FAST
@given(t=st.lists(st.floats(0.0, 1.29), min_size=1, max_size=6))
def test_t_eval_is_taken_exactly_or_refused(t):
    res = _holds(lambda: fc.solve(0.5, t_eval=t), fc.FoldedChainError, ["t_eval"])
    if res is not None:
        assert np.all(np.diff(t) > 0)
        assert np.array_equal(res.t, t)
    else:
        assert not np.all(np.diff(t) > 0) or max(t) >= fc.fall_time_exact(0.5)


@FAST
@given(shape_theta=st.lists(st.integers(1, 3), max_size=2), shape_lam=st.lists(st.integers(1, 3), max_size=2))
def test_peel_laws_broadcast_or_refuse_by_name(shape_theta, shape_lam):
    th, lam = np.full(shape_theta, 1.0), np.full(shape_lam, 10.0)
    for fn, names in ((pe.kendall_force, ["theta", "stiffness"]), (pe.kendall_gap, ["theta", "stiffness"]),
                      (pe.inertial_force, ["theta", "m"])):
        out = _holds(lambda fn=fn: fn(th, lam), pe.InadmissiblePeel, names)
        if out is not None:
            assert np.shape(out) == np.broadcast_shapes(th.shape, lam.shape)
