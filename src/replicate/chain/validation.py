"""Validation of the discrete chain against exact answers, with measured orders of convergence.

1. Small oscillations of a hanging chain: the discrete linear modes (a tridiagonal eigenproblem)
   tend to the continuum ones, omega_n = (j_0,n / 2) sqrt(g/L) with j_0,n the zeros of J0; the
   simulated frequency tends to the discrete one as dt -> 0.
2. A straight vertical chain falling onto the floor: the part still falling is in free fall and
   the floor force tends to 3 times the weight already landed (cumulative impulse mu g^2 t^3 / 2).
3. The conservative variant (RATTLE): energy drift of a swinging chain and link-length error.
4. Floor and a driven end: a chain lifted at constant speed U from a heap on the floor needs the
   force mu U^2 + mu g U t (cumulative impulse mu U^2 t + mu g U t^2/2); a chain pulled along the
   floor at constant speed stays straight with zero tension.
"""

from __future__ import annotations

import math

import numpy as np

from replicate.numerics.refinement import Series, order, study, sweep_of

from . import ChainError, ChainModel, ChainState, simulate


def run_in_pieces(model: ChainModel, state: ChainState, n_steps: int, dt: float, keep, method: str = "moreau") -> dict:
    """Step ``model`` from ``state`` for ``n_steps``, keeping per step only the times and what
    ``keep(result)`` returns (``simulate(keep=...)``), with the worst length error and the wall
    time.  A validation run must run to the end: a failure is an error, not a value."""
    r = simulate(model, state, n_steps * dt, dt, method=method, keep=keep)
    if not r.success:
        raise ChainError(r.message)
    return {**r, "length_error": float(r.length_error.max(initial=0.0)), "wall_time_s": r.wall_time_s}


# ------------------------------------------------------------------------------------------
# 1. hanging chain (scipy's linalg and special imported here: the other studies never load them)
# ------------------------------------------------------------------------------------------
def continuum_frequencies(n_modes: int, length=1.0, gravity=1.0) -> np.ndarray:
    from scipy.special import jn_zeros

    return jn_zeros(0, n_modes) / 2.0 * math.sqrt(gravity / length)


def discrete_modes(n_links: int, n_modes: int, length=1.0, gravity=1.0):
    """Linear transverse modes of the lumped chain pinned at its top: frequencies and shapes u_i."""
    from scipy.linalg import eigh_tridiagonal

    c = ChainModel(n_links, length, 1.0, gravity)
    h, m = c.h, c.mass[1:]  # nodes 1..N move
    T = gravity * np.cumsum(m[::-1])[::-1]  # tension of link k (k = 0..N-1) carries the mass below
    # m_i u_i'' = T_i (u_{i+1} - u_i)/h - T_{i-1} (u_i - u_{i-1})/h, i = 1..N, u_0 = 0, T_N = 0
    Tp = np.append(T[1:], 0.0)
    kd = (T + Tp) / h
    ko = -T[1:] / h
    s = 1.0 / np.sqrt(m)
    w2, vec = eigh_tridiagonal(kd * s * s, ko * s[:-1] * s[1:], select="i", select_range=(0, n_modes - 1))
    return np.sqrt(w2), vec * s[:, None]


def _chain_from_shape(c: ChainModel, u: np.ndarray, amplitude: float) -> np.ndarray:
    """Exact-length positions from a small transverse shape u (nodes 1..N), hanging down."""
    u = np.concatenate([[0.0], u / np.max(np.abs(u)) * amplitude * c.length])
    phi = np.arcsin(np.clip(np.diff(u) / c.h, -1, 1))
    steps = c.h * np.column_stack([np.sin(phi), -np.cos(phi)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def measured_frequency(t, signal) -> float:
    """Frequency from the mean spacing of interpolated upward zero crossings."""
    s = np.asarray(signal)
    idx = np.where((s[:-1] < 0) & (s[1:] >= 0))[0]
    if idx.size < 3:
        raise ValueError("fewer than three periods recorded")
    tc = t[idx] - s[idx] * (t[idx + 1] - t[idx]) / (s[idx + 1] - s[idx])
    return 2.0 * math.pi / float(np.mean(np.diff(tc)))


def simulate_mode(
    n_links: int,
    dt: float,
    mode: int = 0,
    method: str = "rattle",
    periods: float = 4.0,
    amplitude: float = 1e-4,
) -> dict:
    w, shapes = discrete_modes(n_links, mode + 1)
    c = ChainModel(n_links, links="rigid" if method == "rattle" else "string").with_pin(0)
    x0 = _chain_from_shape(c, shapes[:, mode], amplitude)
    s0 = c.state(x0)
    t_end = periods * 2 * math.pi / w[mode]
    steps = math.ceil(t_end / dt)
    r = run_in_pieces(c, s0, steps, dt, lambda r: {"bottom_x": r.x[:, -1, 0]}, method=method)
    t = np.concatenate([[0.0], r["t"]])
    xs = np.concatenate([[x0[-1, 0]], r["bottom_x"]])
    # signal: horizontal position of the lowest node; it starts at a maximum
    return {
        "omega_sim": measured_frequency(t, xs),
        "omega_discrete": float(w[mode]),
        "length_error": r["length_error"],
        "wall_time_s": r["wall_time_s"],
        "steps": steps,
    }


def hanging_chain(p: dict) -> dict:
    amp = p["mode_amplitude"]
    rows_n, rows_dt = [], []
    cont = continuum_frequencies(p["modes"])
    for N in p["n_values"]:
        w, _ = discrete_modes(N, p["modes"])
        for k in range(p["modes"]):
            rows_n.append(
                {
                    "n_links": N,
                    "mode": k + 1,
                    "omega_discrete": float(w[k]),
                    "omega_continuum": float(cont[k]),
                    "rel_error": float(abs(w[k] - cont[k]) / cont[k]),
                }
            )
    for method in ("rattle", "moreau"):
        for dt in p["dt_values"]:
            s = simulate_mode(p["n_sim"], dt, 0, method, amplitude=amp)
            rows_dt.append(
                {
                    "method": method,
                    "dt": dt,
                    **s,
                    "rel_error": abs(s["omega_sim"] - s["omega_discrete"]) / s["omega_discrete"],
                }
            )
    orders_n = {
        k + 1: order(
            [r["n_links"] for r in rows_n if r["mode"] == k + 1],
            [r["rel_error"] for r in rows_n if r["mode"] == k + 1],
        )
        for k in range(p["modes"])
    }
    orders_dt = {
        m: order(
            [r["dt"] for r in rows_dt if r["method"] == m],
            [r["rel_error"] for r in rows_dt if r["method"] == m],
        )
        for m in ("rattle", "moreau")
    }
    return {"by_n": rows_n, "by_dt": rows_dt, "order_in_n": orders_n, "order_in_dt": orders_dt}


# ------------------------------------------------------------------------------------------
# 2. vertical chain falling onto the floor
# ------------------------------------------------------------------------------------------
def falling_onto_floor(n_links: int, dt: float, fraction: float = 0.8) -> dict:
    """Chain standing vertically on the floor, released from rest (string links, e = 0)."""
    c = ChainModel(n_links).with_floor()
    s0 = c.straight((0.0, 0.0), math.pi / 2)
    # end half-way between two landings (node i lands at sqrt(2 i h / g)), near the fraction asked
    k = round(fraction**2 * n_links)
    steps = round(math.sqrt(2.0 * (k + 0.5) * c.h) / dt)
    r = run_in_pieces(c, s0, steps, dt, lambda r: {"impulse": r.contact_impulse.sum(axis=1), "top": r.x[:, -1, 1]})
    t = r["t"]
    J = np.cumsum(r["impulse"])
    J_exact = 0.5 * t**3  # mu g^2 t^3 / 2
    # the discrete chain exactly: node i lands at sqrt(2 i h / g) and from then on has received
    # the impulse m_i g t (its landing momentum plus its weight since)
    heights = np.arange(n_links + 1) * c.h
    J_discrete_end = t[-1] * c.mass[heights <= 0.5 * t[-1] ** 2].sum()
    top = r["top"]
    top_exact = 1.0 - 0.5 * t**2
    T = t[-1]
    late = t >= 0.5 * T
    # mean floor force over [T/2, T] over the mean landed weight there: 3 for the continuum
    i0 = int(np.argmax(late))
    landed_weight = (T**3 - t[i0] ** 3) / 6.0  # int mu g (g t^2 / 2) dt
    ratio = (J[-1] - J[i0]) / landed_weight
    # the floor force over the landed weight, averaged over windows of 1/20 of the run (figure)
    w = max(1, steps // 20)
    Jw, tw = J[w - 1 :: w], t[w - 1 :: w]
    tm = 0.5 * (tw[1:] + tw[:-1])
    series = np.diff(Jw) / np.diff(tw) / (0.5 * tm**2)
    return {
        "n_links": n_links,
        "dt": dt,
        "impulse_rel_error": float(np.max(np.abs(J - J_exact)[late]) / J_exact[-1]),
        "impulse_error_vs_discrete": float(abs(J[-1] - J_discrete_end) / J_exact[-1]),
        "top_free_fall_error": float(np.max(np.abs(top - top_exact))),
        "force_ratio": float(ratio),
        "force_ratio_error": float(abs(ratio - 3.0) / 3.0),
        "force_ratio_series": series.tolist(),
        "force_times": tm.tolist(),
        "length_error": r["length_error"],
        "wall_time_s": r["wall_time_s"],
    }


def falling(p: dict) -> dict:
    """The N series at ``dt_fixed`` and the dt series at ``n_fixed`` (``refinement.sweep_of``):
    orders against the exact answers, and the force ratio extrapolated in N (every extrapolate
    Richardson gives: its order is reported beside it)."""
    sweep, fr = sweep_of(p), p["fraction"]
    by_n = [falling_onto_floor(r["N"], r["dt"], fr) for r in sweep.series("N")]
    by_dt = [falling_onto_floor(r["N"], r["dt"], fr) for r in sweep.series("dt")]
    ns, dts = [r["n_links"] for r in by_n], [r["dt"] for r in by_dt]
    force = study(Series("N", ns, [r["force_ratio"] for r in by_n]), gate=None)
    return {
        "by_n": by_n,
        "by_dt": by_dt,
        "order_in_n": order(ns, [r["impulse_rel_error"] for r in by_n]),
        "order_in_n_force_ratio": order(ns, [r["force_ratio_error"] for r in by_n]),
        "order_in_dt": order(dts, [r["top_free_fall_error"] for r in by_dt]),
        "force_ratio_richardson": {"value": force.extrapolated, "order": force.order,
                                   "error_estimate": force.extrapolation_error},
    }


# ------------------------------------------------------------------------------------------
# 3. energy of the conservative variant
# ------------------------------------------------------------------------------------------
def swinging_energy(n_links: int, dt: float, n_steps: int, angle: float = -math.pi / 6) -> dict:
    c = ChainModel(n_links, links="rigid").with_pin(0)
    s0 = c.straight((0.0, 0.0), angle)
    ke0, pe0 = c.energies(s0.x, s0.v)
    E0 = ke0 + pe0
    r = simulate(c, s0, n_steps * dt, dt, method="rattle", record_every=max(1, n_steps // 2000))
    E = r.kinetic_energy + r.potential_energy
    dev = (E - E0) / abs(E0)
    half = len(dev) // 2
    return {
        "n_links": n_links,
        "dt": dt,
        "steps": n_steps,
        "max_rel_energy_error": float(np.max(np.abs(dev))),
        "drift": float(abs(np.mean(dev[half:]) - np.mean(dev[:half]))),
        "length_error": float(r.length_error.max()),
        "wall_time_s": r.wall_time_s,
        "t": r.t.tolist(),
        "rel_energy_error": dev.tolist(),
    }


def energy(p: dict) -> dict:
    ang = math.radians(p["angle_deg"])
    main = swinging_energy(p["n_links"], p["dt"], p["n_steps"], ang)
    by_dt = [swinging_energy(p["n_links"], dt, round(p["t_order"] / dt), ang) for dt in p["dt_values"]]
    for r in by_dt:
        del r["t"], r["rel_energy_error"]
    return {
        "run": main,
        "by_dt": by_dt,
        "order_in_dt": order([r["dt"] for r in by_dt], [r["max_rel_energy_error"] for r in by_dt]),
    }


# ------------------------------------------------------------------------------------------
# 4. floor and driven end
# ------------------------------------------------------------------------------------------
def heap_lift(n_links: int, dt: float, speed: float = 1.0, fraction: float = 0.8) -> dict:
    """Lift a chain from a heap at one point of the floor by one end at constant speed."""
    c = ChainModel(n_links).with_floor().with_drive(lambda t: np.column_stack([np.zeros_like(t), speed * t]), end=0)
    s0 = c.state(np.zeros((n_links + 1, 2)))
    # end half-way between two jerks (node k is jerked at k h / U), near the fraction asked
    steps = round((round(fraction * n_links) + 0.5) * c.h / speed / dt)
    r = run_in_pieces(c, s0, steps, dt, lambda r: {"first_link_tension": r.tension[:, 0]})
    I_num = np.cumsum(r["first_link_tension"]) * dt  # impulse delivered through the first link
    t = r["t"]
    I_exact = speed**2 * t + 0.5 * speed * t**2  # mu U^2 t + mu g U t^2 / 2
    # the discrete chain exactly: node k is jerked to speed U at t_k = k h / U, then carried
    tk = np.arange(1, n_links + 1) * c.h / speed
    mk = c.mass[1:]
    T = t[-1]
    up = tk <= T + 1e-12
    I_discrete = float(np.sum(mk[up] * (speed + (T - tk[up]))))
    return {
        "n_links": n_links,
        "dt": dt,
        "impulse_rel_error": float(abs(I_num[-1] - I_exact[-1]) / I_exact[-1]),
        "impulse_error_vs_discrete": float(abs(I_num[-1] - I_discrete) / I_exact[-1]),
        "length_error": r["length_error"],
        "wall_time_s": r["wall_time_s"],
    }


def pulled_along_floor(n_links: int, dt: float, speed: float = 2.0, t_end: float = 1.0) -> dict:
    c = ChainModel(n_links).with_floor().with_drive(lambda t: np.column_stack([-speed * t, np.zeros_like(t)]), end=0)
    r = simulate(c, c.straight((0.0, 0.0), 0.0, speed=(-speed, 0.0)), t_end, dt,
                 record_every=max(1, round(t_end / dt) // 100))
    straight = float(np.max(np.abs(r.x[:, :, 1])))
    return {
        "n_links": n_links,
        "dt": dt,
        "max_tension": float(np.max(np.abs(r.tension))),
        "max_height": straight,
        "speed_error": float(np.max(np.abs(r.v[:, :, 0] + speed))),
        "length_error": float(r.length_error.max()),
    }


def driven(p: dict) -> dict:
    """The heap lifted, the N series at ``dt_fixed`` and the dt series at ``n_fixed``
    (``refinement.sweep_of``), with their orders; and the chain pulled along the floor."""
    sweep, U = sweep_of(p), p["lift_speed"]
    by_n = [heap_lift(r["N"], r["dt"], U) for r in sweep.series("N")]
    by_dt = [heap_lift(r["N"], r["dt"], U) for r in sweep.series("dt")]
    return {
        "heap_by_n": by_n,
        "heap_by_dt": by_dt,
        "order_in_n": order([r["n_links"] for r in by_n], [r["impulse_rel_error"] for r in by_n]),
        "order_in_dt": order([r["dt"] for r in by_dt], [r["impulse_error_vs_discrete"] for r in by_dt]),
        "pulled": pulled_along_floor(p["n_fixed"], p["dt_fixed"], p["pull_speed"]),
    }


# ------------------------------------------------------------------------------------------
def cost_per_step(n_links: int, floor: bool, steps: int, repeats: int = 3) -> float:
    """Best wall time per step (s): a chain resting on the floor (every node in contact), or
    hanging from a pin and swinging (no floor, no contact work)."""
    best = math.inf
    for _ in range(repeats):
        if floor:
            c = ChainModel(n_links).with_floor()
            s0 = c.straight((0.0, 0.0), 0.0)
        else:
            c = ChainModel(n_links).with_pin(0)
            s0 = c.straight((0.0, 0.0), -math.pi / 2 + 0.3)
        r = simulate(c, s0, steps * 1e-4, 1e-4, record_every=steps)
        best = min(best, r.wall_time_s / steps)
    return best


# ------------------------------------------------------------------------------------------
# 5. a smooth pick-up: second order with contacts
# ------------------------------------------------------------------------------------------
def _lift(t, ramp: float, speed: float):
    """The lifted end's path: straight up, its speed rising smoothly to ``speed`` over ``ramp``."""
    t = np.asarray(t, float)
    u = np.clip(t / ramp, 0.0, 1.0)
    y = np.where(t < ramp, ramp * (u**3 - 0.5 * u**4), 0.5 * ramp + (t - ramp)) * speed
    return np.column_stack([np.zeros_like(t), y])


def pickup_run(n_links: int, dt: float, method: str, t_end: float, speed: float = 1.0, ramp: float = 0.5) -> dict:
    """A straight chain (rigid links) lying on the floor, lifted by one end smoothly: the chain
    slides toward the lift and leaves the floor node by node with no impact.  Returns the free
    end's final position."""
    c = ChainModel(n_links, links="rigid").with_floor().with_drive(lambda t: _lift(t, ramp, speed), end=0)
    s0 = c.state(np.column_stack([np.arange(n_links + 1) * c.h, np.zeros(n_links + 1)]))
    r = run_in_pieces(c, s0, round(t_end / dt), dt, lambda r: {"x_last": r.x[:, -1, 0], "y_last": r.x[:, -1, 1]},
                      method=method)
    return {"n_links": n_links, "dt": dt, "method": method, "tip": [float(r["x_last"][-1]), float(r["y_last"][-1])],
            "wall_time_s": r["wall_time_s"], "length_error": r["length_error"]}


def loaded_pickup_energy(n_links: int, dt: float, method: str, t_end: float, load: float = 0.5) -> dict:
    """A straight chain (rigid links) on the floor, its end pulled up by a constant force ``load``
    (in units of the chain's weight M g): it slides and leaves the floor node by node with no
    impact, so that KE + PE - F.(x0(t) - x0(0)) is conserved exactly (a constant force's work
    needs no quadrature).  Returns the largest deviation over the run, over M g L, and how many
    nodes remain on the floor at the end (the contacts are still changing)."""
    c = ChainModel(n_links, links="rigid").with_floor()
    force = load * float(c.mass.sum()) * c.gravity
    c = c.with_load((0.0, force), end=0)
    s0 = c.state(np.column_stack([np.arange(n_links + 1) * c.h, np.zeros(n_links + 1)]))
    keep = lambda r: {"ke": r.kinetic_energy, "pe": r.potential_energy, "y0": r.x[:, 0, 1]}  # noqa: E731
    r = run_in_pieces(c, s0, round(t_end / dt), dt, keep, method=method)
    ke0, pe0 = c.energies(s0.x, s0.v)
    balance = r["ke"] + r["pe"] - force * (r["y0"] - s0.x[0, 1]) - (ke0 + pe0)
    return {"n_links": n_links, "dt": dt, "method": method, "load": load,
            "max_energy_error": float(np.max(np.abs(balance)) / (float(c.mass.sum()) * c.gravity * c.length)),
            "nodes_on_floor_at_end": int(np.sum(r["final_state"].x[:, 1] <= c.floor.height + 1e-9)),
            "wall_time_s": r["wall_time_s"], "length_error": r["length_error"]}


def pickup(p: dict) -> dict:
    """Order in dt of RATTLE with the floor's active set against Moreau-Jean on the smooth
    pick-up, each against its own run at dt / ``ref_factor``: the stable local order (None where
    the local orders scatter, as the releases of the floor's nodes fall between steps) and the
    least-squares slope over the whole range; and the two schemes against each other at their
    finest dt, an independent check.  Then the energy error with contacts, on the chain picked
    up by a constant force ``p["load"]`` (:func:`loaded_pickup_energy`): its order in dt for
    each scheme, against the exact balance."""
    out = {"by_dt": [], "order_in_dt": {}, "order_fit": {}, "energy_by_dt": [], "energy_order_fit": {}}
    finest = {}
    for method in ("rattle", "moreau"):
        ref = pickup_run(p["n_links"], p["dt_values"][-1] / p["ref_factor"], method, p["t_end"])
        finest[method] = ref
        rows = []
        for dt in p["dt_values"]:
            r = pickup_run(p["n_links"], dt, method, p["t_end"])
            r["tip_error"] = float(np.hypot(*(np.subtract(r["tip"], ref["tip"]))))
            rows.append(r)
        out["by_dt"] += rows
        dts, errs = [r["dt"] for r in rows], [r["tip_error"] for r in rows]
        out["order_in_dt"][method] = order(dts, errs)
        out["order_fit"][method] = float(np.polyfit(np.log(dts), np.log(errs), 1)[0])
        en = [loaded_pickup_energy(p["n_links"], dt, method, p["t_end"], p["load"]) for dt in p["dt_values"]]
        out["energy_by_dt"] += en
        out["energy_order_fit"][method] = float(
            np.polyfit(np.log(p["dt_values"]), np.log([r["max_energy_error"] for r in en]), 1)[0])
    out["rattle_vs_moreau"] = float(np.hypot(*np.subtract(finest["rattle"]["tip"], finest["moreau"]["tip"])))
    for method in ("rattle", "moreau"):
        out[f"{method}_finest_error"] = min(r["tip_error"] for r in out["by_dt"] if r["method"] == method)
        out[f"{method}_finest_energy_error"] = min(
            r["max_energy_error"] for r in out["energy_by_dt"] if r["method"] == method)
    out["energy_load"] = p["load"]
    out["energy_nodes_on_floor_at_end"] = min(r["nodes_on_floor_at_end"] for r in out["energy_by_dt"])
    return out
