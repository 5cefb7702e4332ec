"""The axially moving string: characteristics, kinks on a characteristic, the free pick-up's
transport law and the bending layer, each against an independent route (a finite-difference
solution of the linear PDE with the floor as an obstacle, a banded solve of the beam-string)."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.continuum import moving_string as ms


@pytest.fixture(scope="module")
def chars():
    return ms.derive_characteristics()


@pytest.fixture(scope="module")
def jumps():
    return ms.derive_kink_conditions()


@pytest.fixture(scope="module")
def transport():
    return ms.derive_kink_transport()


# --- (a) ---------------------------------------------------------------------------------------

def test_characteristic_speeds_are_flow_plus_minus_wave_speed(chars):
    U, a = chars["symbols"]["U"], chars["symbols"]["a"]
    assert [sp.simplify(s) for s in chars["speeds"]] == [U - a, U + a]
    lo, hi = ms.characteristic_speeds(-1.0, 0.5)
    assert (lo, hi) == pytest.approx((-1 - math.sqrt(0.5), -1 + math.sqrt(0.5)), rel=1e-15)


def test_riemann_invariants_and_dalembert_solve_the_equation(chars):
    assert chars["fast_residual"] == 0
    assert chars["slow_residual"] == 0
    assert chars["dalembert_residual"] == 0
    # a wrong invariant is not transported: y_t + (U + a) y_x on the fast characteristic
    s = chars["symbols"]
    y, x, t, U, a = s["y"], s["x"], s["t"], s["U"], s["a"]
    wrong = sp.diff(y, t) + (U + a) * sp.diff(y, x)
    assert sp.simplify(sp.diff(wrong, t) + (U + a) * sp.diff(wrong, x) - (chars["pde"] - s["g"])) != 0


# --- (b) ---------------------------------------------------------------------------------------

def test_jump_conditions_agree_with_the_paper(jumps):
    assert jumps["modified_residual"] == sp.zeros(2, 1)
    assert jumps["basis_residual"] == sp.zeros(2, 1)
    assert jumps["energy_residual"] == 0
    s = jumps["symbols"]
    assert sp.simplify(jumps["reaction_normal"] + (s["sigma_minus"] - s["mu"] * s["v"] ** 2) * sp.sin(s["theta"])) == 0


def test_a_kink_without_reaction_rides_a_characteristic(jumps):
    s = jumps["symbols"]
    speeds = sorted((sol[s["v"]] for sol in jumps["free_solutions"]), key=sp.default_sort_key)
    assert all(sol[s["sigma_plus"]] == s["sigma_minus"] for sol in jumps["free_solutions"])
    a = sp.sqrt(s["sigma_minus"] / s["mu"])
    assert {sp.simplify(v - a) == 0 or sp.simplify(v + a) == 0 for v in speeds} == {True}
    assert len(speeds) == 2
    assert jumps["free_energy"] == [0, 0]


def test_numeric_reaction_matches_the_symbolic_one(jumps):
    s = jumps["symbols"]
    f = sp.lambdify((s["sigma_minus"], s["v"], s["theta"], s["mu"]), jumps["reaction_normal"])
    for args in [(0.5, 0.3, 0.6, 1.0), (0.2, 1.1, 2.0, 0.7)]:
        assert ms.floor_reaction(*args) == pytest.approx(f(*args), rel=1e-14)
    assert ms.floor_reaction(0.5, math.sqrt(0.5), 0.6) == pytest.approx(0.0, abs=1e-15)


# --- (c) ---------------------------------------------------------------------------------------

def test_transport_of_the_kink_angle(transport):
    assert transport["rate_residual"] == 0
    assert transport["xss_free"]
    s = transport["symbols"]
    v, J = s["v"], s["J"]
    lin = -(s["g"] + (sp.diff(v, s["t"]) + s["A"]) * J) / (2 * v)
    assert sp.simplify(transport["linear_slope_rate"] - lin) == 0
    # the airborne tension gradient at the kink: zero tangential acceleration at rest (A = v' = 0)
    got = transport["sigma_s_minus"].subs({s["A"]: 0, sp.diff(v, s["t"]): 0})
    assert sp.simplify(got + s["mu"] * s["g"] * sp.sin(s["theta"])) == 0


def test_numeric_rate_matches_the_symbolic_one(transport):
    s = transport["symbols"]
    th, v, vd, A = sp.symbols("th v vd A_")
    expr = transport["theta_rate"].subs(sp.diff(s["v"], s["t"]), vd).subs({s["theta"]: th, s["v"]: v, s["A"]: A})
    f = sp.lambdify((th, v, vd, A, s["g"]), expr)
    for theta, sdot, vdot, acc, g in [(0.6, 0.4, -1.0, 0.2, 1.0), (2.0, 1.3, 0.5, -0.3, 9.8)]:
        assert ms.kink_angle_rate(theta, sdot, vdot + acc, g) == pytest.approx(f(theta, sdot, vdot, acc, g), rel=1e-13)
    assert ms.kink_angle_rate(0.6, 0.4, ms.holding_acceleration(0.6)) == pytest.approx(0.0, abs=1e-15)


def _obstacle_string(y0, v0, ds, t_end, speed, g, left, cfl=0.5):
    """Leapfrog for y_tt = a(t)^2 y_ss - g in the material frame, the floor y >= 0 as an obstacle
    (a node pushed below it is put back on it at rest); ``left`` gives y at the left end."""
    dt = cfl * ds / max(speed(0.0), speed(t_end))
    n = math.ceil(t_end / dt)
    dt = t_end / n

    def lap(y):
        return np.r_[0.0, y[2:] - 2 * y[1:-1] + y[:-2], 0.0] / ds**2

    prev, y = y0.copy(), np.maximum(y0 + dt * v0 + 0.5 * dt**2 * (speed(0.0) ** 2 * lap(y0) - g), 0.0)
    y[0] = left(dt)
    for k in range(1, n):
        new = np.maximum(2 * y - prev + dt**2 * (speed(k * dt) ** 2 * lap(y) - g), 0.0)
        new[0], new[-1] = left((k + 1) * dt), 0.0
        prev, y = y, new
    return y


def _contact_and_slope(s, y, near=0.005, far=0.05):
    """The first floor node after the span, and the span's slope extrapolated to it (quadratic fit
    over [near, far] behind it, which averages out the leapfrog's grid-scale ripple)."""
    c = int(np.nonzero(y > 1e-12)[0][-1]) + 1
    sel = (s > s[c] - far) & (s < s[c] - near)
    return s[c], -np.polyfit(s[sel] - s[c], y[sel], 2)[1]


@pytest.mark.parametrize("beta", [0.0, 0.8])
def test_gravity_turns_a_kink_on_a_characteristic_down(beta):
    """A ramp of slope J0 meeting the floor, moving into it on the characteristic (y_t = a J0):
    the contact keeps to s0 = int a dt and the slope follows linear_kink_slope, not J0."""
    j0, a0, g, ds, t_end = 0.5, 1.0, 1.0, 5e-4, 0.4

    def speed(t):
        return a0 * (1 - beta * t)

    s = np.arange(-1.0, 1.0 + ds / 2, ds)
    y = _obstacle_string(np.maximum(-j0 * s, 0.0), np.where(s < 0, a0 * j0, 0.0), ds, t_end, speed, g,
                         left=lambda t: j0 * (1 + a0 * t) - g * t * t / 2)
    s0, slope = _contact_and_slope(s, y)
    tt = np.linspace(0.0, t_end, 4001)
    predicted = ms.linear_kink_slope(tt, speed(tt), j0, g)[-1]
    assert s0 == pytest.approx(a0 * (t_end - beta * t_end**2 / 2), abs=3 * ds)
    assert slope == pytest.approx(predicted, abs=0.008)
    assert abs(predicted - j0) > 0.15  # the kink is not kept
    if beta:
        assert abs(slope - (j0 - g * t_end / (2 * a0))) > 0.03  # the tension's fall matters


def test_constant_speed_slope_and_lifetime():
    t = np.linspace(0.0, 0.5, 11)
    assert ms.linear_kink_slope(t, np.full_like(t, 0.7), 0.6, 1.0) == pytest.approx(0.6 - t / 1.4, rel=1e-12)
    assert ms.kink_lifetime(0.6, 0.7, 1.0) == pytest.approx(0.84)


def test_a_released_kink_splits_onto_both_characteristics():
    """A kink passing through the material faster than a (as at the blade), released at t = 0
    with no gravity: the middle state between the two characteristics has the predicted slope."""
    jb, v, a, ds, t_end = 0.5, 1.3, 1.0, 5e-4, 0.3
    s = np.arange(-1.0, 1.0 + ds / 2, ds)
    y = _obstacle_string(np.maximum(-jb * s, 0.0), np.where(s < 0, v * jb, 0.0), ds, t_end, lambda t: a, 0.0,
                         left=lambda t: jb * (1 + v * t))
    front, back = ms.withdrawal_split(jb, v, a)
    i, k = np.searchsorted(s, [-0.1, 0.1])
    assert (y[i] - y[k]) / (s[k] - s[i]) == pytest.approx(front, rel=2e-3)
    assert front + back == pytest.approx(jb)
    assert front > jb
    i, k = np.searchsorted(s, [-0.7, -0.5])
    assert (y[i] - y[k]) / (s[k] - s[i]) == pytest.approx(jb, rel=1e-6)  # beyond the back kink


def test_pickup_tension_against_the_links_of_an_accelerating_segment():
    n, h, mu, sigma0, acc = 400, 0.005, 1.3, 0.5, 0.23
    masses = np.full(n, mu * h)
    # tension in the first link: the load, less what accelerates every node beyond it
    tension = sigma0 - (masses[1:].sum() + masses[0] / 2) * acc
    assert ms.pickup_tension(sigma0, (n - 0.5) * h, acc, mu) == pytest.approx(tension, rel=1e-12)


def test_compare_pickup_on_a_synthetic_run():
    """A contact moving at the wave speed of the floor side's tension: predicted = measured."""
    t = np.linspace(0.0, 1.0, 201)
    length, sigma0, acc, v0 = 4.0, 0.5, 0.2, -1.0
    vf = v0 + acc * t
    end_x = 3.0 + v0 * t + acc * t**2 / 2
    s0 = np.empty_like(t)
    s0[0] = 2.0
    dt = t[1] - t[0]
    for i in range(1, t.size):  # ds0/dt = sqrt(sigma0 - (length - s0) acc), integrated finely
        x = s0[i - 1]
        for _ in range(50):
            x += dt / 50 * math.sqrt(sigma0 - (length - x) * acc)
        s0[i] = x
    x0 = end_x - (length - s0)
    theta = np.full_like(t, 0.6)
    r = ms.compare_pickup(t, s0, x0, theta, np.zeros_like(t), end_x, length, sigma0)
    ok = np.isfinite(r["sdot_predicted"]) & np.isfinite(r["sdot_measured"])
    assert ok.sum() > 150
    assert r["sdot_predicted"][ok] == pytest.approx(r["sdot_measured"][ok], rel=2e-4)
    assert r["lab_speed_predicted"][ok] == pytest.approx(r["lab_speed_measured"][ok], abs=2e-4)
    assert r["floor_velocity"][ok] == pytest.approx(vf[ok], abs=1e-9)


# --- (d) ---------------------------------------------------------------------------------------

def _beam_string(n, h, bending, sigma, force):
    """B y'''' - sigma y'' = F delta(0) on n + 1 nodes spaced h, hinged far away: the links of a
    chain with joint stiffness k = B/h (moment k dphi at each node), a banded solve."""
    import scipy.sparse as sps
    from scipy.sparse.linalg import spsolve

    m = n - 1  # interior nodes; y = 0 at both ends, y'' = 0 there by the mirror node
    d2 = sps.diags([1.0, -2.0, 1.0], [-1, 0, 1], shape=(m, m)).tolil() / h**2
    d4 = (d2 @ d2).tolil()
    d4[0, 0] += 1 / h**4
    d4[-1, -1] += 1 / h**4  # y_-1 = -y_1: zero moment at the hinge
    rhs = np.zeros(m)
    rhs[m // 2] = force / h
    y = spsolve((bending * d4 - sigma * d2).tocsc(), rhs)
    return np.r_[0.0, y, 0.0]


def test_point_turn_profile_against_a_beam_string_solve():
    bending, sigma, force, h, n = 1e-4, 0.5, 0.2, 2e-4, 10000
    ell = ms.boundary_layer_length(bending, sigma)
    y = _beam_string(n, h, bending, sigma, force)
    s_mid = (np.arange(n) + 0.5) * h - n * h / 2
    phi = np.diff(y) / h
    near = np.abs(s_mid) < 8 * ell
    exact = ms.point_turn_angle(s_mid[near], -force / sigma, ell)
    assert phi[near] == pytest.approx(exact, abs=2e-3 * force / sigma)
    # a wrong length (sqrt(2 B/sigma)) is told apart
    wrong = ms.point_turn_angle(s_mid[near], -force / sigma, math.sqrt(2) * ell)
    assert np.max(np.abs(phi[near] - wrong)) > 0.05 * force / sigma


def test_discrete_layer_of_a_jointed_chain():
    """Links h = ell/2 joined by springs k: the joint angles fall by exp(-h/ell_h) per link."""
    sigma, force, k = 0.5, 0.2, 2e-3
    h = k / (4 * sigma)  # so that h = ell/2 with B = k h
    bending = ms.joint_bending_stiffness(k, h)
    assert bending == pytest.approx(k * h)
    y = _beam_string(2000, h, bending, sigma, force)
    bend = -np.diff(np.diff(y) / h)[1001:1010]  # joint angles right of the force
    ratios = bend[1:] / bend[:-1]
    ell_h = ms.discrete_layer_length(bending, sigma, h)
    assert ratios == pytest.approx(math.exp(-h / ell_h), rel=1e-8)
    assert abs(ell_h / ms.boundary_layer_length(bending, sigma) - 1) > 0.01  # h/ell = 1/2 is not continuum
    assert ms.discrete_layer_length(bending, sigma, h / 1000) == pytest.approx(
        ms.boundary_layer_length(bending, sigma), rel=1e-6)


def test_layer_needs_an_effective_tension():
    assert ms.boundary_layer_length(1e-3, 0.5, sdot=0.5) == pytest.approx(math.sqrt(1e-3 / 0.25))
    with pytest.raises(ms.MovingStringError, match="sigma - mu sdot"):
        ms.boundary_layer_length(1e-3, 0.5, sdot=math.sqrt(0.5))  # a kink on a characteristic
    assert ms.half_turn_length(2.0) == pytest.approx(2 * math.log(2))
    assert ms.lock_turn_length(0.6, 0.01, 0.2) == pytest.approx(0.03)
    assert ms.lock_turn_length(0.61, 0.01, 0.2) == pytest.approx(0.04)


# --- domains ------------------------------------------------------------------------------------

@settings(max_examples=60, deadline=None)
@given(st.floats(0, 1e6), st.floats(1e-6, 1e6))
def test_wave_speed_domain(sigma, mu):
    a = ms.wave_speed(sigma, mu)
    assert a >= 0
    assert a * a * mu == pytest.approx(sigma, rel=1e-12, abs=1e-300)


@settings(max_examples=60, deadline=None)
@given(st.floats(1e-3, math.pi - 1e-3), st.floats(1e-3, 10), st.floats(0, 10), st.floats(1e-3, 10))
def test_gravity_alone_always_flattens_the_kink(theta, sdot, acc, g):
    rate = ms.kink_angle_rate(theta, sdot, acc, g)
    assert rate <= 0 if theta <= math.pi / 2 else True
    held = ms.kink_angle_rate(theta, sdot, ms.holding_acceleration(theta, g), g)
    assert held == pytest.approx(0.0, abs=1e-9 * g / sdot)


@pytest.mark.parametrize(("call", "match"), [
    (lambda: ms.wave_speed(-0.1), "sigma must be >= 0"),
    (lambda: ms.wave_speed(0.5, 0.0), "mu"),
    (lambda: ms.kink_angle_rate(0.0, 0.5, 0.0), "theta"),
    (lambda: ms.kink_angle_rate(0.5, -0.5, 0.0), "sdot"),
    (lambda: ms.pickup_tension(0.5, -1.0, 0.1), "floor_length"),
    (lambda: ms.linear_kink_slope([0.0, 0.1], [0.5, -0.1], 0.5), "wave speed"),
    (lambda: ms.withdrawal_split(0.5, 1.0, 0.0), "a"),
    (lambda: ms.wave_speed(float("nan")), "finite"),
    (lambda: ms.compare_pickup([0, 1], [0], [0], [0], [0], [0], 1.0, 0.5), "one shape"),
])
def test_inadmissible_arguments_raise(call, match):
    with pytest.raises(ms.MovingStringError, match=match):
        call()


def test_a_stiff_string_spreads_a_travelling_kink_like_airy():
    """The exact Fourier solution of mu u_tt = sigma u_ss - B u_ssss for the slope u, right-going
    from a (slightly smoothed) step: near the front it is the Airy integral of width lambda."""
    jump, a, bending, t, length, n = 0.5, 1.0, 1e-6, 1.0, 4.0, 8192
    ds = length / n
    s = np.arange(n) * ds - length / 2
    u0 = -jump * 0.25 * (1 - np.tanh(s / (2 * ds))) * (1 + np.tanh((s + 1.5) / (2 * ds)))
    k = 2 * np.pi * np.fft.fftfreq(n, ds)
    omega = np.sign(k) * np.sqrt(a * a * k * k + bending * k**4)
    u = np.real(np.fft.ifft(np.fft.fft(u0) * np.exp(-1j * omega * t)))
    xi = ((s - a * t + length / 2) % length) - length / 2
    lam = ms.dispersive_width(bending, a, t)
    assert lam > 10 * math.sqrt(bending / a**2)
    near = np.abs(xi) < 6 * lam
    assert u[near] == pytest.approx(ms.dispersive_kink_slope(xi[near], t, jump, bending, a), abs=0.02 * jump)
    wider = ms.dispersive_kink_slope(xi[near], 2 * t, jump, bending, a)  # a width off by 2^(1/3)
    assert np.max(np.abs(u[near] - wider)) > 0.1 * jump


def _synthetic_run(tmp_path, n_links, dt, lag=1.0):
    """Files of a bubble run whose pick-up moves at ``lag`` times the floor side's wave speed."""
    from replicate.infra.provenance import write_csv, write_json

    scene = {"length": 4.0, "back_tension": 0.5, "free_window": [0.3, 0.8], "blade_window": [0.0, 0.2],
             "t_withdraw": 0.2, "withdraw_time": 0.05}
    t = np.round(np.arange(0.0, 1.0 + 1e-9, 0.01), 10)
    acc, v0 = 0.2, -1.0
    end_x = 3.0 + v0 * t + acc * t**2 / 2
    s0 = np.empty_like(t)
    s0[0] = 2.0
    for i in range(1, t.size):
        x = s0[i - 1]
        for _ in range(50):
            x += 0.01 / 50 * lag * math.sqrt(0.5 - (4.0 - x) * acc)
        s0[i] = x
    series = {"t": t, "pickup_s": s0, "pickup_x": end_x - (4.0 - s0), "pickup_jump_deg": np.full_like(t, 30.0),
              "pickup_sigma": 0.5 - (4.0 - s0) * acc}
    name = f"N{n_links}_dt{dt:g}"
    write_csv(tmp_path / f"{name}_series.csv", series, dict.fromkeys(series, ""), {})
    frames = {"t": np.repeat(t, 2), "node": np.tile([0, 10], t.size),
              "x": np.ravel(np.column_stack([end_x - 4, end_x])), "y": np.zeros(2 * t.size)}
    write_csv(tmp_path / f"{name}_frames.csv", frames, dict.fromkeys(frames, ""), {})
    run = {"N": n_links, "dt": dt, "flank_angle_deg": 36.87,
           "phases": {"blade": {"pickup_jump_deg": 32.0, "pickup_speed": 1.06}, "free": {"pickup_bend": 0.01}}}
    write_json(tmp_path / f"{name}.json", run, {"config": {"scene": scene}})
    return [tmp_path / f"{name}{suffix}" for suffix in (".json", "_series.csv", "_frames.csv")]


def test_task_compares_runs_with_the_prediction(tmp_path):
    from replicate.tasks import moving_string as task

    files = [_synthetic_run(tmp_path, n, 1e-3, lag=1 - 0.8 / n) for n in (100, 200, 400)]
    params = {"dt_fixed": 1e-3, "n_fixed": 200, "n_values": [100, 200, 400], "dt_values": [1e-3],
              "thresholds": {"carried_kink_rel_tolerance": 0.15, "keeps_fraction": 0.5, "law_fraction": 0.25},
              "refinement": {"order_min": 0.3, "order_max": 10.0, "error_fraction": 0.5}}
    out = task.summarize(*(list(f) for f in zip(*files, strict=True)), params, tmp_path / "c.json")
    ratios = out["sdot_over_predicted"]["by_n"]
    assert [ratios[n] for n in ("100", "200", "400")] == pytest.approx([0.992, 0.996, 0.998], abs=5e-4)
    assert out["speed_deficit_local_orders"] == pytest.approx([1.0, 1.0], abs=0.05)
    assert out["speed_on_characteristic_finest"] is True
    assert out["sigma_over_predicted"]["finest"] == pytest.approx(1.0, abs=1e-6)
    assert out["derivations"]["kink_angle_rate_holds"] is True
    with pytest.raises(ValueError, match="not a file of the run"):
        task.summarize([files[0][0]], [files[1][1]], [files[0][2]], params, tmp_path / "d.json")


def test_angle_behind_turn_reads_a_kink_polyline():
    """A chain of 400 links of 0.005, airborne at 0.7 rad up to s0 = 1.0 and on the floor after,
    framed every fourth node: the band behind the contact reads 0.7 exactly."""
    from replicate.tasks.moving_string import angle_behind_turn

    n, h, s0, theta = 400, 0.005, 1.0, 0.7
    s = np.arange(n + 1) * h
    x = np.where(s < s0, (s - s0) * math.cos(theta), s - s0)
    y = np.where(s < s0, (s0 - s) * math.sin(theta), 0.0)
    nodes = np.arange(0, n + 1, 4)
    frames = {"t": np.zeros(nodes.size), "node": nodes / 4, "x": x[nodes], "y": y[nodes]}
    got = angle_behind_turn(frames, np.array([0.0]), np.array([s0]), n, n * h, 0.015, 0.035)
    assert got[0] == pytest.approx(theta, rel=1e-12)
    got = angle_behind_turn(frames, np.array([0.0]), np.array([s0 + 0.2]), n, n * h, 0.015, 0.035)
    assert got[0] == pytest.approx(0.0, abs=1e-12)  # on the floor
