"""The folded chain's routes (the ``route`` argument of :func:`solve`): the closed form inverted
in time, and ``solve_ivp`` of `shock_governing_equation` in t or in ln(y0/y); the results scaled
to the units of ``length``, ``gravity`` and ``mass_per_length``."""

from __future__ import annotations

import math
import time

import numpy as np

from replicate.continuum.folded_chain.closed_form import (
    Y0,
    FoldedChainError,
    FoldedChainResult,
    _check_count,
    _check_positive,
    _check_scales,
    _fields,
    _invert_time,
    _state_from_q,
    _time_scale,
    check_f,
    exact_at_falling_length,
    output_falling_lengths,
)
from replicate.infra.validate import numbers


def _first_integral(f, n_output, n_end, y_min, t_eval, **_):
    T = _time_scale(f)
    t = np.linspace(0.0, T, n_output, endpoint=False) if t_eval is None else t_eval
    q, omq = _invert_time(f, t)
    fields = _state_from_q(f, q, omq)
    fields["t"], fields["time_to_end"] = t, T - t  # the requested times, not t(y) recomputed
    y_end = output_falling_lengths(n_end, y_min) if t_eval is None else np.empty(0)
    if y_end.size:
        tail = exact_at_falling_length(f, y_end)
        # keep the uniform-time points before the first end point, then the end points
        keep = fields["falling_length"] > y_end[0]
        fields = {k: np.concatenate([v[keep], tail[k]]) for k, v in fields.items()}
    return fields, T, 0, "closed form and betaincinv with Newton polish"


def _acceleration(f, y, u):
    """s0'' from shock_governing_equation (units l = g = 1, s0' = u >= 0, y = 1 - s0)."""
    return 0.5 + (1.0 - f) * u * u / (2.0 * y)


def _rhs_t(f):
    def rhs(t, s):
        y, u, _ = s
        return [-u, _acceleration(f, y, u), -2.0 * f * u**3]

    return rhs


def _fall_in_t(f, method, rtol, atol, y_stop, route):
    """solve_ivp in t for (y, u, W) from rest until the falling length is y_stop."""
    from scipy.integrate import solve_ivp  # here: the closed form's callers never load scipy.integrate

    sol = solve_ivp(
        _rhs_t(f),
        (0.0, 10.0 * _time_scale(f)),
        [Y0, 0.0, 0.0],
        method=method,
        rtol=rtol,
        atol=atol,
        events=_event_y(y_stop),
        dense_output=True,
    )
    if sol.status != 1:
        raise FoldedChainError(f"{route} ({method}) did not reach y = {y_stop}: {sol.message}")
    return sol


def _event_y(y_stop):
    def ev(t, s):
        return s[0] - y_stop

    ev.terminal, ev.direction = True, -1
    return ev


IVP_Y_STOP = 1e-8  # in t the last stretch is ill-conditioned: stop here and add the tail


def _tail(f: float, y: float, u: float) -> float:
    """Leading-order time from falling length y (speed u) to the end, with u^2 y^(1-f) ~ const:
    tau = 2 y / ((3 - f) u)."""
    return 2.0 * y / ((3.0 - f) * u)


def _ivp(method):
    def route(f, n_output, n_end, y_min, t_eval, rtol, atol, **_):
        y_stop = max(y_min, IVP_Y_STOP)
        sol = _fall_in_t(f, method, rtol, atol, y_stop, "solve_ivp in t")
        t_stop = float(sol.t_events[0][0])
        T = t_stop + _tail(f, y_stop, float(sol.y_events[0][0][1]))
        t_out = np.linspace(0.0, t_stop, n_output) if t_eval is None else t_eval
        if t_out.size and t_out.max() > t_stop:
            raise FoldedChainError(
                f"t_eval reaches {t_out.max():.17g} sqrt(l/g), beyond the last time this route resolves "
                f"({t_stop:.17g}, where the falling length is {y_stop:g} l); use route='first-integral'"
            )
        y, u, W = sol.sol(t_out)
        y = np.maximum(y, y_stop)
        du = _acceleration(f, y, u)
        fields = _fields(f, t_out, T - t_out, y, 1.0 - y, 1.0 - 2.0 * y, u, du, W)
        return fields, T, sol.nfev, sol.message

    return route


def _regularized(method):
    def route(f, n_output, n_end, y_min, t_eval, rtol, atol, **_):
        from scipy.integrate import solve_ivp

        # phase 1: in t from rest until half the falling length has gone
        y_switch = Y0 / 2
        p1 = _fall_in_t(f, method, rtol, atol, y_switch, "regularized route, phase 1")
        t1 = float(p1.t_events[0][0])
        _, u1, W1 = p1.y_events[0][0]
        # phase 2: lambda = ln(y0/y); w = u^2 y^(1-f) is regular as y -> 0
        two_f = 2.0 - f

        def rhs(lam, s):
            w, _, _ = s
            y = Y0 * math.exp(-lam)
            return [
                y**two_f,  # d(u^2 y^(1-f))/dy = -y^(1-f) by shock_governing_equation
                y ** ((3.0 - f) / 2.0) / math.sqrt(w),
                -2.0 * f * w * y**f,
            ]

        lam0, lam_end = math.log(Y0 / y_switch), math.log(Y0 / y_min)
        w1 = u1 * u1 * y_switch ** (1.0 - f)
        p2 = solve_ivp(
            rhs,
            (lam0, lam_end),
            [w1, t1, W1],
            method=method,
            rtol=rtol,
            atol=atol,
            dense_output=True,
        )
        if p2.status != 0:
            raise FoldedChainError(f"regularized route, phase 2 ({method}) failed: {p2.message}")
        w_end, t_at_end, _ = p2.y[:, -1]
        T = t_at_end + _tail(f, y_min, math.sqrt(w_end) * y_min ** ((f - 1.0) / 2.0))
        t_out = np.linspace(0.0, t1, max(2, n_output // 2), endpoint=False)
        y_a, u_a, W_a = p1.sol(t_out)
        lam_out = np.log(
            Y0
            / np.concatenate(
                [
                    np.linspace(y_switch, 1e-2, n_output - t_out.size),
                    output_falling_lengths(n_end, y_min),
                ]
            )
        )
        w_b, t_b, W_b = p2.sol(lam_out)
        y_b = Y0 * np.exp(-lam_out)
        u_b = np.sqrt(w_b) * y_b ** ((f - 1.0) / 2.0)
        t_all = np.concatenate([t_out, t_b])
        y = np.concatenate([y_a, y_b])
        u = np.concatenate([u_a, u_b])
        du = _acceleration(f, y, u)
        fields = _fields(f, t_all, T - t_all, y, 1.0 - y, 1.0 - 2.0 * y, u, du, np.concatenate([W_a, W_b]))
        return fields, T, p1.nfev + p2.nfev, f"{p1.message} / {p2.message}"

    return route


ROUTES = {"first-integral": _first_integral}
IVP_METHODS = ("RK45", "DOP853", "LSODA", "Radau")
for _m in IVP_METHODS:
    ROUTES[f"ivp:{_m}"] = _ivp(_m)
    ROUTES[f"regularized:{_m}"] = _regularized(_m)


def _check_t_eval(t_eval, route: str, fall_time: float) -> np.ndarray:
    if route.startswith("regularized"):
        raise FoldedChainError(f"t_eval is not available on route {route}, which outputs at falling lengths")
    t = numbers("t_eval", t_eval, FoldedChainError)
    if t.ndim != 1 or t.size == 0:
        raise FoldedChainError(f"t_eval must be a non-empty 1-D array, got shape {t.shape}")
    if not np.all((t >= 0) & (t < fall_time)):  # NaN fails too
        raise FoldedChainError(f"every t_eval must lie in [0, T) with fall time T = {fall_time:.17g}, got {t_eval!r}")
    if not np.all(np.diff(t) > 0):
        raise FoldedChainError("t_eval must be strictly increasing: repeated times (such as times closer than "
                               f"the floating-point spacing at {t.max():g} s) would be recorded as one")
    return t


def _scale(fields: dict, length: float, gravity: float, mass_per_length: float) -> dict:
    T, L, V = math.sqrt(length / gravity), length, math.sqrt(gravity * length)
    F, En = mass_per_length * gravity * length, mass_per_length * gravity * length**2
    factor = {
        "t": T,
        "time_to_end": T,
        "s0": L,
        "falling_length": L,
        "tip_drop": L,
        "tip_speed": V,
        "tip_acceleration": gravity,
        "sigma_plus": F,
        "sigma_minus": F,
        "support_force": F,
        "kinetic_energy": En,
        "potential_energy": En,
        "dissipation_rate": En / T,
        "dissipated_energy": En,
        "energy_residual": 1.0,
        "energy_budget_residual": 1.0,
    }
    return {k: v * factor[k] for k, v in fields.items()}


def solve(
    f: float,
    length: float = 1.0,
    gravity: float = 1.0,
    mass_per_length: float = 1.0,
    *,
    route: str = "first-integral",
    n_output: int = 1000,
    n_end: int = 200,
    y_min: float = 1e-12,
    t_eval=None,
    rtol: float = 1e-10,
    atol: float = 1e-13,
) -> FoldedChainResult:
    """Solve the falling folded chain for dissipation parameter ``f`` in [0, 1].

    Returns a :class:`FoldedChainResult` with the history at ``n_output`` uniform times in
    [0, T) (T the fall time), plus ``n_end`` points geometric in the falling length down to
    ``y_min * length`` (set ``n_end=0`` for uniform times only).  ``t_eval`` (seconds, in the
    units of ``res.t``, strictly increasing, each in [0, T)) replaces both on the ``first-integral``
    and ``ivp:`` routes;
    ``res.t`` is then exactly ``t_eval``.  ``rtol`` and ``atol`` apply to the ODE routes
    (100 eps <= rtol <= 1e-3, 1e-30 <= atol <= 1e-3).  ``length``, ``gravity`` and
    ``mass_per_length`` each lie in [1e-50, 1e50]; ``y_min`` in [1e-100, 1e-2).  ``fall_time``
    is the time for the tip to fall the whole length.
    Raises :class:`FoldedChainError`, naming the argument, for an inadmissible input or a
    failed solve.
    """
    f = check_f(f)
    _check_scales(length=length, gravity=gravity, mass_per_length=mass_per_length)
    _check_positive(rtol=rtol, atol=atol)
    if not isinstance(route, str) or route not in ROUTES:
        raise FoldedChainError(f"unknown route {route!r}; choose one of {sorted(ROUTES)}")
    n_output, n_end = _check_count("n_output", n_output, 2), _check_count("n_end", n_end, 0)
    output_falling_lengths(0, y_min)  # checks y_min
    if route != "first-integral" and not (100 * np.finfo(float).eps <= rtol <= 1e-3):
        raise FoldedChainError(f"rtol must lie in [100 eps, 1e-3] for route {route}, got {rtol}")
    if route != "first-integral" and not (1e-30 <= atol <= 1e-3):
        raise FoldedChainError(f"atol must lie in [1e-30, 1e-3] for route {route} (units l, sqrt(g l)), got {atol}")
    if t_eval is not None:
        t_eval = _check_t_eval(t_eval, route, _time_scale(f) * math.sqrt(length / gravity)) / math.sqrt(
            length / gravity
        )
    start = time.perf_counter()
    with np.errstate(over="raise", invalid="raise"):
        try:
            fields, T, nfev, message = ROUTES[route](
                f,
                n_output=n_output,
                n_end=n_end,
                y_min=y_min,
                t_eval=t_eval,
                rtol=rtol,
                atol=atol,
            )
        except FloatingPointError as exc:
            raise FoldedChainError(f"route {route} overflowed or produced NaN at f = {f}: {exc}") from exc
        except ValueError as exc:  # e.g. an event that the integrator could not bracket
            if isinstance(exc, FoldedChainError):
                raise
            raise FoldedChainError(f"route {route} failed at f = {f}: {exc}") from exc
    wall = time.perf_counter() - start
    bad = [k for k, v in fields.items() if not np.all(np.isfinite(v))]
    if bad or not math.isfinite(T):
        raise FoldedChainError(f"route {route} at f = {f} gave non-finite values in {bad or ['fall_time']}")
    out = FoldedChainResult(_scale(fields, length, gravity, mass_per_length))
    out.update(
        f=f,
        fall_time=T * math.sqrt(length / gravity),
        route=route,
        success=True,
        message=message,
        nfev=nfev,
        wall_time_s=wall,
        length=length,
        gravity=gravity,
        mass_per_length=mass_per_length,
        energy_residual_max=float(np.max(fields["energy_residual"])),
        energy_budget_residual_max=float(np.max(fields["energy_budget_residual"])),
    )
    return out
