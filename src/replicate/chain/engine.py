"""Stepping a :class:`~replicate.chain.model.ChainModel` from a state: :func:`simulate`.

``method="moreau"``: Moreau-Jean impulse time stepping (exact links, active-set contacts,
projection back onto the links after every step; first order, dissipative at impacts;
:mod:`._moreau`); ``method="rattle"``: RATTLE (rigid links; second order): symplectic with
pinned ends only, and with a drive, loads and an inelastic floor held by a position-level active
set (second order while the contacts do not change; a landing is an inelastic impact;
:mod:`._rattle`).  Both take the joints of :mod:`.joints` (bending stiffness, a lock angle: a
constraint in Moreau-Jean's active set, a stiff joint in RATTLE), whose explicit kick limits dt
(refused above the limit, or substepped with ``max_halvings``).  The stepping loops are
compiled (numba) and take the named structures of :mod:`._data`: the static model, the inputs
sampled at the step times, and the data (state and workspace), allocated once a call: Python is
not in the hot path.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np

from replicate.infra.result import Result
from replicate.infra.validate import count

from . import _data as D
from . import _moreau, _rattle, joints
from ._forces import joint_energy
from .model import ChainError, ChainModel, ChainState, _finite, _positive, path

#: ``ChainResult.status``: 0 the run reached t_end; a negative code says why a step failed.
STATUS = {
    0: "ok",
    -D.ACTIVE_SET_FAILED: "the contact/slack active set did not settle",
    -D.PROJECTION_FAILED: "the projection onto the links did not converge",
    -D.NONFINITE: "the state became non-finite",
    -D.LINK_CONTACTS_FULL: "a disc touched more links than its link contacts hold",
    -D.LOCKS_FULL: "more joints were at the lock at once than the lock's constraints hold",
}

RECORDED = ("t", "x", "v", "tension", "contact_impulse", "kinetic_energy", "potential_energy", "joint_energy",
            "impact_loss", "length_error", "active_set_iterations")


class ChainResult(Result):
    """Result of :func:`simulate` (scipy ``OdeResult`` style: keys read as attributes).

    Arrays at the recorded times ``t``: ``x``, ``v`` (n_rec, N+1, 2), ``tension`` (n_rec, N),
    ``contact_impulse`` (n_rec, N+1, impulse since the previous record), ``kinetic_energy``,
    ``potential_energy`` (gravity's), ``joint_energy`` (the joints' elastic energy: bending and
    the lock's stiff joint, :mod:`._forces`; 0 without them), ``impact_loss`` (energy removed by
    impulses so far; RATTLE: by landings on the floor, from each landing step's energy balance),
    ``length_error`` (worst link-length error over L), ``active_set_iterations`` (most in any
    step since the previous record).  ``final_state``: the state at the last record (the start
    if none), from which a run continues only when it is passed back explicitly.  Scalars:
    ``success``, ``status`` (0: reached t_end; negative: a step failed, :data:`STATUS` says why,
    as ``solve_ivp``'s -1), ``message``, ``steps``, ``substepped_pieces``, ``joint_substeps`` (the
    steps each dt was cut into for the joints' limit, 1 if none), ``lock_stiffness`` (the stiff
    joint beyond the lock, 0 without one), ``wall_time_s``, ``ns_per_link_step``.
    """


def _kept(r: ChainResult, keep) -> ChainResult:
    """A piece's result reduced to its times, link errors and what ``keep`` returns, all copies."""
    arrays = {"t": r.t, "length_error": r.length_error, **keep(r)}
    out = ChainResult({key: np.array(v, copy=True) for key, v in arrays.items()})
    out.update(success=r.success, status=r.status, message=r.message, steps=r.steps, wall_time_s=r.wall_time_s,
               final_state=r.final_state)
    return out


def steps_of(t_end, dt, record_every) -> int:
    """The number of steps dt in ``t_end``, refused unless whole and a whole number of records of
    ``record_every`` steps: a run ends at t_end, and so does its last record (the one rule of
    every path of :func:`simulate`)."""
    dt = _positive("time step dt", dt)
    t_end = _positive("end time t_end", t_end)
    record_every = count("record_every", record_every, 1, ChainError)
    n_steps = round(t_end / dt)
    if n_steps < 1 or abs(n_steps * dt - t_end) > 1e-9 * t_end:
        raise ChainError(f"t_end = {t_end} must be a whole number of steps dt = {dt} (at least one)")
    if n_steps % record_every:
        raise ChainError(f"record_every = {record_every} must divide the {n_steps} steps: the last record "
                         f"would fall before t_end = {t_end}, and the steps after it would be lost")
    return n_steps


def simulate(
    model: ChainModel,
    state: ChainState,
    t_end: float,
    dt: float,
    method: str = "moreau",
    record_every: int = 1,
    max_halvings: int = 0,
    piece_steps: int = 1024,
    keep: Callable[[ChainResult], dict] | None = None,
) -> ChainResult:
    """Step ``model`` from ``state`` (at its time t) for ``t_end`` with step ``dt``; record every
    few steps.  Drives and discs are evaluated at the absolute times t + k dt, so a run continues
    from ``result.final_state``.  ``t_end`` must be a whole number of steps, and these a whole
    number of records (:func:`steps_of`).

    A step that fails does not lose the run: with ``max_halvings`` > 0 the run goes in pieces of
    ``piece_steps`` steps and a piece that fails is redone from its start with dt/2, dt/4, ... (at
    most ``max_halvings`` times; ``substepped_pieces`` counts them).  If it still fails, or with
    ``max_halvings`` = 0, the result holds every record before the failed step, ``success`` is
    False, ``status`` is negative and ``message`` says which step failed and why (scipy's
    convention).  Bad input raises :class:`ChainError` at once.

    With ``keep``, the run also goes in pieces and each piece keeps only ``t``,
    ``length_error`` and the 1-D arrays ``keep(piece)`` returns (copies): a long run of many
    links then holds what is measured, not every record.
    """
    if not isinstance(model, ChainModel) or not isinstance(state, ChainState):
        raise ChainError("simulate(model, state, ...) takes a ChainModel and a ChainState (model.state(...))")
    if state.x.shape != (model.n_links + 1, 2):
        raise ChainError(f"the state has {state.x.shape[0]} nodes, the model {model.n_links + 1}")
    state = model.state(state.x, state.v, state.t)  # a state made for another model is checked here
    max_halvings = count("max_halvings", max_halvings, 0, ChainError)
    piece_steps = count("piece_steps", piece_steps, 1, ChainError)
    record_every = count("record_every", record_every, 1, ChainError)
    dt = _positive("time step dt", dt)
    n_steps = steps_of(t_end, dt, record_every)
    _finite("start time t0", state.t)
    run = _runner(model, method)
    cut, max_halvings = _joint_substeps(model, dt, max_halvings, method)
    dt, n_steps, record_every, piece_steps = dt / cut, n_steps * cut, record_every * cut, piece_steps * cut
    kmodel, data = _kernel_model(model, dt, method), _allocate(model, method)
    if max_halvings == 0 and keep is None:
        r = _run(model, kmodel, data, run, state, n_steps, dt, method, record_every)
        r.update(substepped_pieces=0, joint_substeps=cut, lock_stiffness=kmodel.lock_k)
        return r
    piece = max(record_every, piece_steps // record_every * record_every)
    parts, done, substepped, current = [], 0, 0, state
    while done < n_steps:
        k = min(piece, n_steps - done)  # a whole number of records: n_steps and piece are
        start = ChainState(current.x, current.v, state.t + done * dt)
        for halving in range(max_halvings + 1):
            m = 2**halving
            r = _run(model, kmodel, data, run, start, k * m, dt / m, method, record_every * m)
            if r.success:
                break
        parts.append(r if keep is None else _kept(r, keep))
        current = r.final_state
        del r  # a view kept by ``keep`` would hold the piece's records alive; copies do not
        substepped += halving > 0
        if not parts[-1].success:
            break
        done += k
    kept = RECORDED if keep is None else tuple(k for k, v in parts[0].items() if isinstance(v, np.ndarray))
    out = _joined(model, parts, method, substepped, kept)
    out.update(joint_substeps=cut, lock_stiffness=kmodel.lock_k)
    return out


def _joint_substeps(model: ChainModel, dt: float, max_halvings: int, method: str) -> tuple[int, int]:
    """How many substeps each dt takes for the joints' limit (:func:`.joints.time_step_limit`),
    a power of two taken from ``max_halvings``, and the halvings left; refused if they do not suffice."""
    stiff_lock = model.lock_angle is not None and method == "rattle"
    limit = joints.time_step_limit(model.bending_stiffness, model.mass_per_length, model.h, stiff_lock)
    if dt <= limit:
        return 1, max_halvings
    need = math.ceil(math.log2(dt / limit) - 1e-12)
    if need > max_halvings:
        lock = " with RATTLE's lock (a stiff joint 3 times the bending's)" if stiff_lock else ""
        omega = joints.highest_frequency(model.bending_stiffness, model.mass_per_length, model.h)
        raise ChainError(
            f"time step dt = {dt:.6g} is above the limit {limit:.6g} of the explicit joints{lock}: bending "
            f"stiffness B = {model.bending_stiffness:.6g} on links h = {model.h:.6g} has its highest mode at omega = "
            f"4 sqrt(B/mu)/h^2 = {omega:.6g} (stable for omega dt < {joints.LOCK_BENDING_OMEGA_DT if lock else 2.0});"
            f" use dt <= {limit:.6g}, or max_halvings >= {need} to substep it")
    return 2**need, max_halvings - need


def _joined(model, parts: list[ChainResult], method: str, substepped: int, keys) -> ChainResult:
    out = ChainResult({key: np.concatenate([p[key] for p in parts]) for key in keys})
    wall = sum(p.wall_time_s for p in parts)
    steps = sum(p.steps for p in parts)
    out.update(
        success=parts[-1].success,
        status=parts[-1].status,
        message=parts[-1].message if not parts[-1].success else "ok",
        steps=steps,
        wall_time_s=wall,
        method=method,
        ns_per_link_step=wall / max(steps, 1) / model.n_links * 1e9,
        substepped_pieces=substepped,
        final_state=parts[-1].final_state,
    )
    return out


def _runner(model: ChainModel, method: str):
    """The compiled stepping loop for ``method``, looked up when called."""
    if method == "rattle":
        if model.links != "rigid" or model.discs or (model.floor and model.floor.restitution > 0):
            raise ChainError("RATTLE takes rigid links, pins, a drive, loads and an inelastic floor; no discs")
        return lambda *a: _rattle.rattle_run(*a)
    if method == "moreau":
        return lambda *a: _moreau.moreau_run(*a)
    raise ChainError(f"method must be 'moreau' or 'rattle', got {method!r}")


def _capacities(model: ChainModel) -> np.ndarray:
    return np.array([D.link_contact_capacity(model.n_links, model.h, d.radius) if d.contact == "links" else 0
                     for d in model.discs], dtype=np.int64)


def _kernel_model(model: ChainModel, dt: float, method: str) -> D.Model:
    """The static model the kernels take (the lock: Moreau-Jean's constraint, or RATTLE's stiff
    joint, set by the step dt)."""
    load = np.zeros((model.n_links + 1, 2))
    for i, f in model.loads:
        load[i] += f
    floor = model.floor
    return D.Model(
        minv=model.inverse_masses(), mass=np.array(model.mass), h=model.h, gravity=model.gravity,
        taut_only=model.links == "string", has_floor=floor is not None,
        floor_y=floor.height if floor else 0.0, restitution=floor.restitution if floor else 0.0,
        drive_index=-1 if model.drive is None else model.drive[0], load=load,
        disc_r=np.array([d.radius for d in model.discs], dtype=float),
        disc_links=np.array([d.contact == "links" for d in model.discs], dtype=np.bool_),
        disc_capacity=_capacities(model),
        joint_k=joints.joint_stiffness(model.bending_stiffness, model.h),
        locked=model.lock_angle is not None and method == "moreau",
        lock=math.pi if model.lock_angle is None else model.lock_angle,
        lock_k=0.0 if model.lock_angle is None or method == "moreau" else joints.lock_stiffness(
            model.bending_stiffness, model.mass_per_length, model.h, dt),
    )


def _allocate(model: ChainModel, method: str) -> D.Data:
    locks = D.LOCK_CAPACITY if model.lock_angle is not None and method == "moreau" else 0
    return D.allocate(model.n_links, len(model.discs), int(_capacities(model).sum()), locks)


def _inputs(model: ChainModel, state: ChainState, times: np.ndarray) -> D.Inputs:
    """The drive and the discs sampled at the step times."""
    drive = np.zeros((1, 2))
    if model.drive is not None:
        i, traj = model.drive
        drive = path("the drive trajectory", traj, times)
        gap = float(np.hypot(*(drive[0] - state.x[i])))
        if gap > 1e-9 * model.length:
            raise ChainError(f"the drive trajectory starts {gap:.3g} away from node {i}: it would teleport it")
    nd = len(model.discs)
    centres = np.zeros((nd, times.size, 2))
    present = np.zeros((nd, times.size), dtype=np.bool_)
    for j, d in enumerate(model.discs):
        centres[j] = path(f"disc {j} center", d.center, times)
        present[j] = (times >= d.t_on) & (times < d.t_off)
    return D.Inputs(drive=drive, disc_c=centres, disc_on=present)


def _failure(model: ChainModel, kmodel: D.Model, status: int, detail: int) -> str:
    """Why a step failed, and what would help."""
    if status == D.LINK_CONTACTS_FULL:
        return (f"disc {detail} touched more links in their interior at once than its link contacts hold "
                f"({kmodel.disc_capacity[detail]}: a chain wrapped once around it, tangent to it, and "
                f"{D.EXTRA_LINK_CONTACTS} more): the chain is heaped on the disc; a smaller dt does not help, "
                "contact='nodes' has no such limit")
    if status == D.LOCKS_FULL:
        return (f"more than {D.LOCK_CAPACITY} joints were at or about to reach the lock angle at once (the "
                "lock's constraints hold that many): a chain heaped or wound at its lock; a smaller dt may help")
    return f"{STATUS[-status]}; try a smaller dt"


def _run(model: ChainModel, kmodel: D.Model, data: D.Data, run, state: ChainState, n_steps: int, dt: float,
         method: str, record_every: int) -> ChainResult:
    """``n_steps`` steps of ``dt`` from ``state`` (the steps are a whole number of records)."""
    n = model.n_links
    t0 = state.t
    inputs = _inputs(model, state, t0 + np.arange(n_steps + 1) * dt)
    n_rec = n_steps // record_every
    rec = D.Records(x=np.empty((n_rec, n + 1, 2)), v=np.empty((n_rec, n + 1, 2)), tension=np.empty((n_rec, n)),
                    impulse=np.zeros((n_rec, n + 1)), loss=np.zeros(n_rec), iters=np.ones(n_rec, dtype=np.int64))
    data.x[:] = state.x
    data.v[:] = state.v
    _moreau.reset(data)
    run(kmodel, inputs, data, rec, dt, 0, record_every)  # compiles the kernel, or loads it from numba's cache
    start = time.perf_counter()
    status, step, detail = run(kmodel, inputs, data, rec, dt, n_steps, record_every)
    wall = time.perf_counter() - start
    message = "ok"
    if status != D.OK:
        message = f"step {step} (t = {t0 + step * dt:.6g}) failed: {_failure(model, kmodel, status, detail)}"
        n_rec = step // record_every  # the records before the failed step
        rec = D.Records(*(a[:n_rec] for a in rec))
    t = t0 + (np.arange(1, n_rec + 1) * record_every) * dt
    final = ChainState(rec.x[-1], rec.v[-1], float(t[-1])) if n_rec else state
    ke, pe = model.energies(rec.x, rec.v)
    je = (joint_energy(rec.x, kmodel.joint_k, kmodel.lock, kmodel.lock_k) if model.has_joints
          else np.zeros(n_rec))
    ell = np.hypot(rec.x[:, 1:, 0] - rec.x[:, :-1, 0], rec.x[:, 1:, 1] - rec.x[:, :-1, 1])
    dev = (ell - model.h) / model.length
    err = np.maximum(dev, 0.0) if model.links == "string" else np.abs(dev)
    return ChainResult(
        t=t,
        x=rec.x,
        v=rec.v,
        tension=rec.tension,
        contact_impulse=rec.impulse,
        kinetic_energy=ke,
        potential_energy=pe,
        joint_energy=je,
        impact_loss=rec.loss,
        length_error=err.max(axis=1, initial=0.0),
        success=status == D.OK,
        status=-int(status),
        active_set_iterations=rec.iters,
        message=message,
        steps=n_steps if status == D.OK else int(step),
        wall_time_s=wall,
        method=method,
        ns_per_link_step=wall / n_steps / n * 1e9,
        final_state=final,
    )
