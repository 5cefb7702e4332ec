"""The discrete chain engine: exact answers, extremes and bad input."""

import math

import numpy as np
import pytest

from replicate.chain import Chain, ChainError
from replicate.chain import _kernels as K
from replicate.chain import validation as V


def test_discrete_modes_converge_to_bessel_zeros_at_second_order():
    cont = V.continuum_frequencies(3)
    assert cont[0] == pytest.approx(2.404825557695773 / 2, rel=1e-15)
    errs = [abs(V.discrete_modes(N, 1)[0][0] - cont[0]) / cont[0] for N in (20, 40, 80)]
    assert V.order([20, 40, 80], errs) == pytest.approx(-2.0, abs=0.05)


@pytest.mark.parametrize("method", ["rattle", "moreau"])
def test_simulated_mode_frequency(method):
    a = V.simulate_mode(20, 2e-3, method=method)
    b = V.simulate_mode(20, 1e-3, method=method)
    ea = abs(a["omega_sim"] / a["omega_discrete"] - 1)
    eb = abs(b["omega_sim"] / b["omega_discrete"] - 1)
    assert eb < 1e-6
    assert math.log2(ea / eb) == pytest.approx(2.0, abs=0.3)
    assert max(a["length_error"], b["length_error"]) <= 1e-12


def test_falling_chain_free_fall_and_three_times_the_weight():
    r = V.falling_onto_floor(100, 5e-5)
    assert r["force_ratio"] == pytest.approx(3.0, abs=0.02)
    assert r["impulse_error_vs_discrete"] < 1e-10  # exact for the discrete chain
    assert r["top_free_fall_error"] < 1e-4  # O(dt) of the symplectic Euler drift
    assert r["length_error"] <= 1e-12


def test_rattle_energy_is_conserved():
    r = V.swinging_energy(10, 2e-4, 20000)
    assert r["drift"] < 1e-8
    assert r["max_rel_energy_error"] < 1e-6
    assert r["length_error"] <= 1e-12


def test_heap_lift_force():
    r = V.heap_lift(50, 1e-4)
    assert r["impulse_error_vs_discrete"] < 1e-9
    assert r["impulse_rel_error"] < 1.0 / 50
    assert r["length_error"] <= 1e-12


def test_chain_pulled_along_the_floor_stays_straight_without_tension():
    r = V.pulled_along_floor(40, 1e-4)
    # zero up to roundoff accumulated over the run, against a chain weight mu g L = 1
    assert r["max_tension"] < 1e-6
    assert r["max_height"] < 1e-12
    assert r["speed_error"] < 1e-9


def test_obstacle_raises_the_chain_and_is_withdrawn():
    c = Chain(60).add_floor().straight((-0.5, 0.0), 0.0)
    # a disc rising from below the floor to lift the middle, then withdrawn
    c.add_obstacle(
        0.05,
        lambda t: np.column_stack([np.zeros_like(t), -0.05 + 0.5 * np.minimum(t, 0.3)]),
        t_on=0.0,
        t_off=0.4,
    )
    r = c.simulate(1.5, 1e-4, record_every=100)
    during = r.t < 0.4
    assert r.x[during][:, :, 1].max() > 0.05  # lifted
    centre = np.column_stack([np.zeros_like(r.t), -0.05 + 0.5 * np.minimum(r.t, 0.3)])
    dist = np.hypot(r.x[:, :, 0] - centre[:, None, 0], r.x[:, :, 1] - centre[:, None, 1])
    assert dist[during].min() >= 0.05 * (1 - 1e-9)  # never inside the disc
    assert r.x[:, :, 1].min() >= -1e-12  # never below the floor
    assert r.length_error.max() <= 1e-12


def test_restitution():
    c = Chain(1).add_floor(restitution=0.5).straight((0.0, 0.5), 0.0)
    r = c.simulate(1.5, 1e-5, record_every=10)
    vy = r.v[:, 0, 1]
    i = int(np.argmax(vy > 0))  # first record after the bounce
    v_impact = math.sqrt(2 * 0.5)
    assert vy[i] == pytest.approx(0.5 * v_impact, rel=2e-3)
    assert r.impact_loss[-1] == pytest.approx(0.5 * (1 - 0.25) * v_impact**2 * c.mass.sum(), rel=5e-3)


@pytest.mark.parametrize(
    ("make", "words"),
    [
        (lambda: Chain(0), "N \\(n_links\\) must be"),
        (lambda: Chain(True), "n_links"),
        (lambda: Chain(5, gravity="down"), "gravity"),
        (lambda: Chain(5, gravity=float("nan")), "gravity"),
        (lambda: Chain(5).add_floor(height=float("nan")), "floor height"),
        (lambda: Chain(5).add_obstacle(0.3, (0.5, 0.5), t_on=float("nan")), "t_on"),
        (lambda: Chain(5).add_obstacle(0.3, (0.5, 0.5), t_off=float("nan")), "t_on < t_off"),
        (lambda: Chain(5).add_obstacle(0.3, (float("nan"), 0.5)), "center"),
        (lambda: Chain(2).straight((0, 0), 0.0).add_obstacle(0.3, (0.5, 0.1)).simulate(1e-2, 1e-3), "obstacle 0"),
        (lambda: Chain(2).set_state([[0, 0], [0.5, 0], [1.0, 0]], tol=float("nan")), "tol"),
        (lambda: Chain(2).straight((0, 0), 0.0).simulate(1e-2, 1e-3, record_every=11), "record_every"),
        (lambda: Chain(2).straight((0, 0), 0.0).simulate(1e-2, 1e-3, record_every=2.7), "record_every"),
        (
            lambda: Chain(2).straight((0, 0), 0.0).drive(lambda t: np.c_[t, t + 1.0]).simulate(1e-2, 1e-3),
            "teleport",
        ),
        (lambda: Chain(2).straight((0, 0), 0.0).drive(lambda t: t).simulate(1e-2, 1e-3), "shape"),
        (lambda: Chain(2).straight((0, 0), 0.0).drive((0.0, 0.0)), "function"),
        (lambda: Chain(5, length=-1.0), "length"),
        (lambda: Chain(5, mass_per_length=0.0), "mass per length"),
        (lambda: Chain(5, links="elastic"), "links"),
        (lambda: Chain(5).add_floor(restitution=1.5), "restitution"),
        (lambda: Chain(2).set_state([[0, 0], [0.6, 0], [1.0, 0]]), "violates link 0"),
        (lambda: Chain(2).add_floor().straight((0, -0.1), 0.0), "penetrates the floor"),
        (lambda: Chain(2).straight((0, 0), 0.0).simulate(1.0, -1e-3), "dt"),
        (lambda: Chain(2).straight((0, 0), 0.0).simulate(1.0, 0.3), "whole number"),
        (
            lambda: (
                Chain(2, links="string").pin(0).straight((0, 0), 0.0).simulate(1e-2, 1e-3, method="rattle")
            ),
            "RATTLE",
        ),
    ],
)
def test_bad_input_is_refused(make, words):
    with pytest.raises(ChainError, match=words):
        make()


def test_a_failed_step_keeps_the_run_up_to_it(monkeypatch):
    real = K.moreau_run

    def fail_at_7(*args):
        args = list(args)
        args[7] = 7  # n_steps: run seven steps, then report the eighth as failed
        status, _ = real(*args)
        assert status == K.OK
        return K.PROJECTION_FAILED, 7

    monkeypatch.setattr(K, "moreau_run", fail_at_7)
    c = Chain(3).pin(0).straight((0, 0), 0.0)
    r = c.simulate(0.01, 1e-3)
    assert not r.success
    assert "step 7 (t = 0.007)" in r.message
    assert "projection" in r.message
    assert r.t.size == 7  # the records before the failed step
    assert r.x.shape == (7, 4, 2)
    assert np.array_equal(c.x, r.x[-1])  # the chain is left at its last recorded state


def test_a_failed_piece_is_redone_with_substeps(monkeypatch):
    real = K.moreau_run
    calls = []

    def fail_at_coarse_dt(*args):
        calls.append(args[6])
        if args[6] > 0.9e-3:  # dt: fails at 1e-3, passes at 5e-4
            return K.PROJECTION_FAILED, 3
        return real(*args)

    monkeypatch.setattr(K, "moreau_run", fail_at_coarse_dt)
    c = Chain(3).pin(0).straight((0, 0), 0.0)
    r = c.simulate(0.02, 1e-3, max_halvings=2, piece_steps=10)
    assert r.success
    assert r.substepped_pieces == 2
    assert np.allclose(r.t, np.arange(1, 21) * 1e-3)
    r = Chain(3).pin(0).straight((0, 0), 0.0).simulate(0.02, 1e-3, max_halvings=0)
    assert not r.success


def test_cost_is_linear_in_n():
    small = V.cost_per_step(100, True, 2000, repeats=2)
    big = V.cost_per_step(1600, True, 200, repeats=2)
    # 16 times the links: between 8 and 32 times the cost (a linear algorithm, with timing noise)
    assert 8 < big / small < 32
