"""The discrete chain engine: exact answers, extremes and bad input."""

import math

import numpy as np
import pytest

from replicate.chain import ChainError, ChainModel, simulate
from replicate.chain import _data as D
from replicate.chain import _moreau as M
from replicate.chain import validation as V
from replicate.numerics.refinement import order


def test_discrete_modes_converge_to_bessel_zeros_at_second_order():
    cont = V.continuum_frequencies(3)
    assert cont[0] == pytest.approx(2.404825557695773 / 2, rel=1e-15)
    errs = [abs(V.discrete_modes(N, 1)[0][0] - cont[0]) / cont[0] for N in (20, 40, 80)]
    assert order([20, 40, 80], errs) == pytest.approx(-2.0, abs=0.05)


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
    # a disc rising from below the floor to lift the middle, then withdrawn
    c = ChainModel(60).with_floor().with_disc(
        0.05,
        lambda t: np.column_stack([np.zeros_like(t), -0.05 + 0.5 * np.minimum(t, 0.3)]),
        t_on=0.0,
        t_off=0.4,
    )
    r = simulate(c, c.straight((-0.5, 0.0), 0.0), 1.5, 1e-4, record_every=100)
    during = r.t < 0.4
    assert r.x[during][:, :, 1].max() > 0.05  # lifted
    centre = np.column_stack([np.zeros_like(r.t), -0.05 + 0.5 * np.minimum(r.t, 0.3)])
    dist = np.hypot(r.x[:, :, 0] - centre[:, None, 0], r.x[:, :, 1] - centre[:, None, 1])
    assert dist[during].min() >= 0.05 * (1 - 1e-9)  # never inside the disc
    assert r.x[:, :, 1].min() >= -1e-12  # never below the floor
    assert r.length_error.max() <= 1e-12


def _draped(n_links: int, radius: float):
    """A chain of an odd number of links draped over a disc at the origin: the middle link on top
    of it, the two halves hanging straight down, at rest."""
    c = ChainModel(n_links).with_disc(radius, (0.0, 0.0))
    h, half = c.h, n_links // 2
    k = np.arange(half + 1)
    left = np.column_stack([np.full(half + 1, -h / 2), radius - (half - k) * h])
    right = np.column_stack([np.full(half + 1, h / 2), radius - k * h])
    return c, c.state(np.vstack([left, right]))


def test_a_disc_thinner_than_a_link_carries_a_draped_chain_through_that_link():
    # r < L/(2N): no node touches the disc; only the middle link's interior does, and it must carry
    # the whole weight M g, shared equally by the link's two nodes, with the chain at rest
    c, s0 = _draped(21, 0.01)
    r = simulate(c, s0, 1.0, 1e-3, record_every=100)
    assert r.success
    assert np.abs(r.x - s0.x).max() < 1e-12
    rate = r.contact_impulse / (100 * 1e-3)
    weight = c.mass.sum() * c.gravity
    assert rate.sum(axis=1) == pytest.approx(np.full(len(r.t), weight), rel=1e-9)
    assert rate[:, 10] == pytest.approx(rate[:, 11], rel=1e-9)
    assert np.abs(np.delete(rate, [10, 11], axis=1)).max() == 0.0
    with pytest.raises(ChainError, match="thinner than a link"):
        ChainModel(21).with_disc(0.01, (0.0, 0.0), contact="nodes")


def test_a_chain_falling_onto_a_thin_disc_is_held_by_its_links():
    # released flat just above a disc thinner than a link, across its middle link: the chain folds
    # over the disc and never passes it; the disc's impulse is the chain's momentum balance
    n, radius, dt = 21, 0.01, 1e-3
    c = ChainModel(n).with_disc(radius, (0.5, 0.0))
    r = simulate(c, c.straight((0.0, radius + 1e-3), 0.0), 1.0, dt, record_every=1)
    assert r.success
    a, d = r.x[:, :-1], r.x[:, 1:] - r.x[:, :-1]
    s = np.clip(np.einsum("rki,rki->rk", np.array([0.5, 0.0]) - a, d) / np.einsum("rki,rki->rk", d, d), 0, 1)
    gap = np.hypot(*(a + s[..., None] * d - np.array([0.5, 0.0])).transpose(2, 0, 1)) - radius
    assert gap.min() > -1e-3 * radius  # 3.8e-4: a penetration is pushed back out within a step
    assert r.x[-1, :, 1].min() < -0.4  # it folded: both halves hang
    assert np.abs(r.x[-1, n // 2 + 1] - r.x[-1, n // 2]).max() < 0.06  # the middle link still on top
    # the vertical momentum: M g t + P_y = the impulse the disc gave, while it pushes straight up
    # (the fold is symmetric; only the middle link touches)
    py = (r.v[:, :, 1] * c.mass).sum(axis=1)
    pushed = np.cumsum(r.contact_impulse.sum(axis=1))
    early = r.t <= 0.3
    assert pushed[early] == pytest.approx(c.mass.sum() * c.gravity * r.t[early] + py[early], rel=1e-9, abs=1e-12)
    assert pushed[early][-1] > 0.05


def test_rattle_counts_the_energy_of_landings_and_only_that():
    c = ChainModel(40, links="rigid").with_floor()
    rest = simulate(c, c.straight((0.0, 0.0), 0.0), 1.0, 1e-3, method="rattle", record_every=100)
    assert rest.impact_loss[-1] == 0.0  # the floor under a resting chain does no work
    flat = simulate(c, c.straight((0.0, 0.5), 0.0), 1.2, 1e-3, method="rattle", record_every=10)
    assert flat.impact_loss[-1] == pytest.approx(0.5 * c.mass.sum() * c.gravity, rel=1e-9)  # all of M g d
    # landing link by link: the links' jerk takes energy from the landing node's neighbours too;
    # the energy plus what the landings took is conserved at second order in dt
    s0 = c.straight((0.0, 0.3), -0.25)
    e0 = sum(c.energies(s0.x, s0.v))
    worst = []
    for dt in (1e-3, 5e-4):
        r = simulate(c, s0, 1.0, dt, method="rattle", record_every=10)
        worst.append(np.max(np.abs(r.kinetic_energy + r.potential_energy + r.impact_loss - e0)))
    assert worst[0] < 3e-6  # 1.5e-6
    assert worst[1] < worst[0] / 3  # 4.3e-7


def test_rattle_landings_under_a_drive_balance_the_drives_work():
    # one end lifted smoothly and laid back down: the links land again; the drive's work, from the
    # recorded tension of its link (a first-order quadrature), closes the balance as dt shrinks
    def path_(t):
        t = np.asarray(t, float)
        return np.column_stack([np.zeros_like(t), 0.3 * np.sin(np.pi * np.clip(t, 0.0, 2.0) / 2.0) ** 2])

    c = ChainModel(40, links="rigid").with_floor().with_drive(path_, end=0)
    s0 = c.state(np.column_stack([np.arange(41) * c.h, np.zeros(41)]))
    free = np.arange(41) != 0
    gaps = []
    for dt in (5e-4, 2.5e-4):
        r = simulate(c, s0, 2.0, dt, method="rattle", record_every=1)
        m = c.mass[free]
        energy = (m * (0.5 * (r.v[:, free] ** 2).sum(-1) + c.gravity * r.x[:, free, 1])).sum(-1)
        d = r.x[:, 1] - r.x[:, 0]
        power = -(r.tension[:, 0, None] * d / np.linalg.norm(d, axis=1)[:, None]
                  * np.gradient(path_(r.t), r.t, axis=0)).sum(-1)
        work = np.sum(0.5 * (power[1:] + power[:-1])) * dt
        gaps.append(abs(energy[-1] + r.impact_loss[-1] - energy[0] - r.impact_loss[0] - work))
        assert r.impact_loss[-1] > 0.03  # the links landed: 0.036 and 0.037
    assert gaps[1] < 0.003  # 4.2e-3, 1.9e-3 (with the drive's work of the wrong sign: 9.8e-3, 1.2e-2)
    assert gaps[1] < gaps[0]


def test_restitution():
    c = ChainModel(1).with_floor(restitution=0.5)
    r = simulate(c, c.straight((0.0, 0.5), 0.0), 1.5, 1e-5, record_every=10)
    vy = r.v[:, 0, 1]
    i = int(np.argmax(vy > 0))  # first record after the bounce
    v_impact = math.sqrt(2 * 0.5)
    assert vy[i] == pytest.approx(0.5 * v_impact, rel=2e-3)
    assert r.impact_loss[-1] == pytest.approx(0.5 * (1 - 0.25) * v_impact**2 * c.mass.sum(), rel=5e-3)


@pytest.mark.parametrize("e", [0.3, 0.7, 1.0])
def test_a_flat_chain_bounces_with_energy_e_squared_each_time(e):
    """A chain dropped flat lands with every node at once: each bounce keeps e^2 of the kinetic
    energy, so the k-th apex is at e^(2k) times the drop, over several bounces."""
    drop, n = 0.5, 40
    c = ChainModel(n).with_floor(restitution=e)
    t_end = math.sqrt(2 * drop) * (1 + 2 * e + 2 * e**2 + 1.5 * e**3)  # past the third apex
    dt = 2e-5
    r = simulate(c, c.straight((0.0, drop), 0.0), round(t_end / dt) * dt, dt, record_every=5)
    y = r.x[:, :, 1]
    assert np.ptp(y, axis=1).max() < 1e-9  # the chain stays flat: every node bounces alike
    top = y[:, 0]
    apex = [top[i] for i in range(1, top.size - 1) if top[i - 1] < top[i] >= top[i + 1] and top[i] > 1e-5 * drop]
    assert len(apex) >= 3
    for k, a in enumerate(apex[:3], start=1):
        assert a == pytest.approx(drop * e ** (2 * k), rel=2e-3)
    assert r.length_error.max() <= 1e-12


def test_a_load_is_a_back_tension():
    """A chain on a frictionless floor, pulled at one end at constant speed with a constant force
    F held back at the other, carries the tension F along its length."""
    F, U = 0.3, 2.0
    c = ChainModel(50).with_floor().with_drive(lambda t: np.column_stack([-U * t, 0 * t]), end=0)
    c = c.with_load((F, 0.0), end=-1)
    r = simulate(c, c.straight((0.0, 0.0), 0.0, speed=(-U, 0.0)), 0.5, 1e-4, record_every=100)
    assert r.success
    assert np.allclose(r.tension, F, rtol=1e-7)  # 3.7e-8 measured: roundoff of the link solve
    assert np.abs(r.x[:, :, 1]).max() < 1e-12


@pytest.mark.parametrize(
    ("make", "words"),
    [
        (lambda: ChainModel(0), "N \\(n_links\\) must be"),
        (lambda: ChainModel(True), "n_links"),
        (lambda: ChainModel(5, gravity="down"), "gravity"),
        (lambda: ChainModel(5, gravity=float("nan")), "gravity"),
        (lambda: ChainModel(5).with_floor(height=float("nan")), "floor height"),
        (lambda: ChainModel(5).with_disc(0.3, (0.5, 0.5), t_on=float("nan")), "t_on"),
        (lambda: ChainModel(5).with_disc(0.3, (0.5, 0.5), t_off=float("nan")), "t_on < t_off"),
        (lambda: ChainModel(5).with_disc(0.3, (float("nan"), 0.5)), "center"),
        (lambda: ChainModel(5).with_disc(0.1, (0.5, 0.5), contact="nodes"), "thinner than a link"),
        (lambda: ChainModel(4, length=5e-324), "underflows"),
        (lambda: ChainModel(4, length=1e300, mass_per_length=1e300), "node masses"),
        (lambda: ChainModel(5).with_disc(0.1, (0.5, 0.5), contact="edges"), "contact"),
        (lambda: ChainModel(2).with_disc(0.5, (0.5, 0.1)).straight((0, 0), 0.0), "disc 0"),
        (lambda: ChainModel(2).state([[0, 0], [0.5, 0], [1.0, 0]], tol=float("nan")), "tol"),
        (lambda: _run(ChainModel(2), record_every=11), "record_every"),
        (lambda: _run(ChainModel(2), record_every=2.7), "record_every"),
        (lambda: ChainModel(2).with_drive(lambda t: np.c_[t, t + 1.0]).straight((0, 0), 0.0), "teleport"),
        (lambda: ChainModel(2).with_drive(lambda t: t).straight((0, 0), 0.0), "shape"),
        (lambda: ChainModel(2).with_drive((0.0, 0.0)), "function"),
        (lambda: ChainModel(2).with_load((1.0, float("nan"))), "load"),
        (lambda: ChainModel(2).with_load(1.0), "load"),
        (lambda: ChainModel(5, length=-1.0), "length"),
        (lambda: ChainModel(5, mass_per_length=0.0), "mass per length"),
        (lambda: ChainModel(5, links="elastic"), "links"),
        (lambda: ChainModel(5).with_floor(restitution=1.5), "restitution"),
        (lambda: ChainModel(2).state([[0, 0], [0.6, 0], [1.0, 0]]), "violates link 0"),
        (lambda: ChainModel(2).with_floor().straight((0, -0.1), 0.0), "penetrates the floor"),
        (lambda: _run(ChainModel(2), t_end=1.0, dt=-1e-3), "dt"),
        (lambda: _run(ChainModel(2), t_end=1.0, dt=0.3), "whole number"),
        (lambda: _run(ChainModel(2, links="string").with_pin(0), method="rattle"), "RATTLE"),
        (lambda: simulate(ChainModel(2), ChainModel(3).straight((0, 0), 0.0), 1e-2, 1e-3), "nodes"),
        (lambda: simulate(ChainModel(2), np.zeros((3, 2)), 1e-2, 1e-3), "ChainState"),
        # a state made for a model without the floor is checked against the one with it
        (lambda: simulate(ChainModel(2).with_floor(), ChainModel(2).straight((0, -1), 0.0), 1e-2, 1e-3), "floor"),
    ],
)
def test_bad_input_is_refused(make, words):
    with pytest.raises(ChainError, match=words):
        make()


def _run(model, t_end=1e-2, dt=1e-3, **kw):
    return simulate(model, model.straight((0, 0), 0.0), t_end, dt, **kw)


def test_the_model_and_the_state_are_frozen_and_a_run_never_continues_silently():
    c = ChainModel(3).with_pin(0)
    s0 = c.straight((0, 0), 0.0)
    with pytest.raises(AttributeError):
        c.gravity = 2.0
    with pytest.raises(ValueError, match="read-only"):
        s0.x[0, 0] = 1.0
    a = simulate(c, s0, 0.01, 1e-3)
    b = simulate(c, s0, 0.01, 1e-3)  # the same start again: the same run, not a continuation
    assert np.array_equal(a.x, b.x)
    assert a.final_state.t == pytest.approx(0.01)
    # continuing explicitly from final_state is the same as one longer run
    whole = simulate(c, s0, 0.02, 1e-3)
    more = simulate(c, a.final_state, 0.01, 1e-3)
    assert np.allclose(more.t, whole.t[10:], atol=1e-15)
    assert np.allclose(more.x, whole.x[10:], atol=1e-13)


def test_a_failed_step_keeps_the_run_up_to_it(monkeypatch):
    real = M.moreau_run

    def fail_at_7(model, inputs, data, rec, dt, n_steps, record_every):
        # seven steps, then the eighth fails
        status, _, _ = real(model, inputs, data, rec, dt, min(n_steps, 7), record_every)
        assert status == D.OK
        return (D.PROJECTION_FAILED, 7, 0) if n_steps else (D.OK, 0, 0)

    monkeypatch.setattr(M, "moreau_run", fail_at_7)
    c = ChainModel(3).with_pin(0)
    r = simulate(c, c.straight((0, 0), 0.0), 0.01, 1e-3)
    assert not r.success
    assert r.status == -D.PROJECTION_FAILED
    assert "step 7 (t = 0.007)" in r.message
    assert "projection" in r.message
    assert r.t.size == 7  # the records before the failed step
    assert r.x.shape == (7, 4, 2)
    assert np.array_equal(r.final_state.x, r.x[-1])  # the final state is the last record
    assert r.final_state.t == pytest.approx(0.007)


def test_a_failed_piece_is_redone_with_substeps(monkeypatch):
    real = M.moreau_run

    def fail_at_coarse_dt(model, inputs, data, rec, dt, n_steps, record_every):
        if dt > 0.9e-3 and n_steps:  # fails at 1e-3, passes at 5e-4
            return D.PROJECTION_FAILED, 3, 0
        return real(model, inputs, data, rec, dt, n_steps, record_every)

    monkeypatch.setattr(M, "moreau_run", fail_at_coarse_dt)
    c = ChainModel(3).with_pin(0)
    r = simulate(c, c.straight((0, 0), 0.0), 0.02, 1e-3, max_halvings=2, piece_steps=10)
    assert r.success
    assert r.status == 0
    assert r.substepped_pieces == 2
    assert np.allclose(r.t, np.arange(1, 21) * 1e-3)
    r = simulate(c, c.straight((0, 0), 0.0), 0.02, 1e-3, max_halvings=0)
    assert not r.success



def test_rattle_with_the_floor_pulls_a_chain_straight_along_it():
    U = 2.0
    c = ChainModel(50, links="rigid").with_floor().with_drive(lambda t: np.column_stack([-U * t, 0 * t]), end=0)
    r = simulate(c, c.straight((0, 0), 0.0, speed=(-U, 0.0)), 1.0, 1e-3, method="rattle", record_every=10)
    assert r.success
    assert np.abs(r.x[:, :, 1]).max() == 0.0
    assert np.abs(r.v[:, :, 0] + U).max() < 1e-11
    assert np.abs(r.tension).max() < 1e-8
    # the floor holds the weight of every free node: m g per unit time
    assert r.contact_impulse.sum(axis=1) == pytest.approx(np.full(r.t.size, c.mass[1:].sum() * 0.01), rel=1e-9)


def test_rattle_with_contacts_is_second_order_and_agrees_with_moreau():
    # the ci preset's pick-up (50 links); other chains show the same accuracy, with an order that
    # scatters more as the floor's nodes are released between steps
    p = {"n_links": 50, "t_end": 1.0, "dt_values": [2.0**-k for k in range(7, 12)], "ref_factor": 16, "load": 0.5}
    out = V.pickup(p)
    assert out["order_fit"]["rattle"] > 1.6
    assert out["order_fit"]["moreau"] < 1.1
    rows = {(r["method"], r["dt"]): r["tip_error"] for r in out["by_dt"]}
    assert all(rows[("rattle", dt)] < rows[("moreau", dt)] / 5 for dt in p["dt_values"])  # 9x at the coarsest
    assert out["rattle_vs_moreau"] < out["moreau_finest_error"]
    # the energy with contacts: KE + PE - F dy is exact for a constant end force
    assert abs(out["energy_order_fit"]["rattle"] - 2.0) < 0.1  # 2.00
    assert out["energy_order_fit"]["moreau"] < 1.0
    energy = {(r["method"], r["dt"]): r["max_energy_error"] for r in out["energy_by_dt"]}
    assert energy[("rattle", 2.0**-11)] < 2e-6  # 9.0e-7
    assert all(energy[("rattle", dt)] < energy[("moreau", dt)] / 100 for dt in p["dt_values"])
    assert out["energy_nodes_on_floor_at_end"] >= 10  # the contacts change throughout


@pytest.mark.parametrize(
    "model",
    [
        ChainModel(5, links="rigid").with_floor(restitution=0.5),
        ChainModel(5, links="rigid").with_disc(0.5, (0.5, 1.0)),
    ],
)
def test_rattle_refuses_what_it_does_not_model(model):
    with pytest.raises(ChainError, match="RATTLE takes"):
        simulate(model, model.straight((0, 0.0), 0.0), 1e-2, 1e-3, method="rattle")
