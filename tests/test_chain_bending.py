"""The chain's joints (bending stiffness B and a lock angle), each against an independent exact
result: Euler-Bernoulli's cantilever, the beam-string's boundary layer (discrete and continuum),
RATTLE's energy with the joints' energy counted, the explicit step's limit from the linearised
chain's spectrum, the lock, and the domain of the new fields."""

import math
from dataclasses import replace

import numpy as np
import pytest
import scipy.linalg as sl
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.chain import ChainError, ChainModel, joints, simulate
from replicate.chain._forces import joint_energy, turning_angles
from replicate.continuum import moving_string as ms


def _chain_of_angles(h: float, theta: np.ndarray, start=(0.0, 0.0)) -> np.ndarray:
    """Node positions of links of length h at angles theta (one a link)."""
    d = h * np.column_stack([np.cos(theta), np.sin(theta)])
    return np.vstack([[0.0, 0.0], np.cumsum(d, axis=0)]) + np.asarray(start, float)


def _steps(t_end: float, dt: float, every: int) -> float:
    return (int(t_end / dt) // every * every) * dt


# --- the cantilever: q L^4/(8 B) -----------------------------------------------------------------

def _cantilever_tip(n_links: int, method: str, bending: float = 1.0, g: float = 0.01) -> tuple[float, float]:
    """The tip's mean deflection of a chain clamped at node 0-1 (the root at link 0's middle, so
    a beam of L - h/2), started from Euler-Bernoulli's static shape and averaged over two periods
    of its first mode (omega_1 = 3.516 sqrt(B/(mu L^4))); and that beam length."""
    m = ChainModel(n_links, links="rigid", gravity=g).with_bending(bending).with_clamp(0)
    beam = m.length - m.h / 2
    q = m.mass_per_length * g
    s = np.arange(n_links) * m.h  # link k's middle from the root
    theta = -q / (6 * bending) * (s**3 - 3 * beam * s**2 + 3 * beam**2 * s)
    dt = joints.time_step_limit(bending, 1.0, m.h, locked=False) / 2
    period = 2 * math.pi / (3.516 * math.sqrt(bending / (m.mass_per_length * beam**4)))
    r = simulate(m, m.state(_chain_of_angles(m.h, theta)), _steps(2 * period, dt, 10), dt, method=method,
                 record_every=10)
    assert r.success, r.message
    return -float(r.x[:, -1, 1].mean()), beam


@pytest.mark.parametrize("method", ["rattle", "moreau"])
def test_cantilever_tip_deflection_converges_to_euler_bernoulli(method):
    """q L^4/(8 B) (Euler-Bernoulli, q = mu g), L the beam from the root at link 0's middle: the
    error is the discretization's, O(h^2) (0.55 h^2 measured), and against the chain's whole
    length L it is O(h) (-2 h), both vanishing as N grows."""
    g, bending = 0.01, 1.0
    rel, rel_whole = [], []
    for n in (8, 16, 32):
        tip, beam = _cantilever_tip(n, method, bending, g)
        rel.append(tip / (g * beam**4 / (8 * bending)) - 1)
        rel_whole.append(tip / (g / (8 * bending)) - 1)
    h = 1 / np.array([8, 16, 32])
    assert np.all(np.abs(rel) < 0.7 * h**2), rel
    assert np.log2(rel[1] / rel[2]) == pytest.approx(2.0, abs=0.1)
    assert np.log2(rel_whole[1] / rel_whole[2]) == pytest.approx(1.0, abs=0.1)


# --- the boundary layer under a point force -------------------------------------------------------

def _layer(n_links: int, method: str, sigma: float = 1.0, ell: float = 0.05, force: float = 0.02):
    """A free chain under tension sigma (end loads) with a small transverse force at its middle
    (and half of it back at each end): the measured decay length of its joint angles next to the
    force (time-averaged over four units from the continuum layer's shape), and h."""
    mid = n_links // 2
    bending = sigma * ell**2
    m = ChainModel(n_links, links="rigid", gravity=0.0).with_bending(bending)
    m = replace(m, loads=((0, (-sigma, -force / 2)), (n_links, (sigma, -force / 2)), (mid, (0.0, force))))
    s = (np.arange(n_links) + 0.5) * m.h - 0.5
    x = _chain_of_angles(m.h, -ms.point_turn_angle(s, force / sigma, ell), (-0.5, 0.0))
    dt = joints.time_step_limit(bending, 1.0, m.h, locked=False) / 2
    r = simulate(m, m.state(x), _steps(4.0, dt, 10), dt, method=method, record_every=10)
    assert r.success, r.message
    phi = np.abs(turning_angles(r.x).mean(axis=0)[mid - 1: mid + 5])  # the joint at the force, 5 beyond
    return -1.0 / np.polyfit(np.arange(phi.size) * m.h, np.log(phi), 1)[0], m.h


@pytest.mark.parametrize(("n_links", "method"), [(40, "rattle"), (40, "moreau"), (80, "rattle")])
def test_point_force_turns_the_chain_over_the_discrete_layer_length(n_links, method):
    """The joint angles fall by exp(-h/ell_h) a link, ell_h = ``discrete_layer_length`` (within
    3e-4, measured), which the chain resolves from the continuum's ell = sqrt(B/sigma) (1 % apart
    at h/ell = 0.5, 0.25 % at 0.25: (h/ell)^2/24)."""
    sigma, ell = 1.0, 0.05
    measured, h = _layer(n_links, method, sigma, ell)
    discrete = ms.discrete_layer_length(sigma * ell**2, sigma, h)
    continuum = ms.boundary_layer_length(sigma * ell**2, sigma)
    assert measured == pytest.approx(discrete, rel=1e-3)
    assert abs(discrete / continuum - 1) > 2e-3  # the test tells the two apart
    assert measured / continuum - 1 == pytest.approx((h / ell) ** 2 / 24, rel=0.1)


# --- energy ----------------------------------------------------------------------------------------

def _energy_error(dt: float, n_links: int = 20, bending: float = 0.01) -> float:
    m = ChainModel(n_links, links="rigid").with_bending(bending)
    x = _chain_of_angles(m.h, 1.5 * np.sin(np.linspace(0, np.pi, n_links)))
    c = x.mean(axis=0)  # a rigid motion: consistent with the links
    v = np.array([0.3, 0.2]) + 1.5 * np.column_stack([-(x[:, 1] - c[1]), x[:, 0] - c[0]])
    r = simulate(m, m.state(x, v), round(1.0 / dt) * dt, dt, method="rattle")
    e0 = sum(m.energies(x, v)) + joint_energy(x, bending / m.h, math.pi, 0.0)
    total = r.kinetic_energy + r.potential_energy + r.joint_energy
    return float(np.abs(total - e0).max() / r.joint_energy.max())


def test_rattle_conserves_kinetic_gravitational_and_bending_energy_to_second_order():
    """A free chain with bending and no contacts: RATTLE is symplectic, its energy error is
    O(dt^2) without drift (7e-4 of the bending energy's peak at dt = limit/8, measured)."""
    limit = joints.time_step_limit(0.01, 1.0, 1 / 20, locked=False)
    errors = [_energy_error(limit / k) for k in (8, 16)]
    assert errors[0] < 2e-3
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.1)


# --- the explicit step's limit ---------------------------------------------------------------------

@pytest.mark.parametrize("n_links", [4, 12, 60])
def test_time_step_limit_is_the_highest_mode_of_the_linearised_chain(n_links):
    """omega_max = 4 sqrt(B/mu)/h^2 bounds the spectrum of m y'' = -(k/h^2) D^T D y (half masses at
    the free ends; a clamp only removes freedom), reached as N grows."""
    bending, mu = 0.3, 2.0
    h = 1.0 / n_links
    D = np.zeros((n_links - 1, n_links + 1))
    for i in range(1, n_links):
        D[i - 1, i - 1: i + 2] = (1.0, -2.0, 1.0)
    mass = np.full(n_links + 1, mu * h)
    mass[[0, -1]] /= 2
    omega2 = sl.eigh(bending / h / h**2 * D.T @ D, np.diag(mass), eigvals_only=True).max()
    bound = joints.highest_frequency(bending, mu, h)
    assert math.sqrt(omega2) <= bound * (1 + 1e-12)
    if n_links == 60:
        assert math.sqrt(omega2) == pytest.approx(bound, rel=2e-3)
    assert joints.time_step_limit(bending, mu, h, locked=False) == pytest.approx(2 / bound)


def _sawtooth_run(factor: float, monkeypatch=None, **kw):
    n, bending = 20, 0.01
    m = ChainModel(n, links="rigid", gravity=0.0).with_bending(bending)
    theta = 1e-3 * (-1.0) ** np.arange(n)
    limit = joints.time_step_limit(bending, 1.0, m.h, locked=False)
    if monkeypatch is not None:
        monkeypatch.setattr(joints, "time_step_limit", lambda *a: math.inf)
    dt = factor * limit
    return simulate(m, m.state(_chain_of_angles(m.h, theta)), 400 * dt, dt, method="rattle", record_every=400,
                    **kw), limit


def test_a_step_above_the_limit_is_refused_or_substepped(monkeypatch):
    with pytest.raises(ChainError, match=r"above the limit .* of the explicit joints.*omega = 4 sqrt\(B/mu\)/h\^2"):
        _sawtooth_run(1.5)
    r, _ = _sawtooth_run(1.5, max_halvings=1)
    assert r.joint_substeps == 2
    assert r.success
    below, _ = _sawtooth_run(0.75)
    ref, _ = _sawtooth_run(0.75, max_halvings=1)
    assert ref.joint_substeps == 1
    assert np.array_equal(below.x, ref.x)
    # the limit is sharp: a sawtooth at 0.95 of it stays small, at 1.05 it grows without bound
    calm, _ = _sawtooth_run(0.95)
    assert np.abs(turning_angles(calm.x)).max() < 0.01
    wild, _ = _sawtooth_run(1.05, monkeypatch)
    assert not wild.success or np.abs(turning_angles(wild.x)).max() > 0.1


# --- the lock ----------------------------------------------------------------------------------------

#: radians over the lock: Moreau-Jean's constraint (a step that ends a joint beyond it by 1e-7 is
#: redone: 1e-7 measured here), RATTLE's stiff joint (its overshoot, O(dt^2): 0.023 measured here)
LOCK_TOL = {"moreau": 2e-7, "rattle": 0.05}


def _locked_run(method: str, lock: float = 0.2, force: float = 0.6, n_links: int = 100, dt: float = 2.5e-4):
    sigma, mid = 1.0, n_links // 2
    m = ChainModel(n_links, links="rigid", gravity=0.0).with_lock_angle(lock)
    m = replace(m, loads=((0, (-sigma, -force / 2)), (n_links, (sigma, -force / 2)), (mid, (0.0, force))))
    r = simulate(m, m.straight((-0.5, 0.0), 0.0), 1.0, dt, method=method, record_every=20)
    assert r.success, r.message
    return m, r


@pytest.mark.parametrize("method", ["moreau", "rattle"])
def test_lock_bounds_the_joints_and_spreads_the_turn(method):
    """A point force that would kink an ideal chain by F/sigma = 0.6 at one joint: every joint
    stays within the lock (+ LOCK_TOL[method]) over the run, and the turn is spread over at least
    ``lock_turn_length`` (turn/lock links), which the run reaches within a link."""
    lock = 0.2
    m, r = _locked_run(method, lock)
    phi = turning_angles(r.x)
    tol = LOCK_TOL[method]
    assert np.abs(phi).max() <= lock + tol
    turn = np.abs(phi.sum(axis=1))
    cum = np.concatenate([np.zeros((phi.shape[0], 1)), np.cumsum(np.abs(phi), axis=1)], axis=1)
    a, b = np.meshgrid(np.arange(cum.shape[1]), np.arange(cum.shape[1]), indexing="ij")
    slack = []
    for rec in np.flatnonzero(turn > 0.5 * turn.max()):  # the fewest consecutive joints holding 95 % of the turn
        need = 0.95 * turn[rec]
        window = float((b - a)[(cum[rec][b] - cum[rec][a] >= need) & (b > a)].min()) * m.h
        assert window >= ms.lock_turn_length(need, m.h, lock + tol) - 1e-12
        slack.append(window - ms.lock_turn_length(need, m.h, lock))
    assert min(slack) <= m.h + 1e-12  # the least turning length seen is the lock's, within a link


def test_lock_holds_in_the_bubble_with_string_links_a_floor_a_drive_and_a_disc_on_the_links():
    """The bubble's contacts (``chain_scenes.bubble`` at N = 150): the lock holds to 1e-5 rad (a
    step redone MAX_REDO times stands even if the projection onto the contacts has moved a joint
    past it: 2e-6 measured here, on one step in 2300); the ideal chain turns far more."""
    from replicate.chain_scenes import bubble

    scene, lock, dt = bubble.BubbleScene(), 0.3, 1e-3
    for angle in (lock, None):
        m = bubble.model(scene, 150).with_lock_angle(angle)
        r = simulate(m, m.straight((scene.chain_start, 0.0), 0.0, speed=(-1.0, 0.0)), round(scene.t_end / dt) * dt,
                     dt, record_every=1)
        assert r.success, r.message
        most = np.abs(turning_angles(r.x)).max()
        if angle is None:
            assert most > 2 * lock  # the control: the lock was needed
        else:
            assert most <= lock + 1e-5


def test_without_the_lock_the_same_force_kinks_one_joint():
    """The control: the ideal chain under the same force turns by far more than the lock at one joint."""
    sigma, n, force = 1.0, 100, 0.6
    m = replace(ChainModel(n, links="rigid", gravity=0.0),
                loads=((0, (-sigma, -force / 2)), (n, (sigma, -force / 2)), (n // 2, (0.0, force))))
    r = simulate(m, m.straight((-0.5, 0.0), 0.0), 1.0, 2.5e-4, method="rattle", record_every=20)
    assert np.abs(turning_angles(r.x)).max() > 0.2 + 2 * LOCK_TOL["rattle"]


# --- the domain ---------------------------------------------------------------------------------------

VALUES = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-5, 5), st.none(),
                   st.just("1.0"), st.just([0.1]), st.booleans())


def _admissible(value, low, high, closed_low):
    if value is None or isinstance(value, (str, list, bool)):
        return False
    x = float(value)
    return (x >= low if closed_low else x > low) and x < high


@settings(max_examples=80, deadline=None)
@given(b=VALUES, lock=VALUES)
def test_every_bending_and_lock_gives_a_model_or_an_error_naming_the_field(b, lock):
    if _admissible(b, 0.0, math.inf, True):
        assert ChainModel(5).with_bending(b).bending_stiffness == float(b)
    else:
        with pytest.raises(ChainError, match="bending_stiffness"):
            ChainModel(5, bending_stiffness=b)
    if lock is None:
        assert ChainModel(5).with_lock_angle(lock).lock_angle is None
    elif _admissible(lock, 0.0, math.pi, False):
        assert ChainModel(5).with_lock_angle(lock).lock_angle == float(lock)
    else:
        with pytest.raises(ChainError, match="lock_angle"):
            ChainModel(5, lock_angle=lock)


def test_joints_off_are_the_ideal_chain_bit_for_bit():
    base = ChainModel(30).with_floor(0.0)
    off = base.with_bending(0.0).with_lock_angle(None)
    a = simulate(base, base.straight((0, 0.5), -0.5), 0.3, 1e-3, record_every=30)
    b = simulate(off, off.straight((0, 0.5), -0.5), 0.3, 1e-3, record_every=30)
    assert np.array_equal(a.x, b.x)
    assert np.array_equal(a.tension, b.tension)
    assert not a.joint_energy.any()
    assert a.lock_stiffness == 0.0
    assert a.joint_substeps == 1
