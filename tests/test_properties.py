"""Property-based tests of the public functions over their whole domain.

Each function is called with one argument drawn from anything (NaN, infinities, huge and tiny
numbers, bools, strings, None, lists) and the others valid: it returns finite numbers or raises
its module's error with a message that names the argument.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from replicate import admissibility as ad
from replicate import bubble as bb
from replicate import contact_points as cp
from replicate import folded_chain as fc
from replicate import peeling as pe
from replicate import steady_arch as sa
from replicate import touchdown as td
from replicate.chain import ChainError, ChainModel, simulate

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
def test_touchdown_line(value, name):
    _holds(lambda: (lambda line: line.length * line.height * line.window)(td.Line(**{name: value})),
           td.TouchdownError, [name, "reach"])
