"""Peeling of an adhesive tape (appendix C): Rivlin-Kendall and beyond.

Nondimensional: the peel force per width over the adhesion energy, phi = F/(b Gamma); the
peel angle theta (cos theta = t+ . t-); the elastic stiffness lambda = E d / Gamma; and for the
tape's inertia either the kinetic parameter m = rho_A V^2 / Gamma (rho_A = mu d, the mass per
area, V = |s0'|) at a given adhesion energy, or beta = V / c, with c = sqrt(sigma+/mu) the
transverse wave speed of the peeled arm, at a given pull.

Laws (derived symbolically in :func:`derive`):

- `kendall_comparison_equation` (inextensible, quasi-static): Gamma = (F/b)(1 - cos theta);
- with inertia (``prose:peel_force_with_inertia``): Gamma/d = (sigma+ - mu s0'^2)(1 - cos theta),
  so phi = m + 1/(1 - cos theta), and at a given pull Gamma/(F/b) = (1 - beta^2)(1 - cos theta):
  no steady peel with positive adhesion energy exists for beta >= 1;
- Kendall (1975), elastic tape: (F/b)^2/(2 E d) + (F/b)(1 - cos theta) - Gamma = 0.

1 - cos theta is evaluated as 2 sin^2(theta/2) and the elastic root in the form
2 / (a + sqrt(a^2 + 2/lambda)), so neither cancels at small angles or large stiffness.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from replicate.infra.validate import count, numbers

MAX_DPS = 1000  # digits of the mpmath reference: more buys nothing and takes minutes


class InadmissiblePeel(ValueError):
    """A peel that cannot occur: zero angle without elasticity, speed at or beyond the wave
    speed, an adhesion energy the pull cannot overcome, or a parameter out of range."""


def _num(name, v) -> np.ndarray:
    return numbers(name, v, InadmissiblePeel)


def _same_shape(**named) -> None:
    """Arrays that must broadcast together; refused by name where they do not."""
    try:
        np.broadcast_shapes(*(np.shape(v) for v in named.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in named.items())
        raise InadmissiblePeel(f"the shapes of {shapes} do not broadcast together") from None


def _finite_out(value, what: str):
    """A result that overflowed (an angle so small that 1 - cos theta underflows) is refused."""
    if not np.all(np.isfinite(value)):
        raise InadmissiblePeel(f"{what}: the result is not representable in floating point")
    return value


def _angles(theta, allow_zero: bool):
    th = _num("theta", theta)
    if not np.all((th >= 0) & (th <= np.pi)):  # NaN fails too
        raise InadmissiblePeel("the peel angle theta must lie in [0, pi]")
    if not allow_zero and np.any(th == 0):
        raise InadmissiblePeel(
            "peeling cannot occur at zero angle: the inextensible peel force diverges like "
            "2 Gamma/theta^2 (kendall_comparison_equation)"
        )
    return th


def one_minus_cos(theta):
    """1 - cos(theta) = 2 sin^2(theta/2) for theta in [0, pi], without cancellation at small angles."""
    return 2.0 * np.sin(0.5 * _angles(theta, allow_zero=True)) ** 2


def rivlin_force(theta):
    """Inextensible quasi-static peel force F/(b Gamma) = 1/(1 - cos theta)."""
    with np.errstate(divide="ignore", over="ignore"):
        return _finite_out(1.0 / one_minus_cos(_angles(theta, allow_zero=False)), "theta too small")


def inertial_force(theta, m):
    """Inextensible peel force with tape inertia, F/(b Gamma) = m + 1/(1 - cos theta),
    m = rho_A V^2/Gamma >= 0 (the kinetic energy flux the pull must also supply)."""
    m = _num("m", m)
    if np.any(m < 0) or not np.all(np.isfinite(m)):
        raise InadmissiblePeel("the kinetic parameter m = rho_A V^2/Gamma must be finite and >= 0")
    _same_shape(theta=_num("theta", theta), m=m)
    with np.errstate(over="ignore"):
        return _finite_out(m + rivlin_force(theta), "m too large")


def adhesion_at_given_pull(theta, beta):
    """Gamma/(F/b) = (1 - beta^2)(1 - cos theta) for a steady peel at speed beta = V/c.

    Raises :class:`InadmissiblePeel` for beta >= 1: at or beyond the transverse wave speed of the
    peeled arm no steady peel with positive adhesion energy exists."""
    beta = _num("beta", beta)
    th = _angles(theta, allow_zero=True)
    if np.any(beta < 0) or not np.all(np.isfinite(beta)):
        raise InadmissiblePeel("the speed ratio beta = V/c must be finite and >= 0")
    _same_shape(theta=th, beta=beta)
    if np.any(beta >= 1):
        raise InadmissiblePeel(
            "no steady peel with positive adhesion energy at or beyond the transverse wave speed "
            "of the peeled arm, V >= sqrt(sigma+/mu) (prose:peel_force_with_inertia)"
        )
    return (1.0 - beta) * (1.0 + beta) * one_minus_cos(th)


def kendall_force(theta, stiffness):
    """Kendall's elastic peel force F/(b Gamma), the positive root of
    phi^2/(2 lambda) + phi (1 - cos theta) - 1 = 0, with lambda = E d / Gamma (inf: inextensible)."""
    lam = _num("stiffness", stiffness)
    if np.any(~(lam > 0)):
        raise InadmissiblePeel("the stiffness lambda = E d / Gamma must be > 0 (inf for inextensible)")
    th = _angles(theta, allow_zero=bool(np.all(np.isfinite(lam))))
    _same_shape(theta=th, stiffness=lam)
    a = one_minus_cos(th)
    root = np.hypot(a, math.sqrt(2.0) / np.sqrt(lam))  # sqrt(2/lambda) without overflow at tiny lambda
    return 2.0 / (a + root)


def kendall_gap(theta, stiffness):
    """Relative gap of the inextensible law above Kendall's, F_Rivlin/F_Kendall - 1
    = 1 / (lambda a (sqrt(a^2 + 2/lambda) + a)), a = 1 - cos theta; -> 1/(2 lambda a^2)."""
    lam = _num("stiffness", stiffness)
    if np.any(~(lam > 0)) or not np.all(np.isfinite(lam)):
        raise InadmissiblePeel("the stiffness lambda = E d / Gamma must be finite and > 0")
    a = one_minus_cos(_angles(theta, allow_zero=False))
    _same_shape(theta=a, stiffness=lam)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        gap = 1.0 / (lam * a * (np.hypot(a, math.sqrt(2.0) / np.sqrt(lam)) + a))
    return _finite_out(gap, "theta or stiffness too small")


def rivlin_angle(force):
    """Peel angle for a given force phi = F/(b Gamma): theta = 2 arcsin(sqrt(1/(2 phi))).

    Raises for phi < 1/2: even peeling straight back (theta = pi) needs F/b >= Gamma/2.
    As Gamma -> 0 at fixed F (phi -> inf) the angle vanishes like sqrt(2/phi)."""
    phi = _num("force", force)
    if np.any(phi < 0.5) or not np.all(np.isfinite(phi)):
        raise InadmissiblePeel("no peel angle: the pull must satisfy F/b >= Gamma/2 (theta = pi)")
    return 2.0 * np.arcsin(np.sqrt(0.5 / phi))


# ------------------------------------------------------------------------------------------
# exact references and the symbolic derivation
# ------------------------------------------------------------------------------------------
def kendall_force_mp(theta: float, stiffness: float, dps: int = 50):
    """Kendall's root at ``dps`` digits with mpmath (``stiffness=inf`` for the inextensible law).

    In the same stable form as :func:`kendall_force`, phi = 2 / (a + sqrt(a^2 + 2/lambda)) with
    a = 2 sin^2(theta/2): the textbook root lambda (sqrt(a^2 + 2/lambda) - a) loses
    log10(lambda a^2) digits (all of them at 50 digits once lambda >~ 1e50), and 1 - cos theta
    loses 2 log10(1/theta)."""
    import mpmath as mp

    lam_in = _num("stiffness", stiffness)
    if lam_in.ndim != 0 or not lam_in > 0:
        raise InadmissiblePeel(f"the stiffness lambda = E d / Gamma must be > 0 (inf: inextensible), got {stiffness!r}")
    stiffness = float(lam_in)
    theta = _angles(theta, allow_zero=math.isfinite(stiffness))
    if theta.ndim != 0:
        raise InadmissiblePeel(f"kendall_force_mp takes one angle theta, got {theta!r}")
    theta = float(theta)
    dps = count("dps", dps, 16, InadmissiblePeel)
    if dps > MAX_DPS:
        raise InadmissiblePeel(f"dps must be at most {MAX_DPS}, got {dps}")
    with mp.workdps(dps):
        a = 2 * mp.sin(mp.mpf(theta) / 2) ** 2
        if math.isinf(stiffness):
            return 1 / a
        lam = mp.mpf(stiffness)
        return 2 / (a + mp.sqrt(a * a + 2 / lam))


def derive() -> dict[str, sp.Expr]:
    """Derive the peel laws with sympy from `peeling_energy_jump` and `jump_in_adhesion_energy`.

    Adhered side at rest along the plane, peeled side at angle theta, v+ = -s0'[[t]] (the
    pick-up kinematics), E~ = 0.  Returns sigma+ with inertia, its quasi-static limit, the
    Kendall root and its inextensible limit, all as sympy expressions.
    """
    th, d, mu, Gam = sp.symbols("theta d mu Gamma", positive=True)
    sd = sp.Symbol("sdot", real=True, nonzero=True)
    sig_p = sp.Symbol("sigma_p", positive=True)
    t_m, t_p = sp.Matrix([1, 0]), sp.Matrix([sp.cos(th), sp.sin(th)])
    v_m = sp.zeros(2, 1)
    v_p = -sd * (t_p - t_m)
    eps_p, eps_m = 0, -Gam / d  # jump_in_adhesion_energy: [[eps]] = Gamma/d

    def flux(sig, t, v, eps):
        return sig * (t.T * v)[0] + sd * (mu * (v.T * v)[0] / 2 + eps)

    # peeling_energy_jump with E~ = 0; sigma- drops out because v- = 0
    balance = flux(sig_p, t_p, v_p, eps_p) - flux(sp.Symbol("sigma_m"), t_m, v_m, eps_m)
    sigma_inertial = sp.solve(sp.Eq(balance, 0), sig_p)[0]
    quasi_static = sp.simplify(sigma_inertial.subs(mu, 0))
    phi = sp.Symbol("phi", positive=True)
    lam = sp.Symbol("lambda", positive=True)
    a = sp.Symbol("a", positive=True)  # a = 1 - cos(theta) > 0
    kendall = sp.Eq(phi**2 / (2 * lam) + phi * a - 1, 0)
    root = next(r for r in sp.solve(kendall, phi) if sp.simplify(r.subs({lam: 1, a: 1})).is_positive)
    return {
        "sigma_plus_inertial": sp.simplify(sigma_inertial),
        "sigma_plus_quasi_static": quasi_static,
        "kendall_root": root,
        "kendall_inextensible_limit": sp.simplify(sp.limit(root, lam, sp.oo)),
    }
