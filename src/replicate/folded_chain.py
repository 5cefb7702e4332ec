"""The falling folded chain of appendix B, solved exactly for every dissipation parameter f.

A chain of length l is pinned at s = 0 and released from rest folded at s0 = l/2.  With the
jump prescription `jump_prescription`, the fold's material position obeys
`shock_governing_equation`; for s0' >= 0 and the falling length y = l - s0,

    s0'' = g/2 + (1 - f) s0'^2 / (2 y),

whose first integral from rest at y0 = l/2 is (audit record ``prose:folded_first_integral``)

    u^2 = s0'^2 = g (y0^(2-f) y^(f-1) - y) / (2 - f).

With q = (y/y0)^(2-f), the time to reach y is an incomplete Beta function,

    t(y) = sqrt(y0 / (g (2 - f))) B(a, 1/2) I_{1-q}(1/2, a),   a = (3 - f) / (2 (2 - f)),

so the fall time is T = sqrt(y0/(g(2-f))) B(a, 1/2): for f = 1 free fall, sqrt(2 l/g); for f = 0
Calkin & March's energy-conserving fall.  Everything is computed in units l = g = mu = 1 and
scaled on output; the time to the end, 1 - t/T, is kept separately so that the last stretch
of the fall (where for f < 1 the speed diverges like y^((f-1)/2)) is resolved to full precision.

Routes (the ``route`` argument of :func:`solve`):

``first-integral``       the closed form above, inverted for uniform output times by
                         ``scipy.special.betaincinv`` plus Newton polish (default);
``ivp:<METHOD>``         ``solve_ivp`` in t for (y, u, W) until y = y_min;
``regularized:<METHOD>`` ``solve_ivp`` in t until y = y0/2, then in lambda = ln(y0/y) for
                         (w = u^2 y^(1-f), t, W), which is regular at the end of the fall.
"""

from __future__ import annotations

import math
import time

import mpmath as mp
import numpy as np
from scipy import special
from scipy.integrate import solve_ivp
from scipy.optimize import OptimizeResult

from .validate import count, positive

Y0 = 0.5  # initial falling length / l (released folded in the middle)
Y_FLOOR = 1e-100  # smallest falling length / l resolved: the tip speed ~ y^((f-1)/2), its cube overflows far below

UNITS = {
    "t": "sqrt(l/g)",
    "time_to_end": "sqrt(l/g)",
    "s0": "l",
    "falling_length": "l",
    "tip_drop": "l",
    "tip_speed": "sqrt(g l)",
    "tip_acceleration": "g",
    "sigma_plus": "mu g l",
    "sigma_minus": "mu g l",
    "support_force": "mu g l",
    "kinetic_energy": "mu g l^2",
    "potential_energy": "mu g l^2",
    "dissipation_rate": "mu g^(3/2) l^(1/2)",
    "dissipated_energy": "mu g l^2",
    "energy_residual": "1",
    "energy_budget_residual": "1",
}


class FoldedChainError(ValueError):
    """An inadmissible parameter or a failed solve of the folded chain."""


class FoldedChainResult(OptimizeResult):
    """Result of :func:`solve`, in the style of scipy's ``OdeResult``.

    Arrays (dimensional, in the units of ``length``, ``gravity``, ``mass_per_length``) are
    listed in :data:`UNITS`; scalars: ``f``, ``fall_time``, ``route``, ``success``,
    ``message``, ``nfev``, ``wall_time_s``, ``energy_residual_max`` and
    ``energy_budget_residual_max``.
    """


def check_f(f: float) -> float:
    """Return f as a float if it is an admissible dissipation parameter, else raise."""
    if isinstance(f, bool):
        raise FoldedChainError(f"dissipation parameter f must be a number, got the bool {f!r}")
    try:
        f = float(f)
    except (TypeError, ValueError) as exc:
        raise FoldedChainError(f"dissipation parameter f must be a number, got {f!r}") from exc
    if not math.isfinite(f):
        raise FoldedChainError(f"dissipation parameter f must be finite, got {f}")
    if f < 0:
        raise FoldedChainError(
            f"f = {f} < 0 is inadmissible: the fold would inject energy, E = -2 f mu s0'^3 > 0, "
            "violating clausius_duhem_final (E <= 0)"
        )
    if f > 1:
        raise FoldedChainError(
            f"f = {f} > 1 is inadmissible: the tension on the falling side of the fold, "
            "sigma+ = mu s0'^2 (1 - f) (falling_chain_sigma), would be compressive, "
            "which a string cannot carry"
        )
    return f


def _check_positive(**kw):
    for name, v in kw.items():
        positive(name, v, FoldedChainError)


SCALE_RANGE = (1e-50, 1e50)  # of length, gravity and mass per length: every derived unit stays representable


def _check_scales(**kw):
    for name, v in kw.items():
        if not SCALE_RANGE[0] <= positive(name, v, FoldedChainError) <= SCALE_RANGE[1]:
            raise FoldedChainError(f"{name} must lie in [{SCALE_RANGE[0]:g}, {SCALE_RANGE[1]:g}], got {v!r}")


def _check_count(name: str, v, least: int) -> int:
    """An integer count of at least ``least`` (a float such as 2.9 or a bool is refused)."""
    return count(name, v, least, FoldedChainError)


def _check_dps(dps) -> int:
    """Working digits of an mpmath reference: at least double precision."""
    return _check_count("dps", dps, 16)


# ------------------------------------------------------------------------------------------
# exact values
# ------------------------------------------------------------------------------------------
def beta_parameter(f: float) -> float:
    """a = (3 - f) / (2 (2 - f)), the first Beta parameter of the fall time."""
    return (3.0 - f) / (2.0 * (2.0 - f))


def _time_scale(f: float) -> float:
    """C B(a, 1/2) with C = sqrt(y0/(2 - f)): the nondimensional fall time."""
    return math.sqrt(Y0 / (2.0 - f)) * special.beta(beta_parameter(f), 0.5)


def fall_time_exact(f: float, length: float = 1.0, gravity: float = 1.0) -> float:
    """Closed-form fall time sqrt(y0/(g(2-f))) B(a, 1/2), with y0 = l/2."""
    f = check_f(f)
    _check_scales(length=length, gravity=gravity)
    return _time_scale(f) * math.sqrt(length / gravity)


def fall_time_quadrature(f: float, dps: int = 40) -> mp.mpf:
    """Independent check: the fall time in units sqrt(l/g) as mpmath tanh-sinh quadrature of
    int_0^y0 dy / u(y) with u from the first integral, at ``dps`` digits."""
    f, dps = check_f(f), _check_dps(dps)
    with mp.workdps(dps):
        fm = mp.mpf(f)
        y0 = mp.mpf(1) / 2

        def inv_speed(y):
            return 1 / mp.sqrt((y0 ** (2 - fm) * y ** (fm - 1) - y) / (2 - fm))

        return +mp.quad(inv_speed, [0, y0 / 2, y0])


def fall_time_beta_mp(f: float, dps: int = 40) -> mp.mpf:
    """The closed form evaluated in mpmath at ``dps`` digits (units sqrt(l/g))."""
    f, dps = check_f(f), _check_dps(dps)
    with mp.workdps(dps):
        fm = mp.mpf(f)
        a = (3 - fm) / (2 * (2 - fm))
        return +(mp.sqrt((mp.mpf(1) / 2) / (2 - fm)) * mp.beta(a, mp.mpf(1) / 2))


# ------------------------------------------------------------------------------------------
# the state as a function of the falling length (nondimensional)
# ------------------------------------------------------------------------------------------
def _state_from_q(f: float, q: np.ndarray, omq: np.ndarray) -> dict[str, np.ndarray]:
    """All fields from q = (y/y0)^(2-f) and 1 - q, each supplied accurately."""
    two_f = 2.0 - f
    with np.errstate(divide="ignore"):
        ln_q = np.where(omq < 0.5, np.log1p(-omq), np.log(q))
    ln_r = ln_q / two_f  # r = y / y0
    r = np.exp(ln_r)
    omr = -np.expm1(ln_r)
    y = Y0 * r
    s0 = 1.0 - y
    x = 2.0 * Y0 * omr  # tip drop 2 s0 - l = l - 2y
    # u^2 = y0 r^(f-1) (1 - q) / (2 - f)
    u2 = Y0 * np.exp((f - 1.0) * ln_r) * omq / two_f
    u = np.sqrt(u2)
    # u' = (1 + (1 - f) r^(f-2)) / (2 (2 - f)): the exact time derivative of u(t)
    du = (1.0 + (1.0 - f) * np.exp((f - 2.0) * ln_r)) / (2.0 * two_f)
    scale = _time_scale(f)
    tau = scale * special.betainc(beta_parameter(f), 0.5, q)
    # each of t and tau from the incomplete Beta function whose argument is small
    t = np.where(q > 0.5, scale * special.betainc(0.5, beta_parameter(f), omq), scale - tau)
    if f == 0.0:
        dissipated = np.zeros_like(y)
    else:
        # W(t) = int_0^t E dt = -(2 f y0^2/(2-f)) [ -expm1(f ln r)/f + expm1(2 ln r)/2 ]
        dissipated = -(2.0 * f * Y0**2 / two_f) * (-np.expm1(f * ln_r) / f + np.expm1(2.0 * ln_r) / 2.0)
    return _fields(f, t, tau, y, s0, x, u, du, dissipated)


def _fields(f, t, tau, y, s0, x, u, du, dissipated) -> dict[str, np.ndarray]:
    """Derived fields from the state; du is the time derivative of u used for the balance."""
    u2 = u * u
    ke = 2.0 * y * u2  # (1/2) mu (l - s0) (2 s0')^2
    pe = y * y - 0.5  # -mu g int depth ds, depth measured down from the support
    rate = -2.0 * f * u2 * u  # E = -(1/2) f mu |u| u^2 |[[t]]|^2 with |[[t]]|^2 = 4
    # d(KE + PE)/dt - E term by term, relative to the size of the terms that must cancel
    terms = (4.0 * y * u * du, -2.0 * u2 * u, -2.0 * y * u, -rate)
    size = sum(np.abs(term) for term in terms)
    residual = np.abs(sum(terms)) / np.where(size > 0, size, 1.0)
    budget = np.abs(ke + pe + 0.25 - dissipated) / 0.25
    return {
        "t": t,
        "time_to_end": tau,
        "s0": s0,
        "falling_length": y,
        "tip_drop": x,
        "tip_speed": 2.0 * u,
        "tip_acceleration": 2.0 * du,
        "sigma_plus": (1.0 - f) * u2,
        "sigma_minus": (1.0 + f) * u2,
        "support_force": (1.0 + f) * u2 + s0,
        "kinetic_energy": ke,
        "potential_energy": pe,
        "dissipation_rate": rate,
        "dissipated_energy": dissipated,
        "energy_residual": residual,
        "energy_budget_residual": budget,
    }


def exact_at_falling_length(f: float, y: np.ndarray) -> dict[str, np.ndarray]:
    """The exact state (nondimensional) where the falling length is y, 1e-100 <= y/l <= 1/2."""
    f = check_f(f)
    y = _check_falling_length(y)
    ln_q = (2.0 - f) * np.log(y / Y0)
    return _state_from_q(f, np.exp(ln_q), -np.expm1(ln_q))


def _check_falling_length(y) -> np.ndarray:
    try:
        y = np.asarray(y, dtype=float)
    except (TypeError, ValueError) as exc:
        raise FoldedChainError(f"falling length y must be numbers, got {y!r}") from exc
    if y.ndim > 1 or not np.all((y >= Y_FLOOR) & (y <= Y0)):  # NaN fails the comparison too
        raise FoldedChainError(f"falling length y must be a 1-D array in [{Y_FLOOR:g}, l/2], got {y!r}")
    return y


def _invert_time(f: float, t: np.ndarray, newton: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """q and 1 - q at times t (nondimensional, 0 <= t <= T), by betaincinv and Newton polish."""
    a, scale = beta_parameter(f), _time_scale(f)
    T = scale
    p_start = np.clip(t / T, 0.0, 1.0)
    p_end = np.clip((T - t) / T, 0.0, 1.0)
    early = p_start <= 0.5
    q = np.empty_like(p_start)
    omq = np.empty_like(p_start)
    lbeta = special.betaln(0.5, a)
    # early times: solve I_{1-q}(1/2, a) = t/T for 1 - q
    z = special.betaincinv(0.5, a, p_start[early])
    for _ in range(newton):
        with np.errstate(divide="ignore", invalid="ignore"):
            dens = np.exp(-0.5 * np.log(z) + (a - 1.0) * np.log1p(-z) - lbeta)
            step = np.where(dens > 0, (special.betainc(0.5, a, z) - p_start[early]) / dens, 0.0)
        z = np.clip(z - np.nan_to_num(step), 0.0, 1.0)
    omq[early], q[early] = z, 1.0 - z
    # late times: solve I_q(a, 1/2) = (T - t)/T for q
    z = special.betaincinv(a, 0.5, p_end[~early])
    for _ in range(newton):
        with np.errstate(divide="ignore", invalid="ignore"):
            dens = np.exp((a - 1.0) * np.log(z) - 0.5 * np.log1p(-z) - lbeta)
            step = np.where(dens > 0, (special.betainc(a, 0.5, z) - p_end[~early]) / dens, 0.0)
        z = np.clip(z - np.nan_to_num(step), 0.0, 1.0)
    q[~early], omq[~early] = z, 1.0 - z
    return q, omq


def output_falling_lengths(n_end: int, y_min: float) -> np.ndarray:
    """Falling lengths, geometric from 1e-2 l down to y_min: the end of the fall."""
    if n_end == 0:
        return np.empty(0)
    return np.geomspace(min(1e-2, Y0 / 2), y_min, n_end)


# ------------------------------------------------------------------------------------------
# routes
# ------------------------------------------------------------------------------------------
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
    try:
        t = np.asarray(t_eval, dtype=float)
    except (TypeError, ValueError) as exc:
        raise FoldedChainError(f"t_eval must be an array of times, got {t_eval!r}") from exc
    if t.ndim != 1 or t.size == 0:
        raise FoldedChainError(f"t_eval must be a non-empty 1-D array, got shape {t.shape}")
    if not np.all((t >= 0) & (t < fall_time)):  # NaN fails too
        raise FoldedChainError(f"every t_eval must lie in [0, T) with fall time T = {fall_time:.17g}, got {t_eval!r}")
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
    units of ``res.t``, each in [0, T)) replaces both on the ``first-integral`` and ``ivp:`` routes;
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
    _check_positive(y_min=y_min)
    if not Y_FLOOR <= y_min < 1e-2:
        raise FoldedChainError(
            f"y_min must lie in [{Y_FLOOR:g}, 1e-2) (a fraction of l; the tip speed diverges like y^((f-1)/2) "
            f"and its cube would overflow far below), got {y_min}"
        )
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


# ------------------------------------------------------------------------------------------
# independent checks
# ------------------------------------------------------------------------------------------
def speed_first_integral(f: float, y: np.ndarray) -> np.ndarray:
    """u = s0' at falling length y from the first integral, written as
    u^2 = y expm1((2 - f) ln(y0/y)) / (2 - f), accurate as y -> y0 (units l = g = 1)."""
    f, y = check_f(f), _check_falling_length(y)
    near = y > Y0 / 2
    lam = np.empty_like(y)
    lam[near] = -np.log1p(-(Y0 - y[near]) / Y0)  # y0 - y is exact near y0
    lam[~near] = np.log(Y0 / y[~near])
    return _speed(f, y, lam)


def _speed(f, y, lam):
    return np.sqrt(y * np.expm1((2.0 - f) * lam) / (2.0 - f))


def elapsed_time_quadrature(f: float, y: np.ndarray, nodes: int = 20) -> np.ndarray:
    """Independent route to t(y): Gauss-Legendre quadrature of dt = dy/u from the release.

    On [y0/2, y0] in z = sqrt(y0 - y) (the integrand 2z/u is regular at the release), on
    (0, y0/2] in lambda = ln(y0/y) (y/u is regular as y -> 0); panels end at every y asked
    for and are at most 0.05 in z and 0.25 in lambda wide, so the sum is exact to rounding.
    Units l = g = 1; no Beta function is used.
    """
    f, y = check_f(f), _check_falling_length(y)
    x, w = special.roots_legendre(_check_count("nodes", nodes, 2))
    near = y >= Y0 / 2
    z_out, lam_out = np.sqrt(Y0 - y[near]), np.log(Y0 / y[~near])
    z_half, lam_half = math.sqrt(Y0 / 2), math.log(2.0)

    def panels(edges):
        a, b = edges[:-1, None], edges[1:, None]
        return 0.5 * (b - a) * x + 0.5 * (b + a), 0.5 * (b - a)[:, 0]

    zb = np.unique(np.concatenate([np.linspace(0.0, z_half, 16), z_out]))
    zz, hz = panels(zb)
    t_z = np.concatenate([[0.0], np.cumsum(hz * ((2.0 * zz / _speed(f, Y0 - zz**2, -np.log1p(-(zz**2) / Y0))) @ w))])
    lam_top = max(lam_half, float(lam_out.max(initial=lam_half)))
    lb = np.unique(np.concatenate([[lam_half, lam_top], np.arange(lam_half, lam_top, 0.25), lam_out]))
    ll, hl = panels(lb)
    yy = Y0 * np.exp(-ll)
    t_l = t_z[-1] + np.concatenate([[0.0], np.cumsum(hl * ((yy / _speed(f, yy, ll)) @ w))])
    t = np.empty_like(y)
    t[near] = t_z[np.searchsorted(zb, z_out)]
    t[~near] = t_l[np.searchsorted(lb, lam_out)]
    return t


def history_error(res: FoldedChainResult) -> float:
    """Largest error of a history against routes that share none of its code.

    At each output point compares the elapsed time with :func:`elapsed_time_quadrature` at
    that falling length (relative to the fall time), and the tip speed with
    :func:`speed_first_integral` (relative, or absolute below sqrt(g l)).
    """
    L, G = res.length, res.gravity
    y = res.falling_length / L
    inside = y < Y0  # the release point itself has u = 0, t = 0 exactly
    y = y[inside]
    v = res.tip_speed[inside] / math.sqrt(G * L)
    t = res.t[inside] / math.sqrt(L / G)
    t_ref, v_ref = elapsed_time_quadrature(res.f, y), 2.0 * speed_first_integral(res.f, y)
    ev = np.abs(v - v_ref) / np.maximum(np.abs(v_ref), 1.0)
    et = np.abs(t - t_ref) / _time_scale(res.f)
    return float(max(ev.max(initial=0.0), et.max(initial=0.0)))


def calkin_march_error(res: FoldedChainResult) -> float:
    """f = 0: largest relative error of v^2 against g x (2l - x)/(l - x) (Calkin & March 1989)."""
    if res.f != 0.0:
        raise FoldedChainError("the Calkin & March closed form holds for f = 0 only")
    L, G = res.length, res.gravity
    x = res.tip_drop / L
    v2 = (res.tip_speed / math.sqrt(G * L)) ** 2
    m = x > 0
    # near the end l - x = 2y is tiny: take it from the falling length, not from x
    ref = x[m] * (2.0 - x[m]) / (2.0 * res.falling_length[m] / L)
    return float(np.max(np.abs(v2[m] - ref) / ref))


def free_fall_error(res: FoldedChainResult) -> float:
    """f = 1: largest error of the tip drop against g t^2/2 (relative to l) and of the support
    force against mu g (l + 3x)/2 (relative to the chain's weight)."""
    if res.f != 1.0:
        raise FoldedChainError("free fall holds for f = 1 only")
    L, G, M = res.length, res.gravity, res.mass_per_length
    ex = np.abs(res.tip_drop - 0.5 * G * res.t**2) / L
    ef = np.abs(res.support_force - M * G * (L + 3.0 * res.tip_drop) / 2.0) / (M * G * L)
    return float(max(ex.max(), ef.max()))
