"""A discrete inextensible chain in a vertical plane, with unilateral contacts, O(N) per step.

N + 1 point masses (lumped: mu L/N inside, half that at the ends) joined by N massless links
of length L/N, under gravity (-y).  A scene adds only the parts it needs:

- :meth:`Chain.add_floor`: a smooth rigid floor y = height (restitution e, default 0);
- :meth:`Chain.pin`: a pinned end; :meth:`Chain.drive`: an end moved along a trajectory;
- :meth:`Chain.add_obstacle`: a rigid disc (a blade tip) on a trajectory, present for a time window.

Links are either ``"string"`` (inextensible, tension only: a link may go slack, as a chain does)
or ``"rigid"`` (bilateral).  :meth:`Chain.simulate` steps with ``method="moreau"``
(Moreau-Jean impulse time stepping, exact links, active-set contacts, projection back onto the
links after every step) or ``method="rattle"`` (symplectic RATTLE, rigid links, pinned ends, no
contacts).  The stepping loops are compiled (numba): Python is not in the hot path.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
from scipy.optimize import OptimizeResult

from ..validate import count, numbers, positive
from . import _kernels as K

_STATUS = {
    K.ACTIVE_SET_FAILED: "the contact/slack active set did not settle",
    K.PROJECTION_FAILED: "the projection onto the links did not converge",
    K.NONFINITE: "the state became non-finite",
}


class ChainError(ValueError):
    """Bad input, or a step that failed (with the step and the time)."""


class ChainResult(OptimizeResult):
    """Result of :meth:`Chain.simulate` (scipy ``OdeResult`` style).

    Arrays at the recorded times ``t``: ``x``, ``v`` (n_rec, N+1, 2), ``tension`` (n_rec, N),
    ``contact_impulse`` (n_rec, N+1, impulse since the previous record), ``kinetic_energy``,
    ``potential_energy``, ``impact_loss`` (energy removed by impulses so far),
    ``length_error`` (worst link-length error over L), ``active_set_iterations`` (most in any
    step since the previous record).  Scalars: ``success``, ``message``,
    ``steps``, ``wall_time_s``, ``ns_per_link_step``.
    """


_RECORDED = ("t", "x", "v", "tension", "contact_impulse", "kinetic_energy", "potential_energy", "impact_loss",
             "length_error", "active_set_iterations")


def _kept(r: ChainResult, keep) -> ChainResult:
    """A piece's result reduced to its times, link errors and what ``keep`` returns, all copies."""
    arrays = {"t": r.t, "length_error": r.length_error, **keep(r)}
    out = ChainResult({key: np.array(v, copy=True) for key, v in arrays.items()})
    out.update(success=r.success, message=r.message, steps=r.steps, wall_time_s=r.wall_time_s)
    return out


def _positive(name, value):
    return positive(name, value, ChainError)


def _finite(name, value) -> float:
    x = numbers(name, value, ChainError)
    if x.ndim != 0 or not np.isfinite(x):
        raise ChainError(f"{name} must be a finite number, got {value!r}")
    return float(x)


def _path(name: str, trajectory, times: np.ndarray) -> np.ndarray:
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


class Chain:
    """A chain of ``n_links`` links, total length ``length``, mass per length ``mass_per_length``."""

    def __init__(
        self,
        n_links: int,
        length: float = 1.0,
        mass_per_length: float = 1.0,
        gravity: float = 1.0,
        links: str = "string",
    ):
        self.n = count("the number of links N (n_links)", n_links, 1, ChainError)
        self.length = _positive("length L", length)
        self.mu = _positive("mass per length mu", mass_per_length)
        self.gravity = _finite("gravity", gravity)
        if self.gravity < 0:
            raise ChainError(f"gravity must be >= 0 (it points along -y), got {gravity!r}")
        if links not in ("string", "rigid"):
            raise ChainError(f"links must be 'string' (tension only) or 'rigid', got {links!r}")
        self.links = links
        self.h = self.length / self.n
        m = np.full(self.n + 1, self.mu * self.h)
        m[[0, -1]] *= 0.5
        self.mass = m
        self.pinned: dict[int, np.ndarray] = {}
        self.driven: tuple[int, Callable] | None = None
        self.floor: tuple[float, float] | None = None
        self.obstacles: list[dict] = []
        self.x: np.ndarray | None = None
        self.v: np.ndarray | None = None

    # parts --------------------------------------------------------------------------------
    def _end(self, end) -> int:
        if end in (0, "first"):
            return 0
        if end in (-1, self.n, "last"):
            return self.n
        raise ChainError(f"end must be 0/'first' or -1/'last', got {end!r}")

    def add_floor(self, height: float = 0.0, restitution: float = 0.0) -> Chain:
        height, e = _finite("floor height", height), _finite("restitution e", restitution)
        if not (0.0 <= e <= 1.0):
            raise ChainError(f"restitution e must lie in [0, 1], got {restitution}")
        self.floor = (height, e)
        return self

    def pin(self, end=0) -> Chain:
        self.pinned[self._end(end)] = None
        return self

    def drive(self, trajectory: Callable[[np.ndarray], np.ndarray], end=0) -> Chain:
        """Move an end along ``trajectory(t) -> (x, y)`` (vectorized over t, shape (n, 2)); it must
        start where that end is."""
        if not callable(trajectory):
            raise ChainError(f"a drive trajectory must be a function t -> (x, y), got {trajectory!r}")
        self.driven = (self._end(end), trajectory)
        return self

    def add_obstacle(
        self,
        radius: float,
        center: Callable[[np.ndarray], np.ndarray] | tuple,
        t_on: float = 0.0,
        t_off: float = math.inf,
    ) -> Chain:
        """A rigid disc of ``radius`` at ``center`` (a point, or a trajectory t -> (x, y)),
        present for t_on <= t < t_off.  Contact is with the nodes: take radius >= L/N."""
        _positive("obstacle radius", radius)
        t_on = _finite("obstacle t_on", t_on)
        t_off = float(numbers("obstacle t_off", t_off, ChainError))
        if not t_off > t_on:  # NaN fails too; t_off may be inf
            raise ChainError(f"an obstacle must appear before it is withdrawn (t_on < t_off), got {t_on}, {t_off}")
        if not callable(center):
            _path("obstacle center", center, np.zeros(1))
        self.obstacles.append({"radius": float(radius), "center": center, "t_on": t_on, "t_off": t_off})
        return self

    # state --------------------------------------------------------------------------------
    def set_state(self, x, v=None, tol: float = 1e-9) -> Chain:
        """Positions (N+1, 2) and velocities; refused if a link's length (to ``tol`` L) or the floor
        is violated."""
        tol = _positive("tol", tol)
        x = numbers("positions x", x, ChainError)
        v = np.zeros_like(x) if v is None else numbers("velocities v", v, ChainError)
        if x.shape != (self.n + 1, 2) or v.shape != x.shape:
            raise ChainError(f"positions and velocities must have shape ({self.n + 1}, 2)")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(v))):
            raise ChainError("the initial state must be finite")
        ell = np.hypot(*np.diff(x, axis=0).T)
        excess = (ell - self.h) / self.length
        bad = excess > tol if self.links == "string" else np.abs(excess) > tol
        if np.any(bad):
            k = int(np.argmax(np.abs(excess)))
            raise ChainError(
                f"the initial state violates link {k}: length {ell[k]:.6g}, rest length {self.h:.6g}"
            )
        if self.floor is not None and np.any(x[:, 1] < self.floor[0] - tol * self.length):
            i = int(np.argmin(x[:, 1]))
            raise ChainError(f"the initial state penetrates the floor at node {i} (y = {x[i, 1]:.6g})")
        self._check_obstacles(x, tol)
        self.x, self.v = x, v
        return self

    def _check_obstacles(self, x, tol: float = 1e-9, t: float = 0.0) -> None:
        for j, ob in enumerate(self.obstacles):
            if ob["t_on"] <= t < ob["t_off"]:
                c = _path("obstacle center", ob["center"], np.array([t]))[0]
                if np.any(np.hypot(*(x - c).T) < ob["radius"] * (1 - tol)):
                    raise ChainError(f"the initial state penetrates obstacle {j}")

    def straight(self, start, angle: float, speed=(0.0, 0.0)) -> Chain:
        """A straight chain from ``start`` at ``angle`` (radians from +x), uniform velocity."""
        s = np.arange(self.n + 1) * self.h
        x = np.asarray(start, float) + s[:, None] * np.array([math.cos(angle), math.sin(angle)])
        return self.set_state(x, np.tile(np.asarray(speed, float), (self.n + 1, 1)))

    # energy -------------------------------------------------------------------------------
    def energies(self, x, v):
        ke = 0.5 * np.einsum("i,...ij,...ij->...", self.mass, v, v)
        pe = self.gravity * np.einsum("i,...i->...", self.mass, x[..., 1])
        return ke, pe

    # stepping -----------------------------------------------------------------------------
    def simulate(
        self,
        t_end: float,
        dt: float,
        method: str = "moreau",
        record_every: int = 1,
        t0: float = 0.0,
        max_halvings: int = 0,
        piece_steps: int = 1024,
        keep: Callable[[ChainResult], dict] | None = None,
    ) -> ChainResult:
        """Step from the current state, at time ``t0``, for ``t_end`` with step ``dt``; record every
        few steps.  Drives and obstacles are evaluated at the absolute times t0 + k dt, so a run may
        be continued in pieces (each piece's result holds only its own records).

        A step that fails does not lose the run: with ``max_halvings`` > 0 the run goes in pieces of
        ``piece_steps`` steps and a piece that fails is redone from its start with dt/2, dt/4, ... (at
        most ``max_halvings`` times; ``substepped_pieces`` counts them).  If it still fails, or with
        ``max_halvings`` = 0, the result holds every record before the failed step, ``success`` is
        False and ``message`` says which step failed and why (scipy's convention); the chain is left
        at its last recorded state.  Bad input raises :class:`ChainError` at once.

        With ``keep``, the run also goes in pieces and each piece keeps only ``t``,
        ``length_error`` and the 1-D arrays ``keep(piece)`` returns (copies): a long run of many
        links then holds what is measured, not every record.
        """
        max_halvings = count("max_halvings", max_halvings, 0, ChainError)
        if max_halvings == 0 and keep is None:
            return self._run(t_end, dt, method, record_every, t0)
        piece_steps = count("piece_steps", piece_steps, 1, ChainError)
        dt = _positive("time step dt", dt)
        n_steps = round(_positive("end time", t_end) / dt)
        record_every = count("record_every", record_every, 1, ChainError)
        piece = max(record_every, piece_steps // record_every * record_every)
        parts, done, substepped = [], 0, 0
        while done < n_steps:
            k = min(piece, n_steps - done)
            if k % record_every:
                raise ChainError(f"the run of {n_steps} steps is not a whole number of records of {record_every}")
            x0, v0 = self.x.copy(), self.v.copy()
            for halving in range(max_halvings + 1):
                m = 2**halving
                r = self._run(k * dt, dt / m, method, record_every * m, t0 + done * dt)
                if r.success:
                    break
                self.x, self.v = x0.copy(), v0.copy()
            parts.append(r if keep is None else _kept(r, keep))
            del r  # a view kept by ``keep`` would hold the piece's records alive; copies do not
            substepped += halving > 0
            if not parts[-1].success:
                break
            done += k
        kept = _RECORDED if keep is None else tuple(k for k, v in parts[0].items() if isinstance(v, np.ndarray))
        return self._joined(parts, method, substepped, kept)

    def _joined(self, parts: list[ChainResult], method: str, substepped: int, keys) -> ChainResult:
        out = ChainResult({key: np.concatenate([p[key] for p in parts]) for key in keys})
        wall = sum(p.wall_time_s for p in parts)
        steps = sum(p.steps for p in parts)
        out.update(
            success=parts[-1].success,
            message=parts[-1].message if not parts[-1].success else "ok",
            steps=steps,
            wall_time_s=wall,
            method=method,
            ns_per_link_step=wall / max(steps, 1) / self.n * 1e9,
            substepped_pieces=substepped,
        )
        return out

    def _run(self, t_end, dt, method, record_every, t0) -> ChainResult:
        if self.x is None:
            raise ChainError("set an initial state first (set_state or straight)")
        dt = _positive("time step dt", dt)
        t_end = _positive("end time", t_end)
        n_steps = round(t_end / dt)
        if n_steps < 1 or abs(n_steps * dt - t_end) > 1e-9 * t_end:
            raise ChainError(f"t_end = {t_end} must be a whole number of steps dt = {dt}")
        record_every = count("record_every", record_every, 1, ChainError)
        if record_every > n_steps:
            raise ChainError(f"record_every = {record_every} exceeds the {n_steps} steps: nothing would be recorded")
        if t0 == 0.0:  # a fresh start: an obstacle added after set_state must not overlap the chain
            self._check_obstacles(self.x)
        minv = 1.0 / self.mass
        for i in self.pinned:
            minv[i] = 0.0
        t0 = _finite("start time t0", t0)
        times = t0 + np.arange(n_steps + 1) * dt
        drive_index, drive_pos = -1, np.zeros((1, 2))
        if self.driven is not None:
            drive_index, traj = self.driven
            minv[drive_index] = 0.0
            drive_pos = _path("the drive trajectory", traj, times)
            gap = float(np.hypot(*(drive_pos[0] - self.x[drive_index])))
            if gap > 1e-9 * self.length:
                raise ChainError(
                    f"the drive trajectory starts {gap:.3g} away from node {drive_index}: it would teleport it"
                )
        n_rec = n_steps // record_every
        x, v = self.x.copy(), self.v.copy()
        rec_x = np.empty((n_rec, self.n + 1, 2))
        rec_v = np.empty_like(rec_x)
        rec_t = np.empty((n_rec, self.n))
        start = time.perf_counter()
        if method == "rattle":
            if self.links != "rigid" or self.floor or self.obstacles or self.driven:
                raise ChainError("RATTLE is the conservative variant: rigid links, pinned ends, no contacts")
            status, step = K.rattle_run(
                x,
                v,
                minv,
                self.mass,
                self.h,
                self.gravity,
                dt,
                n_steps,
                record_every,
                rec_x,
                rec_v,
                rec_t,
            )
            rec_imp = np.zeros((n_rec, self.n + 1))
            rec_loss = np.zeros(n_rec)
            rec_iters = np.ones(n_rec, dtype=np.int64)
        elif method == "moreau":
            nobs = len(self.obstacles)
            obs_c = np.zeros((nobs, n_steps + 1, 2))
            obs_on = np.zeros((nobs, n_steps + 1), dtype=np.bool_)
            obs_r = np.array([ob["radius"] for ob in self.obstacles], dtype=float)
            for j, ob in enumerate(self.obstacles):
                obs_c[j] = _path(f"obstacle {j} center", ob["center"], times)
                obs_on[j] = (times >= ob["t_on"]) & (times < ob["t_off"])
            has_floor = self.floor is not None
            floor_y, e = self.floor if has_floor else (0.0, 0.0)
            rec_imp = np.empty((n_rec, self.n + 1))
            rec_loss = np.empty(n_rec)
            rec_iters = np.zeros(n_rec, dtype=np.int64)
            status, step = K.moreau_run(
                x,
                v,
                minv,
                self.mass,
                self.h,
                self.gravity,
                dt,
                n_steps,
                record_every,
                self.links == "string",
                has_floor,
                floor_y,
                e,
                drive_index,
                drive_pos,
                obs_c,
                obs_r,
                obs_on,
                rec_x,
                rec_v,
                rec_t,
                rec_imp,
                rec_loss,
                rec_iters,
            )
        else:
            raise ChainError(f"method must be 'moreau' or 'rattle', got {method!r}")
        wall = time.perf_counter() - start
        message = "ok"
        if status != K.OK:
            message = f"step {step} (t = {t0 + step * dt:.6g}) failed: {_STATUS[status]}; try a smaller dt"
            n_rec = step // record_every  # the records before the failed step
            rec_x, rec_v, rec_t = rec_x[:n_rec], rec_v[:n_rec], rec_t[:n_rec]
            rec_imp, rec_loss, rec_iters = rec_imp[:n_rec], rec_loss[:n_rec], rec_iters[:n_rec]
            x, v = (rec_x[-1].copy(), rec_v[-1].copy()) if n_rec else (self.x, self.v)
        t = t0 + (np.arange(1, n_rec + 1) * record_every) * dt
        ke, pe = self.energies(rec_x, rec_v)
        ell = np.hypot(rec_x[:, 1:, 0] - rec_x[:, :-1, 0], rec_x[:, 1:, 1] - rec_x[:, :-1, 1])
        dev = (ell - self.h) / self.length
        err = np.maximum(dev, 0.0) if self.links == "string" else np.abs(dev)
        self.x, self.v = x, v
        return ChainResult(
            t=t,
            x=rec_x,
            v=rec_v,
            tension=rec_t,
            contact_impulse=rec_imp,
            kinetic_energy=ke,
            potential_energy=pe,
            impact_loss=rec_loss,
            length_error=err.max(axis=1, initial=0.0),
            success=status == K.OK,
            active_set_iterations=rec_iters,
            message=message,
            steps=n_steps if status == K.OK else step,
            wall_time_s=wall,
            method=method,
            ns_per_link_step=wall / n_steps / self.n * 1e9,
        )
