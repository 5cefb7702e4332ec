"""Steady arches of a string flowing along itself over a smooth floor (section VI).

A string moves axially at speed c along a fixed curve that leaves the floor, rises to height H
and returns to it a span ``w`` further on.  With tangent angle phi(s) and tension sigma(s), the
bulk balance (`balance_of_linear_momentum` for a steady axial flow, whose acceleration is
c^2 kappa n) reads, with gravity -g y and units mu = g = w = 1,

    sigma' = sin(phi),        (sigma - c^2) phi' = cos(phi),        x' = cos(phi),  y' = sin(phi).

Only tau = sigma - c^2 enters, so the shape does not depend on c: :func:`solve_arch` solves the
boundary-value problem for (phi, tau, x, y) over the half arch, from the apex (phi = 0, y = H)
to the touchdown (y = 0, x = 1/2), with ``scipy.integrate.solve_bvp`` and the half length as the
unknown parameter.  At flow speed c the free-side tension at the touchdown is
sigma- = c^2 + tau(touchdown); the arch is a string's only if sigma >= 0 everywhere, and the
material speed through the contact point is |s0'| = c, so :func:`criterion_ratio` tests the
kink criterion `projection_momentum` (a kink at impact needs |s0'| > sqrt(sigma-/mu)) on the
solution.  The closed form (a catenary of effective tension tau = -a cosh(x/a),
`prose:steady_catenary_tension`) is used only afterwards, to report the error of the solve.
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.integrate import solve_bvp
from scipy.optimize import brentq

from replicate.infra.result import Result
from replicate.infra.validate import count, positive

MAX_FLOW_SPEED = 1e100  # in sqrt(g w): faster, the criterion's margin -tau-/c^2 underflows
HEIGHT_RANGE = (1e-100, 1e100)  # of catenary_parameter, in span units: 1/(2a) stays well inside brentq's bracket
TOL_RANGE = (1e-12, 1e-2)  # of solve_arch: finer, collocation cannot meet it in double precision; coarser, the
# solve does not resolve the arch (at tol = 10 the shape is 0.41 off the catenary)
MAX_NODES = 200_000  # collocation nodes solve_bvp may use


class ArchError(ValueError):
    """A parameter outside the arches that exist, or a boundary-value solve that failed."""


class ArchResult(Result):
    """Result of :func:`solve_arch`: arrays ``s``, ``x``, ``y``, ``phi``, ``tau`` (sigma - mu c^2)
    over the half arch, apex to touchdown; scalars ``height``, ``half_length``,
    ``contact_angle`` (theta, rad), ``tau_minus`` (tau at the touchdown), ``catenary_error``
    (largest deviation of y(x) and tau from the closed form), ``success``, ``message``,
    ``nfev`` (collocation nodes), ``wall_time_s``."""


def _finite_positive(name, v) -> float:
    return positive(name, v, ArchError)


def catenary_parameter(height: float) -> float:
    """a with H = a (cosh(1/(2a)) - 1): the catenary through the apex and both touchdowns."""
    height = _finite_positive("height", height)
    if not HEIGHT_RANGE[0] <= height <= HEIGHT_RANGE[1]:
        raise ArchError(f"height must lie in [{HEIGHT_RANGE[0]:g}, {HEIGHT_RANGE[1]:g}] span units, got {height!r}")
    # in b = 1/(2a): H = (cosh b - 1)/(2b) = sinh(b/2)^2/b, increasing from 0 to infinity;
    # H ~ b/4 at small b, e^b/(4b) at large b, so [1e-110, 600] brackets HEIGHT_RANGE
    b = brentq(lambda b: math.sinh(b / 2.0) ** 2 / b - height, 1e-110, 600.0, xtol=1e-300, rtol=1e-15)
    return 1.0 / (2.0 * b)


def _arch(arch) -> ArchResult:
    if not isinstance(arch, ArchResult):
        raise ArchError(f"arch must be the ArchResult of solve_arch(), got {type(arch).__name__}")
    return arch


def minimum_flow_speed(arch: ArchResult) -> float:
    """The least flow speed at which the arch is a string's: sigma- = c^2 + tau- >= 0."""
    return math.sqrt(-_arch(arch).tau_minus)


def _sigma_minus_over_flow(arch: ArchResult, flow_speed) -> float:
    """sigma- / (mu c^2) = 1 + tau-/c^2, refused where it is not positive (no string arch)."""
    arch, c = _arch(arch), _finite_positive("flow_speed", flow_speed)
    if c > MAX_FLOW_SPEED:
        raise ArchError(f"flow_speed {c:g} is above {MAX_FLOW_SPEED:g} sqrt(g w): tau-/c^2 would underflow")
    x = 1.0 + (arch.tau_minus / c) / c  # no overflow of c^2 at large c
    if not x > 0:
        raise ArchError(
            f"no steady string arch of height {arch.height:g} at flow_speed {c:g}: the tension at the "
            f"touchdown, c^2 + tau-, would not be tensile (c must exceed {minimum_flow_speed(arch):.6g})"
        )
    return x


def criterion_ratio(arch: ArchResult, flow_speed: float) -> float:
    """|s0'| / sqrt(sigma-/mu) = c / sqrt(c^2 + tau-) at the touchdown (> 1: a kink may form at
    impact).  Raises :class:`ArchError` where the string would be compressed (no such arch)."""
    return 1.0 / math.sqrt(_sigma_minus_over_flow(arch, flow_speed))


def criterion_margin(arch: ArchResult, flow_speed: float) -> float:
    """mu s0'^2 / sigma- - 1 = -tau- / (c^2 + tau-): positive exactly where the criterion holds,
    and without the rounding of :func:`criterion_ratio` to 1 at large flow speeds."""
    x = _sigma_minus_over_flow(arch, flow_speed)
    return (1.0 - x) / x if x < 0.5 else -(arch.tau_minus / flow_speed) / flow_speed / x


def solve_arch(height: float, tol: float = 1e-10, nodes: int = 41) -> ArchResult:
    """Solve the steady arch of apex height ``height`` (span units) to the relative collocation
    residual ``tol`` in [1e-12, 1e-2], from ``nodes`` (5 to 200000) initial nodes.  Raises
    :class:`ArchError` if the solve fails, or if its answer misses ``tol``: its largest deviation
    from the catenary (``catenary_error``) must not exceed ``tol``."""
    H = _finite_positive("height", height)
    tol = _finite_positive("tol", tol)
    if not TOL_RANGE[0] <= tol <= TOL_RANGE[1]:
        raise ArchError(f"tol must lie in [{TOL_RANGE[0]:g}, {TOL_RANGE[1]:g}], got {tol!r}: finer cannot be met in "
                        "double precision, coarser does not resolve the arch")
    nodes = count("nodes", nodes, 5, ArchError)
    if nodes > MAX_NODES:
        raise ArchError(f"nodes must be at most {MAX_NODES}, the most solve_bvp may use, got {nodes}")
    start = time.perf_counter()

    def rhs(xi, st, p):
        phi, tau, _, _ = st
        return p[0] * np.vstack([np.cos(phi) / tau, np.sin(phi), np.cos(phi), np.sin(phi)])

    def bc(a, b, p):
        return np.array([a[0], a[2], a[3] - H, b[3], b[2] - 0.5])

    # a parabola through the apex and the touchdown as the first guess (not the catenary)
    xi = np.linspace(0.0, 1.0, int(nodes))
    xg, yg = xi / 2.0, H * (1.0 - xi**2)
    guess = np.vstack([np.arctan(-4.0 * H * xg), -H - 1.0 / (8.0 * H) - (H - yg), xg, yg])
    S0 = float(np.sum(np.hypot(np.diff(xg), np.diff(yg))))
    sol = solve_bvp(rhs, bc, xi, guess, p=[S0], tol=tol, max_nodes=MAX_NODES)
    wall = time.perf_counter() - start
    if sol.status != 0:
        raise ArchError(f"steady arch of height {H:g}: solve_bvp failed: {sol.message}")
    S = float(sol.p[0])
    phi, tau, x, y = sol.y
    a = catenary_parameter(H)
    err = max(
        float(np.max(np.abs(y - (H - a * (np.cosh(x / a) - 1.0))))),
        float(np.max(np.abs(tau + a * np.cosh(x / a)) / (a * np.cosh(x / a)))),
    )
    if not err <= tol:
        raise ArchError(f"steady arch of height {H:g}: the solve converged but is {err:.3g} off the catenary, "
                        f"more than tol = {tol:g}")
    return ArchResult(
        s=S * sol.x,
        x=x,
        y=y,
        phi=phi,
        tau=tau,
        height=H,
        half_length=S,
        contact_angle=float(-phi[-1]),
        tau_minus=float(tau[-1]),
        catenary_error=err,
        success=True,
        message=sol.message,
        nfev=int(sol.x.size),
        wall_time_s=wall,
    )
