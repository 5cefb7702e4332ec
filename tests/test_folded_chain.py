"""Appendix B: closed forms, independent checks and the extremes of the folded chain."""

import math

import mpmath as mp
import numpy as np
import pytest
import scipy.integrate

from replicate.continuum import folded_chain as fc
from replicate.continuum.folded_chain import routes

F_VALUES = [0.0, 1e-12, 0.25, 0.5, 0.75, 1 - 1e-12, 1.0]


@pytest.fixture(scope="module")
def solutions():
    return {f: fc.solve(f) for f in F_VALUES}


def test_fall_time_closed_forms():
    # f = 1: free fall of the tip through l; f = 0: sqrt(l/(4g)) B(3/4, 1/2) (Calkin & March)
    assert fc.fall_time_exact(1.0) == pytest.approx(math.sqrt(2.0), rel=1e-15)
    with mp.workdps(30):
        cm = mp.sqrt(mp.mpf(1) / 4) * mp.beta(mp.mpf(3) / 4, mp.mpf(1) / 2)
    assert fc.fall_time_exact(0.0) == pytest.approx(float(cm), rel=1e-15)
    assert fc.fall_time_exact(0.0) / math.sqrt(2.0) == pytest.approx(0.8472130848, rel=1e-9)


@pytest.mark.parametrize("f", F_VALUES)
def test_fall_time_against_quadrature_and_mpmath(f, solutions):
    quad = fc.fall_time_quadrature(f, dps=30)
    beta = fc.fall_time_beta_mp(f, dps=30)
    assert abs(quad - beta) / beta < 1e-15
    assert abs(solutions[f].fall_time - float(beta)) / float(beta) < 1e-14


@pytest.mark.parametrize("f", F_VALUES)
def test_history_matches_the_first_integral_everywhere(f, solutions):
    res = solutions[f]
    assert res.success
    assert res.t.size >= 1000
    assert fc.history_error(res) < 1e-12
    # reaches the last 1e-12 l of the fall without overflow
    assert res.falling_length[-1] == pytest.approx(1e-12, rel=1e-12)
    assert np.all(np.diff(res.t) >= 0)
    assert np.all(np.diff(res.falling_length) <= 0)
    assert np.all(np.isfinite(np.column_stack([res[k] for k in fc.UNITS])))


def _closed_form_mp(f, y, dps=30):
    """t(y) = C B(a, 1/2) I_{1-q}(1/2, a) and u(y) in mpmath: the printed closed form."""
    with mp.workdps(dps):
        fm, y0 = mp.mpf(f), mp.mpf(1) / 2
        a = (3 - fm) / (2 * (2 - fm))
        scale = mp.sqrt(y0 / (2 - fm)) * mp.beta(a, mp.mpf(1) / 2)
        t, u = [], []
        for yi in y:
            q = (mp.mpf(float(yi)) / y0) ** (2 - fm)
            t.append(float(scale * mp.betainc(mp.mpf(1) / 2, a, 0, 1 - q, regularized=True)))
            u.append(float(mp.sqrt((y0 ** (2 - fm) * mp.mpf(float(yi)) ** (fm - 1) - yi) / (2 - fm))))
    return np.array(t), np.array(u)


@pytest.mark.parametrize("f", [0.0, 0.3, 1.0])
def test_quadrature_of_dt_dy_over_u_matches_the_closed_form_in_mpmath(f):
    y = np.concatenate([[0.5, 0.4999999], np.linspace(0.49, 1e-3, 40), np.geomspace(1e-3, 1e-12, 20)])
    t_mp, u_mp = _closed_form_mp(f, y)
    assert np.max(np.abs(fc.elapsed_time_quadrature(f, y) - t_mp)) < 2e-15
    assert np.allclose(fc.speed_first_integral(f, y), u_mp, rtol=1e-14, atol=1e-15)


def test_history_error_sees_a_shifted_time(monkeypatch, solutions):
    assert fc.history_error(solutions[0.5]) < 1e-12
    real = routes._invert_time
    cap = 0.99 * fc.fall_time_exact(0.5)
    monkeypatch.setattr(routes, "_invert_time", lambda f, t, newton=2: real(f, np.minimum(1.1 * t, cap), newton))
    assert fc.history_error(fc.solve(0.5)) == pytest.approx(0.09, rel=1e-6)
    monkeypatch.setattr(routes, "_invert_time", lambda f, t, newton=2: real(f, t * (1 + 1e-9), newton))
    assert fc.history_error(fc.solve(0.5)) > 5e-10


@pytest.mark.parametrize("route", ["first-integral", "ivp:DOP853"])
def test_the_history_is_at_the_requested_times(route):
    res = fc.solve(0.5, route=route, n_output=7, n_end=0)
    T = res.fall_time if route == "first-integral" else res.t[-1]
    grid = np.linspace(0.0, T, 7, endpoint=route != "first-integral")
    assert res.t.size == 7
    assert np.array_equal(res.t, grid)
    t_eval = [0.0, 0.3, 0.31, 1.1]
    res = fc.solve(0.5, route=route, t_eval=t_eval, rtol=1e-10)
    assert np.array_equal(res.t, t_eval)
    assert fc.history_error(res) < (1e-12 if route == "first-integral" else 1e-8)
    res = fc.solve(0.5, length=4.0, gravity=20.0, t_eval=t_eval[:3])  # t_eval is in the units of res.t
    assert np.array_equal(res.t, t_eval[:3])


def test_calkin_march_and_free_fall(solutions):
    assert fc.calkin_march_error(solutions[0.0]) < 1e-13
    assert fc.free_fall_error(solutions[1.0]) < 1e-13
    with pytest.raises(fc.FoldedChainError):
        fc.calkin_march_error(solutions[0.5])


@pytest.mark.parametrize("f", F_VALUES)
def test_energy_balance(f, solutions):
    res = solutions[f]
    assert res.energy_residual_max < 1e-13
    assert res.energy_budget_residual_max < 1e-13
    if f == 0.0:
        assert np.all(res.dissipated_energy == 0.0)
        assert res.kinetic_energy[-1] == pytest.approx(0.25, rel=1e-6)  # all PE released goes to KE
    else:
        assert np.all(np.diff(res.dissipated_energy) <= 1e-18)  # E <= 0 (clausius_duhem_final)


def test_total_dissipation_for_f_positive():
    # for f > 0 the energy at the end, KE ~ y^f, has all gone into the fold
    res = fc.solve(0.5, y_min=1e-12)
    assert -res.dissipated_energy[-1] == pytest.approx(0.25, abs=1e-5)


def test_tensions_and_support_force(solutions):
    res = solutions[0.25]
    u2 = (res.tip_speed / 2) ** 2
    assert np.allclose(res.sigma_plus, 0.75 * u2, rtol=1e-14)
    assert np.allclose(res.sigma_minus, 1.25 * u2, rtol=1e-14)
    assert np.allclose(res.support_force, res.sigma_minus + res.s0, rtol=1e-14)
    ff = solutions[1.0]
    assert np.allclose(ff.support_force, (1 + 3 * ff.tip_drop) / 2, rtol=1e-13)
    assert np.all(ff.sigma_plus == 0.0)


@pytest.mark.parametrize("f", [0.0, 0.5, 0.75])
def test_divergence_at_the_end(f, solutions):
    res = solutions[f]
    y, v = res.falling_length, res.tip_speed
    m = y < 1e-6
    slope = np.polyfit(np.log(y[m]), np.log(v[m]), 1)[0]
    assert slope == pytest.approx((f - 1) / 2, abs=1e-6)


def test_time_to_end_is_accurate_in_the_last_stretch(solutions):
    res = solutions[0.0]
    y = res.falling_length
    # tau ~ (2/3) y^(3/2)/sqrt(w_end) with w_end = y0^2/2 for f = 0
    m = y < 1e-9
    lead = (2.0 / 3.0) * y[m] ** 1.5 / math.sqrt(0.125)
    assert np.allclose(res.time_to_end[m], lead, rtol=1e-8)


@pytest.mark.parametrize("scale", [1e-5, 1e-2, 1.0, 1e3, 1e5])
def test_nondimensional_across_ten_decades(scale):
    for length, gravity in [(scale, 1.0), (1.0, scale), (scale, 1 / scale)]:
        res = fc.solve(0.3, length=length, gravity=gravity, n_output=50, n_end=5)
        T = res.fall_time / math.sqrt(length / gravity)
        assert pytest.approx(fc.fall_time_exact(0.3), rel=1e-14) == T
        assert res.tip_drop[-1] / length == pytest.approx(1.0, abs=1e-11)


@pytest.mark.parametrize("route", ["ivp:DOP853", "ivp:RK45", "regularized:DOP853", "regularized:RK45"])
def test_ode_routes_agree_with_the_closed_form(route):
    for f in (0.0, 0.5, 1.0):
        res = fc.solve(f, route=route, rtol=1e-12, atol=1e-15)
        assert res.fall_time == pytest.approx(fc.fall_time_exact(f), rel=1e-10)
        if route.startswith("regularized"):  # in t, the history degrades near the singular end
            assert res.energy_budget_residual_max < 1e-9


def test_regularized_route_history_error():
    res = fc.solve(0.25, route="regularized:DOP853", rtol=1e-12, atol=1e-15)
    assert fc.history_error(res) < 1e-10


@pytest.mark.parametrize(
    ("f", "why"),
    [(-0.1, "clausius_duhem_final"), (1.5, "compressive"), (float("nan"), "finite"), ("x", "number")],
)
def test_inadmissible_f_is_refused_with_the_reason(f, why):
    with pytest.raises(fc.FoldedChainError, match=why):
        fc.solve(f)


@pytest.mark.parametrize(
    "kw",
    [
        {"length": 0.0},
        {"gravity": -1.0},
        {"mass_per_length": float("inf")},
        {"route": "euler"},
        {"n_output": 1},
        {"y_min": 0.5},
        {"length": True},
        {"n_output": 2.9},
        {"n_output": True},
        {"n_end": -1},
        {"y_min": float("nan")},
        {"route": "ivp:RK45", "rtol": 10.0},
        {"route": "ivp:RK45", "rtol": float("nan")},
        {"t_eval": []},
        {"t_eval": [0.1, float("nan")]},
        {"t_eval": [-0.1]},
        {"t_eval": [2.0]},
        {"t_eval": [[0.1]]},
        {"t_eval": "soon"},
        {"route": "regularized:RK45", "t_eval": [0.1]},
    ],
)
def test_bad_arguments_are_refused_naming_them(kw):
    name = "rtol" if "rtol" in kw else next((k for k in kw if k != "route"), "route")
    with pytest.raises(fc.FoldedChainError, match=name):
        fc.solve(0.5, **kw)


def test_bad_arguments_of_the_references_are_refused():
    with pytest.raises(fc.FoldedChainError, match="dps"):
        fc.fall_time_quadrature(0.5, dps=0)
    with pytest.raises(fc.FoldedChainError, match="dps"):
        fc.fall_time_beta_mp(0.5, dps=-5)
    with pytest.raises(fc.FoldedChainError, match="f must be a number"):
        fc.fall_time_exact(True)
    for y in ([float("nan")], [0.0], [0.6], [[0.1]], "y"):
        with pytest.raises(fc.FoldedChainError, match="falling length"):
            fc.exact_at_falling_length(0.5, y)
        with pytest.raises(fc.FoldedChainError, match="falling length"):
            fc.elapsed_time_quadrature(0.5, y)


def test_failed_solve_is_reported_not_returned(monkeypatch):
    real = scipy.integrate.solve_ivp  # the routes import it where they call it

    def give_up(*args, **kw):
        sol = real(*args, **{**kw, "max_step": 1e-3})
        sol.status, sol.message = -1, "Required step size is less than spacing between numbers."
        return sol

    monkeypatch.setattr(scipy.integrate, "solve_ivp", give_up)
    with pytest.raises(fc.FoldedChainError, match=r"did not reach|failed"):
        fc.solve(0.0, route="ivp:RK45")
    with pytest.raises(fc.FoldedChainError, match="phase 1"):
        fc.solve(0.0, route="regularized:RK45")


def test_result_object_api(solutions):
    res = solutions[0.5]
    for key in ("t", "fall_time", "success", "message", "nfev", "route", "f"):
        assert key in res
    assert res.fall_time == res["fall_time"]
    assert "fall_time" in repr(res)
