"""The discrete chain's model and state, apart (MuJoCo's model/data split).

A :class:`ChainModel` is frozen: N + 1 point masses (lumped: mu L/N inside, half that at the ends)
joined by N massless links of length L/N, under gravity (-y), with only the parts a scene needs,
each added by a method that returns a new model:

- :meth:`ChainModel.with_floor`: a smooth rigid floor y = height (restitution e, default 0);
- :meth:`ChainModel.with_pin`: a pinned end (:meth:`ChainModel.with_clamp`: it and its
  neighbour); :meth:`ChainModel.with_drive`: an end moved along a
  trajectory; :meth:`ChainModel.with_load`: a constant force on an end (a back tension);
- :meth:`ChainModel.with_disc`: a rigid disc (a blade tip) on a trajectory, present for a window,
  touching the links anywhere along them (or only the nodes);
- :meth:`ChainModel.with_bending`: bending stiffness B between links (off: B = 0), what a
  ball-and-link chain has and an ideal string lacks; :meth:`ChainModel.with_lock_angle`: a lock
  angle beyond which two adjacent links cannot turn (off: None).  Both go through the joints of
  :mod:`._forces` and :mod:`.joints` (the time step they allow, and the lock as a stiff joint).

A :class:`ChainState` is positions, velocities and the time, checked against a model by
:meth:`ChainModel.state`.  Links are ``"string"`` (inextensible, tension only: a link may go
slack) or ``"rigid"`` (bilateral).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from replicate.infra.validate import count, numbers, positive


class ChainError(ValueError):
    """Bad input, or a step that failed (with the step and the time)."""


def _positive(name, value):
    return positive(name, value, ChainError)


def _finite(name, value) -> float:
    x = numbers(name, value, ChainError)
    if x.ndim != 0 or not np.isfinite(x):
        raise ChainError(f"{name} must be a finite number, got {value!r}")
    return float(x)


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float, copy=True)
    a.flags.writeable = False
    return a


def path(name: str, trajectory, times: np.ndarray) -> np.ndarray:
    """A trajectory t -> (x, y) (or a fixed point) evaluated at ``times``: (n, 2), finite."""
    try:
        raw = trajectory(times) if callable(trajectory) else np.broadcast_to(numbers(name, trajectory, ChainError),
                                                                             (times.size, 2))
        pos = numbers(name, raw, ChainError)
    except (TypeError, ValueError) as exc:
        if isinstance(exc, ChainError):
            raise
        raise ChainError(f"{name} could not be evaluated at the step times: {exc}") from exc
    if pos.shape != (times.size, 2):
        raise ChainError(f"{name} must give shape ({times.size}, 2) for {times.size} times, got {pos.shape}")
    if not np.all(np.isfinite(pos)):
        raise ChainError(f"{name} is not finite at every step time")
    return np.ascontiguousarray(pos)


@dataclass(frozen=True)
class Floor:
    """The plane y = ``height``; Newton's restitution ``e`` in [0, 1] for a node that lands on it."""

    height: float = 0.0
    restitution: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "height", _finite("floor height", self.height))
        e = _finite("restitution e", self.restitution)
        if not (0.0 <= e <= 1.0):
            raise ChainError(f"restitution e must lie in [0, 1] (a bounce gives back at most the energy it "
                             f"takes), got {self.restitution!r}")
        object.__setattr__(self, "restitution", e)


@dataclass(frozen=True)
class Disc:
    """A rigid disc of ``radius`` at ``center`` (a point, or t -> (x, y)), present for
    t_on <= t < t_off.  ``contact="links"``: the disc touches the links, anywhere along them
    (it holds the chain whatever its radius against L/N); ``"nodes"``: only the nodes (the
    radius must then be at least L/N, or the disc could pass between two)."""

    radius: float
    center: Callable | tuple
    t_on: float = 0.0
    t_off: float = math.inf
    contact: str = "links"

    def __post_init__(self):
        object.__setattr__(self, "radius", _positive("disc radius", self.radius))
        if self.contact not in ("links", "nodes"):
            raise ChainError(f"disc contact must be 'links' or 'nodes', got {self.contact!r}")
        t_on = _finite("disc t_on", self.t_on)
        t_off = numbers("disc t_off", self.t_off, ChainError)
        if t_off.ndim != 0:
            raise ChainError(f"disc t_off must be one number (inf: never withdrawn), got {self.t_off!r}")
        t_off = float(t_off)
        if not t_off > t_on:  # NaN fails too; t_off may be inf
            raise ChainError(f"a disc must appear before it is withdrawn (t_on < t_off), got {t_on}, {t_off}")
        object.__setattr__(self, "t_on", t_on)
        object.__setattr__(self, "t_off", t_off)
        if callable(self.center):
            return
        c = path("disc center", self.center, np.zeros(1))[0]
        object.__setattr__(self, "center", (float(c[0]), float(c[1])))


@dataclass(frozen=True)
class ChainState:
    """Positions x and velocities v, (N+1, 2) each, at time t; read-only copies."""

    x: np.ndarray
    v: np.ndarray
    t: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "x", _frozen(self.x))
        object.__setattr__(self, "v", _frozen(self.v))


def _end_index(n: int, end) -> int:
    if isinstance(end, str) or (isinstance(end, (int, np.integer)) and not isinstance(end, bool)):
        if end in (0, "first"):
            return 0
        if end in (-1, n, "last"):
            return n
    raise ChainError(f"end must be 0/'first' or -1/'last', got {end!r}")


def _node(name: str, n: int, i) -> int:
    """A node index 0..N."""
    if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i <= n:
        raise ChainError(f"{name} must be a node index 0..{n} (N = {n} links), got {i!r}")
    return int(i)


def _parts(model: ChainModel) -> dict:
    """The model's parts checked against its N, whether they came from a builder or a field."""
    n = model.n_links
    try:
        pinned = tuple(sorted({_node("a pinned node", n, i) for i in model.pinned}))
        loads = tuple(model.loads)
        discs = tuple(model.discs)
    except TypeError as exc:
        raise ChainError(f"pinned, loads and discs must be sequences: {exc}") from exc
    drive = model.drive
    if drive is not None:
        if not (isinstance(drive, tuple) and len(drive) == 2):
            raise ChainError(f"drive must be (node, trajectory), got {drive!r}")
        if not callable(drive[1]):
            raise ChainError(f"a drive trajectory must be a function t -> (x, y), got {drive[1]!r}")
        drive = (_node("the driven node", n, drive[0]), drive[1])
    if model.floor is not None and not isinstance(model.floor, Floor):
        raise ChainError(f"floor must be a Floor or None, got {model.floor!r}")
    checked = []
    for load in loads:
        if not (isinstance(load, tuple) and len(load) == 2):
            raise ChainError(f"a load is (node, (fx, fy)), got {load!r}")
        f = numbers("load force", load[1], ChainError)
        if f.shape != (2,) or not np.all(np.isfinite(f)):
            raise ChainError(f"a load is a finite force (fx, fy), got {load[1]!r}")
        checked.append((_node("a loaded node", n, load[0]), (float(f[0]), float(f[1]))))
    for j, d in enumerate(discs):
        if not isinstance(d, Disc):
            raise ChainError(f"disc {j} must be a Disc, got {d!r}")
        if d.contact == "nodes" and d.radius < model.length / n * (1 - 1e-12):
            raise ChainError(
                f"a disc of radius {d.radius:.3g} is thinner than a link (L/N = {model.length / n:.3g}): with "
                "contact at the nodes it could pass between two; use contact='links', more links or a larger disc"
            )
    return {"pinned": pinned, "drive": drive, "loads": tuple(checked), "discs": discs}


@dataclass(frozen=True)
class ChainModel:
    """A chain of ``n_links`` links, total length ``length``, mass per length
    ``mass_per_length``, under ``gravity`` along -y; frozen.

    The joints (both off by default, and then the engine is the ideal chain, bit for bit):

    - ``bending_stiffness`` B >= 0 (force x length^2, the continuum's): the joint at node i
      (0 < i < N) between links i-1 and i carries the moment k phi_i, k = B/h, phi_i the turning
      angle from link i-1 to link i (``moving_string.joint_bending_stiffness``: B = k h).  The
      explicit joints limit the step: dt <= h^2/(2 sqrt(B/mu)) (:func:`.joints.time_step_limit`);
      :func:`~replicate.chain.engine.simulate` refuses a larger dt, or substeps it with
      ``max_halvings``.
    - ``lock_angle`` in (0, pi) radians, or None: beyond it two adjacent links cannot turn
      (|phi_i| <= lock), as balls and links lock.  Moreau-Jean holds it as a unilateral
      constraint in its active set, with the contacts (:mod:`._locks`: an inelastic lock, to 1e-7
      rad); RATTLE as a one-sided stiff joint engaging beyond the lock, at the stiffness its step
      resolves (:mod:`.joints`: it overshoots by O(dt^2) under a steady moment, O(dt) on a joint
      running into it: 0.02 rad at a dt/h of 0.025 under a turn of 0.6 against a lock of 0.2).

    ``model.with_bending(B)``, ``model.with_lock_angle(angle)`` return a new model.  Both schemes
    take both, with every contact mode (RATTLE's energy balance counts the joints' energy;
    ``ChainResult.joint_energy`` records it).
    """

    n_links: int
    length: float = 1.0
    mass_per_length: float = 1.0
    gravity: float = 1.0
    links: str = "string"
    pinned: tuple[int, ...] = ()
    drive: tuple[int, Callable] | None = None
    floor: Floor | None = None
    discs: tuple[Disc, ...] = ()
    loads: tuple[tuple[int, tuple[float, float]], ...] = ()
    bending_stiffness: float = 0.0
    lock_angle: float | None = None
    mass: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        n = count("the number of links N (n_links)", self.n_links, 1, ChainError)
        object.__setattr__(self, "n_links", n)
        object.__setattr__(self, "length", _positive("length L", self.length))
        object.__setattr__(self, "mass_per_length", _positive("mass per length mu", self.mass_per_length))
        g = _finite("gravity", self.gravity)
        if g < 0:
            raise ChainError(f"gravity must be >= 0 (it points along -y), got {self.gravity!r}")
        object.__setattr__(self, "gravity", g)
        if self.links not in ("string", "rigid"):
            raise ChainError(f"links must be 'string' (tension only) or 'rigid', got {self.links!r}")
        tiny = np.finfo(float).tiny  # the smallest normal number: below it a link or a node is lost
        if not self.length / n >= tiny:
            raise ChainError(f"length L = {self.length!r} over N = {n} links underflows: each link would be 0 long")
        m = np.full(n + 1, self.mass_per_length * self.length / n)
        m[[0, -1]] *= 0.5
        if not (np.all(np.isfinite(m)) and m.min() >= tiny):
            raise ChainError(f"mass per length mu = {self.mass_per_length!r} times length L = {self.length!r} gives "
                             f"node masses of {m.min():.3g}: outside the range of floating point")
        object.__setattr__(self, "mass", _frozen(m))
        b = _finite("bending stiffness B (bending_stiffness)", self.bending_stiffness)
        if b < 0:
            raise ChainError(f"bending stiffness B (bending_stiffness) must be >= 0 (0: no bending), got "
                             f"{self.bending_stiffness!r}")
        object.__setattr__(self, "bending_stiffness", b)
        if self.lock_angle is not None:
            lock = _finite("lock angle (lock_angle, radians)", self.lock_angle)
            if not 0.0 < lock < math.pi:
                raise ChainError(f"lock angle (lock_angle, radians) must lie in (0, pi) (None: no lock), got "
                                 f"{self.lock_angle!r}")
            object.__setattr__(self, "lock_angle", lock)
        for name, value in _parts(self).items():
            object.__setattr__(self, name, value)

    @property
    def h(self) -> float:
        """The link length L/N."""
        return self.length / self.n_links

    # parts --------------------------------------------------------------------------------
    def with_floor(self, height: float = 0.0, restitution: float = 0.0) -> ChainModel:
        return replace(self, floor=Floor(height, restitution))

    def with_pin(self, end=0) -> ChainModel:
        return replace(self, pinned=(*self.pinned, _end_index(self.n_links, end)))

    def with_clamp(self, end=0) -> ChainModel:
        """Clamp an end: pin it and its neighbour, so that with bending stiffness the first link
        is held in its direction (a cantilever's root)."""
        i = _end_index(self.n_links, end)
        if self.n_links < 2:
            raise ChainError(f"a clamp pins two nodes of the chain's N + 1 = {self.n_links + 1}: it needs N >= 2")
        return replace(self, pinned=(*self.pinned, i, 1 if i == 0 else i - 1))

    def with_drive(self, trajectory: Callable[[np.ndarray], np.ndarray], end=0) -> ChainModel:
        """Move an end along ``trajectory(t) -> (x, y)`` (vectorized over t, shape (n, 2)); it must
        start where that end is."""
        if not callable(trajectory):
            raise ChainError(f"a drive trajectory must be a function t -> (x, y), got {trajectory!r}")
        return replace(self, drive=(_end_index(self.n_links, end), trajectory))

    def with_load(self, force, end=-1) -> ChainModel:
        """A constant force (fx, fy) on an end: a back tension, for example."""
        return replace(self, loads=(*self.loads, (_end_index(self.n_links, end), force)))

    def with_disc(self, radius: float, center, t_on: float = 0.0, t_off: float = math.inf,
                  contact: str = "links") -> ChainModel:
        """A rigid disc (see :class:`Disc`).  With ``contact="nodes"``, refused if thinner than a
        link, which it could pass."""
        return replace(self, discs=(*self.discs, Disc(radius, center, t_on, t_off, contact)))

    def with_bending(self, bending_stiffness: float) -> ChainModel:
        """Bending stiffness B >= 0 between links (the joints carry k phi, k = B/h; 0: none)."""
        return replace(self, bending_stiffness=bending_stiffness)

    def with_lock_angle(self, angle: float | None) -> ChainModel:
        """A lock angle in (0, pi) radians beyond which two adjacent links cannot turn (None: none)."""
        return replace(self, lock_angle=angle)

    @property
    def has_joints(self) -> bool:
        """Whether the joints act (bending stiffness or a lock)."""
        return self.bending_stiffness > 0.0 or self.lock_angle is not None

    # state --------------------------------------------------------------------------------
    def state(self, x, v=None, t: float = 0.0, tol: float = 1e-9) -> ChainState:
        """A state of this chain; refused if a link's length (to ``tol`` L), the floor or a disc
        present at ``t`` is violated."""
        tol = _positive("tol", tol)
        t = _finite("time t", t)
        x = numbers("positions x", x, ChainError)
        v = np.zeros_like(x) if v is None else numbers("velocities v", v, ChainError)
        if x.shape != (self.n_links + 1, 2) or v.shape != x.shape:
            raise ChainError(f"positions and velocities must have shape ({self.n_links + 1}, 2)")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(v))):
            raise ChainError("the state must be finite")
        ell = np.hypot(*np.diff(x, axis=0).T)
        excess = (ell - self.h) / self.length
        bad = excess > tol if self.links == "string" else np.abs(excess) > tol
        if np.any(bad):
            k = int(np.argmax(np.abs(excess)))
            raise ChainError(f"the state violates link {k}: length {ell[k]:.6g}, rest length {self.h:.6g}")
        if self.floor is not None and np.any(x[:, 1] < self.floor.height - tol * self.length):
            i = int(np.argmin(x[:, 1]))
            raise ChainError(f"the state penetrates the floor at node {i} (y = {x[i, 1]:.6g})")
        for j, d in enumerate(self.discs):
            if d.t_on <= t < d.t_off:
                c = path("disc center", d.center, np.array([t]))[0]
                if np.any(np.hypot(*(x - c).T) < d.radius * (1 - tol)):
                    raise ChainError(f"the state penetrates disc {j} at t = {t}")
        if self.drive is not None:
            i, traj = self.drive
            gap = float(np.hypot(*(path("the drive trajectory", traj, np.array([t]))[0] - x[i])))
            if gap > 1e-9 * self.length:
                raise ChainError(f"the drive trajectory is {gap:.3g} away from node {i} at t = {t}: it would "
                                 "teleport it")
        return ChainState(x, v, t)

    def straight(self, start, angle: float, speed=(0.0, 0.0), t: float = 0.0) -> ChainState:
        """A straight chain from ``start`` at ``angle`` (radians from +x), uniform velocity."""
        s = np.arange(self.n_links + 1) * self.h
        x = np.asarray(start, float) + s[:, None] * np.array([math.cos(angle), math.sin(angle)])
        return self.state(x, np.tile(np.asarray(speed, float), (self.n_links + 1, 1)), t)

    def energies(self, x, v):
        """Kinetic and potential energy of positions and velocities (any leading shape)."""
        ke = 0.5 * np.einsum("i,...ij,...ij->...", self.mass, v, v)
        pe = self.gravity * np.einsum("i,...i->...", self.mass, x[..., 1])
        return ke, pe

    def inverse_masses(self) -> np.ndarray:
        """1/m, zero at pinned and driven nodes."""
        minv = 1.0 / self.mass
        minv[list(self.pinned)] = 0.0
        if self.drive is not None:
            minv[self.drive[0]] = 0.0
        return minv
