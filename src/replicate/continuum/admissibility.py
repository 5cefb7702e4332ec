"""Pick-up and impact on a smooth rigid plane (section VI): kinematics, admissibility of a kink,
and the kink criterion.

Geometry (Figs. 3-4 of the paper): the plane has unit normal N = (0, 1), antiparallel to gravity;
the string is parameterized along its axial flow, so s0' < 0.  At impact the free side is "-"
and arrives from above at angle theta to the contact side "+", which lies along the plane; at
pick-up the contact side is "-" and the free side "+" leaves the plane at angle theta.  A smooth,
frictionless, non-adhesive plane supplies only P = p N with p >= 0.

For given free-side tension sigma_f > 0 and shock speed, `momentum_jump_modified` fixes P and the
contact-side tension (P has no tangential component); `energy_measure_final` and
`compatibility_relation` then give E two independent ways.  A kink is admissible when p >= 0 and
E <= 0 (`compatibility_inequality`, `clausius_duhem_final`).
"""

from __future__ import annotations

import math

import numpy as np

from replicate.infra.validate import count, numbers

N = np.array([0.0, 1.0])

#: classes of the admissibility map
NO_REACTION, ADMISSIBLE, INJECTS_ENERGY, LARIAT = 0, 1, 2, 3
CLASS_NAMES = {
    NO_REACTION: "no reaction (would need adhesion, p < 0)",
    ADMISSIBLE: "kink admissible (p >= 0, E <= 0)",
    INJECTS_ENERGY: "inadmissible (E > 0)",
    LARIAT: "P = 0 (sigma = mu s0'^2)",
}


class InadmissibleState(ValueError):
    """Parameters outside the physical range (negative speeds, compressive tension...)."""


def impact_kinematics(T2, V):
    """Impact: from `velocity_constraint`, T1 = T2 + V; from `shock_speed`, s0' = -T1."""
    T2, V = _nonneg(T2=T2, V=V)
    T1 = T2 + V
    return {"T1": T1, "T2": T2, "V": V, "sdot": -T1}


def pickup_kinematics(T1, V):
    """Pick-up: T2 = T1 + V and s0' = -T2."""
    T1, V = _nonneg(T1=T1, V=V)
    T2 = T1 + V
    return {"T1": T1, "T2": T2, "V": V, "sdot": -T2}


def _numbers(name: str, v) -> np.ndarray:
    return numbers(name, v, InadmissibleState)


def _nonneg(**kw):
    out = []
    for name, v in kw.items():
        v = _numbers(name, v)
        if not np.all(np.isfinite(v) & (v >= 0)):
            raise InadmissibleState(f"{name} must be finite and non-negative (speeds are defined >= 0)")
        out.append(v)
    _same_shape(**dict(zip(kw, out, strict=True)))
    with np.errstate(over="ignore"):
        total = sum(out)
    if not np.all(np.isfinite(total)):
        raise InadmissibleState(f"{' + '.join(kw)} overflows: scale the speeds down")
    return out


def _same_shape(**named) -> tuple:
    """The broadcast shape of arrays that must broadcast together; refused by name otherwise."""
    try:
        return np.broadcast_shapes(*(np.shape(v) for v in named.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in named.items())
        raise InadmissibleState(f"the shapes of {shapes} do not broadcast together") from None


def _kind(kind) -> str:
    if kind not in ("impact", "pickup"):
        raise InadmissibleState(f"kind must be 'impact' or 'pickup', got {kind!r}")
    return kind


THETA_MIN = 1e-60  # a smaller nonzero kink angle: E ~ theta^4 underflows


def _angle(theta) -> np.ndarray:
    th = _numbers("theta", theta)
    if not np.all((th >= 0) & (th < np.pi)):  # NaN fails too
        raise InadmissibleState(
            "theta must lie in [0, pi): at pi the free side lies back along the plane, {t} = 0, "
            "and compatibility_relation no longer determines E"
        )
    if np.any((th > 0) & (th < THETA_MIN)):
        raise InadmissibleState(f"theta must be 0 or at least {THETA_MIN:g} rad: a smaller kink is not resolved")
    return th


def tangents(kind: str, theta):
    """(t-, t+) as arrays of shape (..., 2) for impact or pick-up at free-side angle theta in [0, pi)."""
    kind, th = _kind(kind), _angle(theta)
    c, s = np.cos(th), np.sin(th)
    flat = np.stack([np.ones_like(th), np.zeros_like(th)], axis=-1)
    if kind == "impact":
        return np.stack([c, -s], axis=-1), flat
    return flat, np.stack([c, s], axis=-1)


def supplies(kind: str, theta, speed_ratio, sigma_free=1.0, mu=1.0):
    """P, the tensions, [[sigma]] and E (two ways) at a contact point on the plane.

    ``theta`` in [0, pi) is the free-side angle; ``speed_ratio`` >= 0 is |s0'| / sqrt(sigma_free/mu),
    the shock's material speed over the transverse wave speed on the free side; ``sigma_free``
    and ``mu`` are positive.  Arrays broadcast; every value returned is finite.  Raises
    :class:`InadmissibleState` naming the argument otherwise.
    """
    kind, th = _kind(kind), _angle(theta)
    r = _numbers("speed_ratio", speed_ratio)
    if not np.all(np.isfinite(r) & (r >= 0)):
        raise InadmissibleState("the speed_ratio must be finite and >= 0")
    sigma_free, mu = _numbers("sigma_free", sigma_free), _numbers("mu", mu)
    if not np.all(np.isfinite(sigma_free) & (sigma_free > 0)):
        raise InadmissibleState(
            "sigma_free must be finite and > 0: a string carries no compression (the free-side tension)"
        )
    if not np.all(np.isfinite(mu) & (mu > 0)):
        raise InadmissibleState("mu, the mass per length, must be finite and > 0")
    shape = _same_shape(theta=th, speed_ratio=r, sigma_free=sigma_free, mu=mu)
    th, r = np.broadcast_to(th, shape), np.broadcast_to(r, shape)
    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is reported below
        return _supplies(kind, th, r, sigma_free, mu)


def _supplies(kind, th, r, sigma_free, mu):
    sdot = -r * np.sqrt(sigma_free / mu)
    m2 = mu * sdot**2
    t_m, t_p = tangents(kind, th)
    cos = np.cos(th)
    # no tangential reaction: the contact-side effective tension is (sigma_f - mu s0'^2) cos theta
    eff_free = sigma_free - m2
    eff_contact = eff_free * cos
    if kind == "impact":
        eff_m, eff_p = eff_free, eff_contact
    else:
        eff_m, eff_p = eff_contact, eff_free
    sig_m, sig_p = eff_m + m2, eff_p + m2
    half = np.sin(0.5 * th) ** 2  # 1 - cos theta = 2 half, exact at small angles
    # momentum_jump_modified: P = -[[(sigma - mu s0'^2) t]]
    P = -(eff_p[..., None] * t_p - eff_m[..., None] * t_m)
    st = t_p + t_m
    jt2 = 4.0 * half  # |t+ - t-|^2
    st2 = np.sum(st * st, axis=-1)  # = 2 (1 + cos theta) > 0 on [0, pi)
    P_st = np.sum(P * st, axis=-1)
    # [[sigma]] = sigma+ - sigma- = -/+ (sigma_f - mu s0'^2)(1 - cos theta), without cancellation
    jsig = (-1.0 if kind == "impact" else 1.0) * eff_free * 2.0 * half
    E_energy = 0.25 * sdot * jsig * jt2  # energy_measure_final
    E_compat = -0.5 * sdot * P_st * jt2 / st2  # compatibility_relation
    out = {
        "theta": th,
        "speed_ratio": r,
        "sdot": sdot,
        "p": P @ N,
        "P_tangential": P[..., 0],
        "P_dot_sum": P_st,
        "sigma_minus": sig_m,
        "sigma_plus": sig_p,
        "jump_sigma": jsig,
        "E": E_energy,
        "E_compatibility": E_compat,
        "mu_sdot_squared": m2,
    }
    bad = [k for k, v in out.items() if not np.all(np.isfinite(v))]
    if bad:  # an overflow of a huge but finite input
        raise InadmissibleState(f"the supplies overflowed in {bad}: scale speed_ratio, sigma_free or mu down")
    return out


def classify(s: dict, tol: float = 1e-12) -> np.ndarray:
    """Class of each point of :func:`supplies`: no reaction, admissible, injects energy, P = 0.

    p and E are compared with zero relative to their own scales, F sin(theta) and
    |s0'| F sin^4(theta/2) with F = |sigma-| + |sigma+| + mu s0'^2 (E ~ theta^4 as theta -> 0,
    since [[sigma]] and |[[t]]|^2 both vanish like theta^2), so that the class depends neither
    on the units nor on how small the kink angle is; ``tol`` (>= 0) is the relative size below
    which they count as zero.
    """
    tol_arr = _numbers("tol", tol)
    if tol_arr.ndim != 0 or not (math.isfinite(tol_arr) and tol_arr >= 0):
        raise InadmissibleState(f"tol must be a finite number >= 0, got {tol!r}")
    tol = float(tol_arr)
    keys = ("theta", "sdot", "p", "E", "sigma_minus", "sigma_plus", "mu_sdot_squared")
    if not isinstance(s, dict) or not all(k in s for k in keys):
        raise InadmissibleState(f"classify takes the output of supplies(), a dict with {keys}")
    s = {k: _numbers(f"s[{k!r}]", s[k]) for k in keys}
    _same_shape(**s)
    if not all(np.all(np.isfinite(s[k])) for k in keys):
        raise InadmissibleState("classify takes the finite output of supplies()")
    force = np.abs(s["sigma_minus"]) + np.abs(s["sigma_plus"]) + s["mu_sdot_squared"]
    half = np.sin(0.5 * s["theta"]) ** 2
    tiny = np.finfo(float).tiny
    p = s["p"] / np.maximum(force * np.sin(s["theta"]), tiny)
    E = s["E"] / np.maximum(np.abs(s["sdot"]) * force * half * half, tiny)
    out = np.full(p.shape, ADMISSIBLE, dtype=int)
    out[p < -tol] = NO_REACTION
    out[(p >= -tol) & (tol < E)] = INJECTS_ENERGY
    out[np.abs(p) <= tol] = LARIAT
    return out


MAX_ANGLES = 4001  # the n x n maps of sign_map: about 1 GB of arrays at this size


def sign_map(kind: str, n: int = 361):
    """P.{t}/p for every pair of tangent angles (alpha-, alpha+) on a grid of ``n`` angles
    (3 <= n <= MAX_ANGLES) over [0, 2 pi], and which pairs the geometry allows at ``kind``
    ('impact' or 'pickup'): contact side along the plane, free side in the half-space above it."""
    kind = _kind(kind)
    n = count("n", n, 3, InadmissibleState)
    if n > MAX_ANGLES:
        raise InadmissibleState(f"n must be at most {MAX_ANGLES} (the maps are n x n arrays), got {n}")
    a = np.linspace(0.0, 2.0 * np.pi, n)
    am, ap = np.meshgrid(a, a, indexing="ij")
    proj = np.sin(am) + np.sin(ap)  # N.(t+ + t-)
    along = lambda x: np.isclose(np.sin(x), 0.0, atol=np.pi / n)  # noqa: E731
    # impact: the free side arrives from above, t-.N <= 0; pick-up: it leaves upward, t+.N >= 0
    impact = kind == "impact"
    allowed = along(ap) & (np.sin(am) <= 1e-15) if impact else along(am) & (np.sin(ap) >= -1e-15)
    return a, proj, allowed


# ------------------------------------------------------------------------------------------
# the kink criterion on steady arches, and a transient counter-example
# ------------------------------------------------------------------------------------------
def catenary_arch_criterion(froude, theta):
    """Kink criterion at the impact point of a steady axially moving catenary arch.

    In the frame of the free piece the arch is a catenary with effective (static) tension
    tau = sigma - mu T^2 = -mu g a cosh(x/a) < 0 (``prose:steady_catenary_tension`` with the
    factor mu); at the contact angle theta, cosh = 1/cos(theta), so
    sigma- = mu T^2 (1 - 1/(Fr cos theta)) with Fr = T^2/(g a).  Returns the ratio
    |s0'| / sqrt(sigma-/mu) = 1/sqrt(1 - 1/(Fr cos theta)) (> 1: criterion holds).  Raises
    :class:`InadmissibleState` where sigma- <= 0: no steady arch of a string exists there.
    """
    fr, th = _numbers("froude", froude), _numbers("theta", theta)
    if not np.all(np.isfinite(fr) & (fr > 0)) or not np.all((th >= 0) & (th < np.pi / 2)):  # NaN fails too
        raise InadmissibleState("a finite froude > 0 and a contact angle theta in [0, pi/2) are required")
    _same_shape(froude=fr, theta=th)
    with np.errstate(divide="ignore", over="ignore"):
        frac = 1.0 - 1.0 / (fr * np.cos(th))  # sigma- / (mu T^2)
    if not np.all(frac > 0):
        raise InadmissibleState("froude * cos(theta) <= 1: sigma- <= 0, no steady arch of a string")
    return 1.0 / np.sqrt(frac)


def lowering_critical_speed(a_over_h):
    """Quasi-static lowering of a catenary line (horizontal tension H = mu g a, fairlead height h)
    onto the floor: the touchdown point moves materially at |s0'| = h' (h + a)/L_s with
    L_s = sqrt(h^2 + 2 h a), while sigma- = H.  The kink criterion |s0'| > sqrt(H/mu) then holds
    only above the lowering speed returned here, h'_c / sqrt(g h)."""
    r = _numbers("a_over_h", a_over_h)
    if not np.all((r > 0) & np.isfinite(r)):
        raise InadmissibleState(f"a_over_h must be positive and finite, got {a_over_h!r}")
    q = r / (1.0 + r)  # sqrt(r (1 + 2r)) / (1 + r) = sqrt(q (1 + q)), without overflow at large a/h
    return np.sqrt(q * (1.0 + q))
