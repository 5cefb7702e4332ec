"""Independent checks of the folded chain: the fall time by mpmath quadrature, the speed from the
first integral and the elapsed time by Gauss-Legendre quadrature of dt = dy/u (no Beta
function), and the errors of a history against them and against Calkin & March's and free
fall's closed forms."""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
from scipy import special

from replicate.continuum.folded_chain.closed_form import (
    Y0,
    FoldedChainError,
    FoldedChainResult,
    _check_count,
    _check_dps,
    _check_falling_length,
    _time_scale,
    check_f,
)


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


def _result(res) -> FoldedChainResult:
    if not isinstance(res, FoldedChainResult):
        raise FoldedChainError(f"res must be the FoldedChainResult of solve(), got {type(res).__name__}")
    return res


def history_error(res: FoldedChainResult) -> float:
    """Largest error of a history against routes that share none of its code.

    At each output point compares the elapsed time with :func:`elapsed_time_quadrature` at
    that falling length (relative to the fall time), and the tip speed with
    :func:`speed_first_integral` (relative, or absolute below sqrt(g l)).
    """
    L, G = _result(res).length, res.gravity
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
    if _result(res).f != 0.0:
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
    if _result(res).f != 1.0:
        raise FoldedChainError("free fall holds for f = 1 only")
    L, G, M = res.length, res.gravity, res.mass_per_length
    ex = np.abs(res.tip_drop - 0.5 * G * res.t**2) / L
    ef = np.abs(res.support_force - M * G * (L + 3.0 * res.tip_drop) / 2.0) / (M * G * L)
    return float(max(ex.max(), ef.max()))
