"""The folded chain's closed forms (appendix B): the first integral, the fall time as a Beta
function and the whole state at a falling length or a time, in units l = g = mu = 1; the
arguments' checks and the result type shared by the routes (:mod:`.routes`) and the
independent checks (:mod:`.independent`)."""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
from scipy import special

from replicate.infra.result import Result
from replicate.infra.validate import count, numbers, positive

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


class FoldedChainResult(Result):
    """Result of :func:`solve`, in the style of scipy's ``OdeResult``.

    Arrays (dimensional, in the units of ``length``, ``gravity``, ``mass_per_length``) are
    listed in :data:`UNITS`; scalars: ``f``, ``fall_time``, ``route``, ``success``,
    ``message``, ``nfev``, ``wall_time_s``, ``energy_residual_max`` and
    ``energy_budget_residual_max``.
    """


def check_f(f: float) -> float:
    """Return f as a float if it is an admissible dissipation parameter, else raise.  A real
    number (int, float, numpy scalar or 0-d array); bools, strings, complex numbers and
    fractions are refused, not converted."""
    arr = numbers("dissipation parameter f", f, FoldedChainError)
    if arr.ndim != 0:
        raise FoldedChainError(f"dissipation parameter f must be one number, got {f!r}")
    f = float(arr)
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


MAX_DPS = 1000  # digits of an mpmath reference: more buys nothing and the quadrature takes minutes


def _check_dps(dps) -> int:
    """Working digits of an mpmath reference: at least double precision, at most MAX_DPS."""
    dps = _check_count("dps", dps, 16)
    if dps > MAX_DPS:
        raise FoldedChainError(f"dps must be at most {MAX_DPS}, got {dps}")
    return dps


# ------------------------------------------------------------------------------------------
# exact values
# ------------------------------------------------------------------------------------------
def beta_parameter(f: float) -> float:
    """a = (3 - f) / (2 (2 - f)), the first Beta parameter of the fall time."""
    f = check_f(f)
    return (3.0 - f) / (2.0 * (2.0 - f))


def _time_scale(f: float) -> float:
    """C B(a, 1/2) with C = sqrt(y0/(2 - f)): the nondimensional fall time."""
    return math.sqrt(Y0 / (2.0 - f)) * special.beta(beta_parameter(f), 0.5)


def fall_time_exact(f: float, length: float = 1.0, gravity: float = 1.0) -> float:
    """Closed-form fall time sqrt(y0/(g(2-f))) B(a, 1/2), with y0 = l/2."""
    f = check_f(f)
    _check_scales(length=length, gravity=gravity)
    return _time_scale(f) * math.sqrt(length / gravity)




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
    y = numbers("falling length y", y, FoldedChainError)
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
    """Falling lengths, geometric from 1e-2 l down to y_min (in [1e-100, 1e-2)): the end of the fall."""
    n_end = _check_count("n_end", n_end, 0)
    _check_positive(y_min=y_min)
    if not Y_FLOOR <= y_min < 1e-2:
        raise FoldedChainError(
            f"y_min must lie in [{Y_FLOOR:g}, 1e-2) (a fraction of l; the tip speed diverges like y^((f-1)/2) "
            f"and its cube would overflow far below), got {y_min}"
        )
    if n_end == 0:
        return np.empty(0)
    return np.geomspace(min(1e-2, Y0 / 2), y_min, n_end)
