"""The discrete folded chain in MuJoCo, the simulator a user would otherwise pick, beside this engine.

The same chain: N point masses (mu L/N, half at the free end) at the ends of N rigid links of
length L/N joined by hinges, the first hinge pinned at the origin, released from the folded start
of :func:`replicate.chain_scenes.folded_discrete.folded_positions`, gravity g, no contact.  Each link is a
MuJoCo body whose mass sits at its far end (a point mass: a negligible inertia), so the two
engines integrate the same equations; MuJoCo in joint coordinates (Euler or RK4), this engine in
node coordinates with link constraints (RATTLE, Moreau-Jean).  Units L = g = mu = 1.
"""

from __future__ import annotations

import math
import time

import numpy as np

from replicate.chain_scenes import folded_discrete
from replicate.infra.validate import count, positive

INTEGRATORS = ("Euler", "RK4", "implicitfast")


class PeerError(ValueError):
    """A parameter of the comparison that MuJoCo cannot take."""


def mujoco_model_xml(n_links: int, dt: float, integrator: str) -> str:
    """MJCF of the hinge chain (energy computed by MuJoCo, contact off)."""
    h, m = 1.0 / n_links, 1.0 / n_links
    opened, closed = [], []
    for k in range(n_links):
        mass = m / 2 if k == n_links - 1 else m
        pos = "0 0 0" if k == 0 else f"0 0 {-h!r}"
        opened.append(
            f'<body name="b{k}" pos="{pos}"><joint type="hinge" axis="0 1 0"/>'
            f'<inertial pos="0 0 {-h!r}" mass="{mass!r}" diaginertia="1e-12 1e-12 1e-12"/>'
        )
        closed.append("</body>")
    tip = f'<site name="tip" pos="0 0 {-h!r}"/>'
    return (
        f'<mujoco><option timestep="{dt!r}" gravity="0 0 -1" integrator="{integrator}">'
        '<flag contact="disable" energy="enable"/></option>'
        f"<worldbody>{''.join(opened)}{tip}{''.join(closed)}</worldbody></mujoco>"
    )


def mujoco_fall(n_links: int, dt: float, integrator: str = "RK4", gap: float = 0.01) -> dict:
    """Release the folded chain in MuJoCo and time the free end's fall through 0.9 L."""
    import mujoco  # the `peers` extra

    # MuJoCo's warnings go to the rule's log, not to a MUJOCO_LOG.TXT in the working directory
    mujoco.set_mju_user_warning(lambda message: print(f"MuJoCo: {message}"))

    n = count("n_links", n_links, 2, PeerError)
    dt = positive("dt", dt, PeerError)
    if integrator not in INTEGRATORS:
        raise PeerError(f"integrator must be one of {INTEGRATORS}, got {integrator!r}")
    model = mujoco.MjModel.from_xml_string(mujoco_model_xml(n, dt, integrator))
    data = mujoco.MjData(model)
    x = folded_discrete.folded_positions(n, gap)
    d = np.diff(x, axis=0)
    angle = -np.arctan2(d[:, 0], -d[:, 1])  # each link's angle from hanging straight down
    data.qpos[:] = np.concatenate([[angle[0]], np.diff(angle)])  # hinges hold relative angles
    mujoco.mj_forward(model, data)
    tip0 = data.site_xpos[0].copy()
    if not np.allclose(tip0[[0, 2]], x[-1], atol=1e-9):
        raise PeerError("the MuJoCo chain does not start where this engine's does")
    e0, pe0 = float(data.energy.sum()), float(data.energy[0])
    steps = math.ceil(1.2 * math.sqrt(2.0) / dt)
    prev_t, prev_drop, t09, ok = 0.0, 0.0, None, True
    bad = data.warning[int(mujoco.mjtWarning.mjWARN_BADQACC)]
    start = time.perf_counter()
    for i in range(steps):  # noqa: B007 (the step count is read after the loop)
        mujoco.mj_step(model, data)
        drop = tip0[2] - data.site_xpos[0][2]
        if bad.number or not math.isfinite(drop):  # MuJoCo resets an unstable state and goes on
            ok = False
            break
        if drop >= folded_discrete.DROP:
            t09 = prev_t + (folded_discrete.DROP - prev_drop) * (data.time - prev_t) / (drop - prev_drop)
            break
        prev_t, prev_drop = data.time, drop
    wall = time.perf_counter() - start
    released = pe0 - float(data.energy[0])  # the potential energy released so far
    return {
        "engine": "mujoco",
        "scheme": integrator,
        "N": n,
        "dt": dt,
        "steps": i + 1,
        "us_per_step": wall / (i + 1) * 1e6,
        "wall_time_s": wall,
        "t09_over_freefall": None if t09 is None else t09 / folded_discrete.FREEFALL_09,
        "link_error_max": 0.0,  # joint coordinates: the links cannot stretch
        "energy_drift": (float(data.energy.sum()) - e0) / max(abs(released), 1e-300) if ok else None,
        "success": ok and t09 is not None,
        "message": "ok" if ok and t09 is not None else (
            f"unstable at step {i + 1} (t = {(i + 1) * dt:.4g}; MuJoCo's bad-acceleration warning)" if not ok
            else f"the tip never fell {folded_discrete.DROP} L"),
    }


def engine_fall(n_links: int, dt: float, scheme: str = "rattle", gap: float = 0.01) -> dict:
    """The same release with this engine (``replicate.chain_scenes.folded_discrete.fall``), timed the same way."""
    r = folded_discrete.fall(n_links, gap, dt, scheme)
    return {
        "engine": "replicate",
        "scheme": scheme,
        "N": n_links,
        "dt": dt,
        "steps": r.steps,
        "us_per_step": r.wall_time_s / max(r.steps, 1) * 1e6,
        "wall_time_s": r.wall_time_s,
        "t09_over_freefall": r.t09_over_freefall,
        "link_error_max": r.length_error,
        "energy_drift": None if r.energy_lost_at_09 is None else -r.energy_lost_at_09,
        "success": r.success,
        "message": r.message,
    }
