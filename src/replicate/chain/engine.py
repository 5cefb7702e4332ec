"""Stepping a :class:`~replicate.chain.model.ChainModel` from a state: :func:`simulate`.

``method="moreau"``: Moreau-Jean impulse time stepping (exact links, active-set contacts,
projection back onto the links after every step; first order, dissipative at impacts);
``method="rattle"``: RATTLE (rigid links; second order): symplectic with pinned ends only, and
with a drive, loads and an inelastic floor held by a position-level active set (second order
while the contacts do not change; a landing is an inelastic impact).
The stepping loops are compiled (numba, :mod:`._kernels`): Python is not in the hot path.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
from scipy.optimize import OptimizeResult

from ..validate import count
from . import _kernels as K
from .model import ChainError, ChainModel, ChainState, _finite, _positive, path

_STATUS = {
    K.ACTIVE_SET_FAILED: "the contact/slack active set did not settle",
    K.PROJECTION_FAILED: "the projection onto the links did not converge",
    K.NONFINITE: "the state became non-finite",
}

RECORDED = ("t", "x", "v", "tension", "contact_impulse", "kinetic_energy", "potential_energy", "impact_loss",
            "length_error", "active_set_iterations")


class ChainResult(OptimizeResult):
    """Result of :func:`simulate` (scipy ``OdeResult`` style).

    Arrays at the recorded times ``t``: ``x``, ``v`` (n_rec, N+1, 2), ``tension`` (n_rec, N),
    ``contact_impulse`` (n_rec, N+1, impulse since the previous record), ``kinetic_energy``,
    ``potential_energy``, ``impact_loss`` (energy removed by impulses so far; RATTLE: by landings
    on the floor, from each landing step's energy balance), ``length_error`` (worst link-length
    error over L), ``active_set_iterations`` (most in any
    step since the previous record).  ``final_state``: the state at the last record (the start
    if none), from which a run continues only when it is passed back explicitly.  Scalars:
    ``success``, ``message``, ``steps``, ``substepped_pieces``, ``wall_time_s``,
    ``ns_per_link_step``.
    """


def _kept(r: ChainResult, keep) -> ChainResult:
    """A piece's result reduced to its times, link errors and what ``keep`` returns, all copies."""
    arrays = {"t": r.t, "length_error": r.length_error, **keep(r)}
    out = ChainResult({key: np.array(v, copy=True) for key, v in arrays.items()})
    out.update(success=r.success, message=r.message, steps=r.steps, wall_time_s=r.wall_time_s,
               final_state=r.final_state)
    return out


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
    from ``result.final_state``.

    A step that fails does not lose the run: with ``max_halvings`` > 0 the run goes in pieces of
    ``piece_steps`` steps and a piece that fails is redone from its start with dt/2, dt/4, ... (at
    most ``max_halvings`` times; ``substepped_pieces`` counts them).  If it still fails, or with
    ``max_halvings`` = 0, the result holds every record before the failed step, ``success`` is
    False and ``message`` says which step failed and why (scipy's convention).  Bad input raises
    :class:`ChainError` at once.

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
    if max_halvings == 0 and keep is None:
        r = _run(model, state, t_end, dt, method, record_every)
        r.substepped_pieces = 0
        return r
    piece_steps = count("piece_steps", piece_steps, 1, ChainError)
    dt = _positive("time step dt", dt)
    n_steps = round(_positive("end time", t_end) / dt)
    record_every = count("record_every", record_every, 1, ChainError)
    piece = max(record_every, piece_steps // record_every * record_every)
    parts, done, substepped, current = [], 0, 0, state
    while done < n_steps:
        k = min(piece, n_steps - done)
        if k % record_every:
            raise ChainError(f"the run of {n_steps} steps is not a whole number of records of {record_every}")
        start = ChainState(current.x, current.v, state.t + done * dt)
        for halving in range(max_halvings + 1):
            m = 2**halving
            r = _run(model, start, k * dt, dt / m, method, record_every * m)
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
    return _joined(model, parts, method, substepped, kept)


def _joined(model, parts: list[ChainResult], method: str, substepped: int, keys) -> ChainResult:
    out = ChainResult({key: np.concatenate([p[key] for p in parts]) for key in keys})
    wall = sum(p.wall_time_s for p in parts)
    steps = sum(p.steps for p in parts)
    out.update(
        success=parts[-1].success,
        message=parts[-1].message if not parts[-1].success else "ok",
        steps=steps,
        wall_time_s=wall,
        method=method,
        ns_per_link_step=wall / max(steps, 1) / model.n_links * 1e9,
        substepped_pieces=substepped,
        final_state=parts[-1].final_state,
    )
    return out


def _obstacles(model: ChainModel, times: np.ndarray):
    nobs = len(model.discs)
    centres = np.zeros((nobs, times.size, 2))
    present = np.zeros((nobs, times.size), dtype=np.bool_)
    for j, d in enumerate(model.discs):
        centres[j] = path(f"disc {j} center", d.center, times)
        present[j] = (times >= d.t_on) & (times < d.t_off)
    links = np.array([d.contact == "links" for d in model.discs], dtype=np.bool_)
    return centres, np.array([d.radius for d in model.discs], dtype=float), present, links


def _kernel(model: ChainModel, method: str, x, v, kmodel, run, records) -> Callable[[int], tuple[int, int]]:
    """The stepping loop for ``method`` on ``model``, as a function of the number of steps."""
    dt, record_every = run
    if method == "rattle":
        if model.links != "rigid" or model.discs or (model.floor and model.floor.restitution > 0):
            raise ChainError("RATTLE takes rigid links, pins, a drive, loads and an inelastic floor; no discs")
        return lambda steps: K.rattle_run(x, v, kmodel, (dt, steps, record_every), records)
    if method == "moreau":
        return lambda steps: K.moreau_run(x, v, kmodel, (dt, steps, record_every), records)
    raise ChainError(f"method must be 'moreau' or 'rattle', got {method!r}")


def _run(model: ChainModel, state: ChainState, t_end, dt, method, record_every) -> ChainResult:
    dt = _positive("time step dt", dt)
    t_end = _positive("end time", t_end)
    n_steps = round(t_end / dt)
    if n_steps < 1 or abs(n_steps * dt - t_end) > 1e-9 * t_end:
        raise ChainError(f"t_end = {t_end} must be a whole number of steps dt = {dt}")
    record_every = count("record_every", record_every, 1, ChainError)
    if record_every > n_steps:
        raise ChainError(f"record_every = {record_every} exceeds the {n_steps} steps: nothing would be recorded")
    n = model.n_links
    minv = model.inverse_masses()
    t0 = _finite("start time t0", state.t)
    times = t0 + np.arange(n_steps + 1) * dt
    drive_index, drive_pos = -1, np.zeros((1, 2))
    if model.drive is not None:
        drive_index, traj = model.drive
        drive_pos = path("the drive trajectory", traj, times)
        gap = float(np.hypot(*(drive_pos[0] - state.x[drive_index])))
        if gap > 1e-9 * model.length:
            raise ChainError(f"the drive trajectory starts {gap:.3g} away from node {drive_index}: "
                             "it would teleport it")
    n_rec = n_steps // record_every
    x, v = state.x.copy(), state.v.copy()
    rec_x = np.empty((n_rec, n + 1, 2))
    rec_v = np.empty_like(rec_x)
    rec_t = np.empty((n_rec, n))
    rec_imp = np.zeros((n_rec, n + 1))
    rec_loss = np.zeros(n_rec)
    rec_iters = np.ones(n_rec, dtype=np.int64)
    start = time.perf_counter()
    load = np.zeros((n + 1, 2))
    for i, f in model.loads:
        load[i] += f
    floor = (True, model.floor.height, model.floor.restitution) if model.floor else (False, 0.0, 0.0)
    kmodel = (minv, model.mass, model.h, model.gravity, model.links == "string", floor, drive_index, drive_pos,
              _obstacles(model, times), load)
    records = (rec_x, rec_v, rec_t, rec_imp, rec_loss, rec_iters)
    kernel = _kernel(model, method, x, v, kmodel, (dt, record_every), records)
    warm = time.perf_counter()
    kernel(0)  # compiles the kernel, or loads it from numba's cache: not the run's cost
    start += time.perf_counter() - warm
    status, step = kernel(n_steps)
    wall = time.perf_counter() - start
    message = "ok"
    if status != K.OK:
        message = f"step {step} (t = {t0 + step * dt:.6g}) failed: {_STATUS[status]}; try a smaller dt"
        n_rec = step // record_every  # the records before the failed step
        rec_x, rec_v, rec_t = rec_x[:n_rec], rec_v[:n_rec], rec_t[:n_rec]
        rec_imp, rec_loss, rec_iters = rec_imp[:n_rec], rec_loss[:n_rec], rec_iters[:n_rec]
    t = t0 + (np.arange(1, n_rec + 1) * record_every) * dt
    final = ChainState(rec_x[-1], rec_v[-1], float(t[-1])) if n_rec else state
    ke, pe = model.energies(rec_x, rec_v)
    ell = np.hypot(rec_x[:, 1:, 0] - rec_x[:, :-1, 0], rec_x[:, 1:, 1] - rec_x[:, :-1, 1])
    dev = (ell - model.h) / model.length
    err = np.maximum(dev, 0.0) if model.links == "string" else np.abs(dev)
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
        ns_per_link_step=wall / n_steps / n * 1e9,
        final_state=final,
    )
