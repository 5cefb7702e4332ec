"""The axially moving string of the bubble (Fig. 5, ``bubble``): its characteristics, the kinks it
can carry without a reaction, and what becomes of the free pick-up.

Transverse motion.  A string of mass mu per length under tension sigma moving along x at speed U,
with small deflection y(x, t) and gravity -g, obeys in the lab frame (`bulk_momentum_equation`,
linearised)

    mu (d_t + U d_x)^2 y = sigma y_xx - mu g,

with characteristic speeds U -/+ a, a = sqrt(sigma/mu) (:func:`derive_characteristics`).  Its
Riemann invariants R_fast = y_t + (U - a) y_x and R_slow = y_t + (U + a) y_x are carried along
U + a and U - a, each changing at the rate -g.

Kinks.  At a point s0(t) where the tangents jump, with no concentrated reaction P,
`momentum_jump_basis` forces [[sigma]] = 0 and <sigma - mu s0'^2> = 0: the kink moves through the
material at |s0'| = sqrt(sigma/mu), on a characteristic, and `energy_measure_final` gives E = 0
(:func:`derive_kink_conditions`); with a smooth floor the reaction is `projection_momentum`.

The free pick-up (:func:`derive_kink_transport`).  The jump of the bulk equation along a kink that
rides a characteristic gives the evolution of its angle theta (between the floor and the
airborne tangent), with x0'' the lab acceleration of the contact point along the floor:

    d theta/dt = -(g cos(theta) + x0'' sin(theta)) / (2 s0'),

so gravity turns the kink down at a finite rate unless the contact point accelerates backwards
at g cot(theta).  The tension at the contact is the floor side's (:func:`pickup_tension`), which
the straight floor segment behind it sets: sigma0 less mu times its length times its
acceleration.  :func:`compare_pickup` sets the prediction against a run's series.

Bending (:func:`boundary_layer_length`).  A chain with bending stiffness B turns over
ell = sqrt(B/(sigma - mu s0'^2)) at a concentrated force; a chain of links h with joints of
stiffness k has B = k h.  On a characteristic sigma - mu s0'^2 = 0 and that layer does not exist:
the kink spreads instead by dispersion, over (3 B t/(2 mu a))^(1/3) (:func:`dispersive_width`).
"""

from __future__ import annotations

import math

import numpy as np

from replicate.infra.validate import numbers, positive


class MovingStringError(ValueError):
    """An inadmissible argument: a negative tension where a wave speed is asked for, a
    non-positive density, a kink angle outside (0, pi), arrays that do not match."""


def _nonnegative(name: str, v) -> float:
    x = numbers(name, v, MovingStringError)
    if x.ndim != 0 or not (np.isfinite(x) and x >= 0):
        raise MovingStringError(f"{name} must be a finite number >= 0, got {v!r}")
    return float(x)


def _finite(name: str, v) -> np.ndarray:
    x = numbers(name, v, MovingStringError)
    if not np.all(np.isfinite(x)):
        raise MovingStringError(f"{name} must be finite, got {v!r}")
    return x


# --- (a) characteristics and Riemann invariants ------------------------------------------------

def derive_characteristics() -> dict:
    """The linearised lab-frame equation, its characteristic speeds, its Riemann invariants and a
    d'Alembert solution, all derived with sympy.  The ``*_residual`` entries simplify to 0 when
    the claim holds: the invariants' transport (rate -g along their characteristic, on any
    solution) and the d'Alembert solution F(x - (U+a)t) + G(x - (U-a)t) - g t^2/2."""
    import sympy as sp  # in the three derivations alone: the numeric functions never load it

    x, t, U, lam = sp.symbols("x t U lambda", real=True)
    a, g = sp.symbols("a g", positive=True)
    y = sp.Function("y")(x, t)

    def material(f, speed):  # (d_t + speed d_x) f
        return sp.diff(f, t) + speed * sp.diff(f, x)

    pde = material(material(y, U), U) - a**2 * sp.diff(y, x, 2) + g  # = 0 on solutions
    f = sp.Function("f")
    principal = (material(material(f(x - lam * t), U), U) - a**2 * sp.diff(f(x - lam * t), x, 2)).doit()
    symbol = sp.simplify(principal / sp.Subs(sp.diff(f(x), x, 2), x, x - lam * t).doit())
    speeds = sorted(sp.solve(sp.Eq(symbol, 0), lam), key=lambda e: sp.default_sort_key(e))
    r_fast = sp.diff(y, t) + (U - a) * sp.diff(y, x)  # carried on U + a
    r_slow = sp.diff(y, t) + (U + a) * sp.diff(y, x)  # carried on U - a
    fast_residual = sp.simplify(material(r_fast, U + a) - (pde - g))  # transport = pde - g
    slow_residual = sp.simplify(material(r_slow, U - a) - (pde - g))
    F, G = sp.Function("F"), sp.Function("G")
    sol = F(x - (U + a) * t) + G(x - (U - a) * t) - g * t**2 / 2
    dalembert_residual = sp.simplify(pde.subs(y, sol).doit())
    return {"pde": pde, "speeds": speeds, "r_fast": r_fast, "r_slow": r_slow, "fast_residual": fast_residual,
            "slow_residual": slow_residual, "dalembert": sol, "dalembert_residual": dalembert_residual,
            "symbols": {"x": x, "t": t, "U": U, "a": a, "g": g, "y": y}}


def wave_speed(sigma, mu=1.0) -> np.ndarray | float:
    """sqrt(sigma/mu), the transverse wave speed relative to the material; raises where the
    string is slack (sigma < 0): there is no wave speed there."""
    s = _finite("sigma", sigma)
    mu = positive("mu", mu, MovingStringError)
    if np.any(s < 0):
        raise MovingStringError(f"sigma must be >= 0 (a slack string carries no transverse wave), got {sigma!r}")
    out = np.sqrt(s / mu)
    return float(out) if out.ndim == 0 else out


def characteristic_speeds(flow_speed, sigma, mu=1.0) -> tuple:
    """Lab-frame characteristic speeds (U - a, U + a) of a string moving at ``flow_speed`` U."""
    u = _finite("flow_speed", flow_speed)
    a = wave_speed(sigma, mu)
    return u - a, u + a


# --- (b) jump conditions at a kink --------------------------------------------------------------

def derive_kink_conditions() -> dict:
    """The jump conditions at a kink on a smooth floor, with sympy: the floor side tangent e_x
    (index +), the airborne side (cos theta, -sin theta) (index -), material speed v = s0'.

    Returns ``modified_residual`` (`momentum_jump` with `velocity_compatibility` less
    `momentum_jump_modified`), ``basis_residual`` (less `momentum_jump_basis`),
    ``energy_residual`` (`energy_measure_velocity_substituted` less `energy_measure_final`; the
    paper's norm ||.|| is the squared length), all 0 when they hold; ``sigma_plus_smooth_floor``
    (sigma+ with P.e_x = 0), ``reaction_normal`` (P.N then, `projection_momentum`),
    ``free_solutions`` (every (sigma+, v) with P = 0) and ``free_energy`` (E on each)."""
    import sympy as sp

    sp_, sm, v, u1, u2 = sp.symbols("sigma^+ sigma^- v u1 u2", real=True)
    mu = sp.Symbol("mu", positive=True)
    th = sp.Symbol("theta", positive=True)
    tp, tm = sp.Matrix([1, 0]), sp.Matrix([sp.cos(th), -sp.sin(th)])
    jump_t = tp - tm
    vel_m = sp.Matrix([u1, u2])
    vel_p = vel_m - v * jump_t  # velocity_compatibility: [[X_t + s0' X_s]] = 0
    p = -((sp_ * tp + mu * v * vel_p) - (sm * tm + mu * v * vel_m))  # momentum_jump
    p_modified = -((sp_ - mu * v**2) * tp - (sm - mu * v**2) * tm)
    p_basis = -(sp_ - sm) * (tp + tm) / 2 - ((sp_ + sm) - 2 * mu * v**2) * jump_t / 2
    e_raw = v * ((sp_ * tp + sm * tm).dot(jump_t)) / 2
    e_final = v * (sp_ - sm) * jump_t.dot(jump_t) / 4
    smooth = sp.solve(sp.Eq(p_modified[0], 0), sp_)[0]
    normal = sp.simplify(p_modified[1])
    free = sp.solve([p_modified[0], p_modified[1]], [sp_, v], dict=True)
    return {
        "modified_residual": sp.simplify(p - p_modified),
        "basis_residual": sp.simplify(p_modified - p_basis),
        "energy_residual": sp.simplify(sp.expand_trig(e_raw - e_final)),
        "sigma_plus_smooth_floor": smooth,
        "reaction_normal": normal,
        "free_solutions": free,
        "free_energy": [sp.simplify(e_final.subs(s)) for s in free],
        "symbols": {"sigma_plus": sp_, "sigma_minus": sm, "v": v, "mu": mu, "theta": th},
    }


def floor_reaction(sigma_minus, sdot, theta, mu=1.0):
    """P.N = -(sigma- - mu s0'^2) sin(theta) (`projection_momentum`): zero on a characteristic."""
    s, v, th = _finite("sigma_minus", sigma_minus), _finite("sdot", sdot), _finite("theta", theta)
    mu = positive("mu", mu, MovingStringError)
    return -(s - mu * v**2) * np.sin(th)


# --- (c) the free pick-up --------------------------------------------------------------------------

def derive_kink_transport() -> dict:
    """The angle of a kink riding a characteristic, from the jump of the bulk equation
    mu X_tt = (sigma X_s)_s + F along s0(t), with sympy.

    Unknown jumps of the second derivatives [[X_ss]], [[X_st]], [[X_tt]] are eliminated between
    the time derivatives of [[X_s]] and of `velocity_compatibility` ([[X_t]] = -s0' [[X_s]]) and
    the jumped bulk equation with sigma = mu s0'^2 continuous; [[X_ss]] drops out.  The floor side
    (tangent e_x) is straight, its material accelerates along it at A (sigma_s+ = mu A) and the
    floor bears its weight (F+ = 0); the airborne side (cos theta, -sin theta) has F- = -mu g e_y.
    Returns ``theta_rate`` (d theta/dt), ``sigma_s_minus`` (the airborne tension gradient at the
    kink), ``rate_residual`` (theta_rate less -(g cos + x0'' sin)/(2 s0'), x0'' = s0'' + A:
    0 when it holds) and ``linear_slope_rate`` (the small-angle limit for the slope)."""
    import sympy as sp

    t = sp.Symbol("t", real=True)
    mu, g = sp.symbols("mu g", positive=True)
    big_a, sig_s_m = sp.symbols("A sigma_s_minus", real=True)
    th, v = sp.Function("theta")(t), sp.Function("v")(t)
    dth = sp.Symbol("theta_dot")
    xss, xst, xtt, dj = (sp.Matrix(sp.symbols(f"{n}_1 {n}_2", real=True)) for n in ("Xss", "Xst", "Xtt", "dJ"))
    tp, tm = sp.Matrix([1, 0]), sp.Matrix([sp.cos(th), -sp.sin(th)])
    jump_t = tp - tm
    jump_sigma_s_xs = mu * big_a * tp - sig_s_m * tm
    jump_f = sp.Matrix([0, mu * g])  # F+ - F-
    eqs = list(dj - (xst + v * xss))  # d/dt [[X_s]] along s0(t)
    eqs += list(-sp.diff(v, t) * jump_t - v * dj - (xtt + v * xst))  # d/dt [[X_t]] = d/dt(-v [[X_s]])
    eqs += list(mu * xtt - (jump_sigma_s_xs + mu * v**2 * xss + jump_f))  # jumped bulk equation
    sol = sp.solve(eqs, list(dj) + list(xst) + list(xtt), dict=True)[0]
    transport = sp.Matrix([sol[d] for d in dj])  # d[[X_s]]/dt, free of [[X_ss]]
    dj_geometric = sp.diff(jump_t, t).subs(sp.diff(th, t), dth)
    found = sp.solve(list(dj_geometric - transport), [dth, sig_s_m], dict=True)[0]
    x0dd = sp.diff(v, t) + big_a
    claimed = -(g * sp.cos(th) + x0dd * sp.sin(th)) / (2 * v)
    slope = sp.Symbol("J", real=True)
    lin = sp.series(found[dth].subs(th, sp.atan(slope)) * (1 + slope**2), slope, 0, 2).removeO()
    return {"theta_rate": sp.trigsimp(found[dth]), "sigma_s_minus": sp.simplify(found[sig_s_m]),
            "rate_residual": sp.simplify(found[dth] - claimed),
            "xss_free": all(not sp.Matrix([sol[d] for d in dj]).has(s) for s in xss),
            "linear_slope_rate": sp.simplify(lin),
            "symbols": {"t": t, "mu": mu, "g": g, "A": big_a, "theta": th, "v": v, "J": slope}}


def kink_angle_rate(theta, sdot, contact_acceleration, g=1.0):
    """d theta/dt = -(g cos theta + x0'' sin theta)/(2 s0') for a kink on a characteristic
    (:func:`derive_kink_transport`); theta in (0, pi), s0' > 0."""
    th, v, acc = _finite("theta", theta), _finite("sdot", sdot), _finite("contact_acceleration", contact_acceleration)
    g = _nonnegative("g", g)
    if np.any((th <= 0) | (th >= math.pi)):
        raise MovingStringError(f"theta must lie in (0, pi) (a kink, not folded), got {theta!r}")
    if np.any(v <= 0):
        raise MovingStringError(f"sdot must be > 0 (the pick-up point moves into the floor side), got {sdot!r}")
    return -(g * np.cos(th) + acc * np.sin(th)) / (2.0 * v)


def holding_acceleration(theta, g=1.0):
    """The contact point's lab acceleration x0'' = -g cot(theta) at which the kink keeps its angle."""
    th = _finite("theta", theta)
    if np.any((th <= 0) | (th >= math.pi)):
        raise MovingStringError(f"theta must lie in (0, pi), got {theta!r}")
    return -_nonnegative("g", g) / np.tan(th)


def linear_kink_slope(t, wave_speed_t, slope0, g=1.0) -> np.ndarray:
    """The small-angle kink slope J(t) on a characteristic whose wave speed a(t) varies in time
    (a string of uniform tension sigma(t), floor material at rest): J' = -(g + a' J)/(2a), so
    J sqrt(a) = J0 sqrt(a0) - (g/2) int a^(-1/2) dt (trapezoids on the grid ``t``)."""
    t, a = _finite("t", t), _finite("wave_speed_t", wave_speed_t)
    if t.ndim != 1 or t.shape != a.shape or t.size < 2 or np.any(np.diff(t) <= 0):
        raise MovingStringError("t must increase and wave_speed_t must match it, at least two points")
    if np.any(a <= 0):
        raise MovingStringError(f"the wave speed must be > 0, got a minimum of {a.min()!r}")
    j0, g = float(_finite("slope0", slope0)), _nonnegative("g", g)
    inv = 1.0 / np.sqrt(a)
    integral = np.r_[0.0, np.cumsum(np.diff(t) * (inv[1:] + inv[:-1]) / 2.0)]
    return (j0 * math.sqrt(a[0]) - g / 2.0 * integral) * inv


def kink_lifetime(slope0, a, g=1.0) -> float:
    """2 a J0 / g: how long gravity takes to turn a small kink of slope J0 flat at constant a."""
    return 2.0 * positive("a", a, MovingStringError) * positive("slope0", slope0, MovingStringError) / positive(
        "g", g, MovingStringError)


def withdrawal_split(slope_blade, sdot_blade, a) -> tuple[float, float]:
    """A kink of slope J_b passing through the material at s0' = sdot_blade, released at once by
    its support, splits onto the two characteristics (small angles): J_b (1 + s0'/a)/2 rides
    +a (the free pick-up) and J_b (1 - s0'/a)/2 rides -a back into the span."""
    jb = float(_finite("slope_blade", slope_blade))
    v = float(_finite("sdot_blade", sdot_blade))
    a = positive("a", a, MovingStringError)
    return jb * (1 + v / a) / 2.0, jb * (1 - v / a) / 2.0


def pickup_tension(back_tension, floor_length, floor_acceleration, mu=1.0):
    """The tension at the pick-up point from the straight floor segment behind it, held back at
    its far end by ``back_tension``: sigma0 - mu l A (the segment's momentum; A its material's
    acceleration along the floor, toward the far end positive)."""
    s0 = _finite("back_tension", back_tension)
    ell, acc = _finite("floor_length", floor_length), _finite("floor_acceleration", floor_acceleration)
    if np.any(ell < 0):
        raise MovingStringError(f"floor_length must be >= 0, got {floor_length!r}")
    return s0 - positive("mu", mu, MovingStringError) * ell * acc


def local_slope(t, y, span: int = 3) -> np.ndarray:
    """dy/dt by least-squares lines over ``span`` samples either side; NaN where the window
    reaches a non-finite sample or the ends."""
    t, y = _finite("t", t), numbers("y", y, MovingStringError)
    if t.ndim != 1 or t.shape != y.shape:
        raise MovingStringError(f"t and y must be matching 1-d arrays, got {t.shape} and {y.shape}")
    out = np.full(t.shape, np.nan)
    for i in range(span, t.size - span):
        tt, yy = t[i - span:i + span + 1], y[i - span:i + span + 1]
        if np.all(np.isfinite(yy)):
            out[i] = np.polyfit(tt - tt.mean(), yy, 1)[0]
    return out


def compare_pickup(t, s0, x0, theta, sigma_minus, end_x, length, back_tension, mu=1.0, g=1.0, span=3) -> dict:
    """The free pick-up's prediction set against a run, record by record.

    ``t``, the contact's arclength ``s0`` and lab position ``x0``, its measured angle ``theta``
    and airborne tension ``sigma_minus``; ``end_x``, the floor end's lab position (arclength
    ``length``).  The floor segment's velocity v_f and acceleration come from end_x; the
    predicted tension at the contact is :func:`pickup_tension`; the predicted material speed is
    sqrt(that/mu), the lab speed v_f plus it; the predicted angle rate is :func:`kink_angle_rate`
    at that speed with the measured x0''.  Arrays (NaN where a prediction cannot be made)."""
    t = _finite("t", t)
    arrays = {k: numbers(k, v, MovingStringError) for k, v in
              {"s0": s0, "x0": x0, "theta": theta, "sigma_minus": sigma_minus, "end_x": end_x}.items()}
    if any(v.shape != t.shape for v in arrays.values()):
        raise MovingStringError("t, s0, x0, theta, sigma_minus and end_x must have one shape")
    vf = local_slope(t, arrays["end_x"], span)
    af = local_slope(t, vf, span)
    floor_length = positive("length", length, MovingStringError) - arrays["s0"]
    sigma = np.full(t.shape, np.nan)
    known = np.isfinite(af) & np.isfinite(floor_length)
    sigma[known] = pickup_tension(back_tension, floor_length[known], af[known], mu)
    with np.errstate(invalid="ignore"):
        sdot_pred = np.where(sigma >= 0, np.sqrt(np.maximum(sigma, 0.0) / mu), np.nan)
    sdot = local_slope(t, arrays["s0"], span)
    xdot = local_slope(t, arrays["x0"], span)
    xddot = local_slope(t, xdot, span)
    th = arrays["theta"]
    ok = (th > 0) & (th < math.pi) & (sdot_pred > 0) & np.isfinite(xddot)
    rate = np.full(t.shape, np.nan)  # on the characteristic: s0' = sqrt(sigma/mu) from the floor side
    rate[ok] = kink_angle_rate(th[ok], sdot_pred[ok], xddot[ok], g)
    return {"t": t, "floor_velocity": vf, "floor_acceleration": af, "sigma_predicted": sigma,
            "sigma_measured": arrays["sigma_minus"], "sdot_predicted": sdot_pred, "sdot_measured": sdot,
            "lab_speed_predicted": vf + sdot_pred, "lab_speed_measured": xdot, "contact_acceleration": xddot,
            "theta_rate_predicted": rate, "theta_rate_measured": local_slope(t, th, span)}


# --- (d) bending stiffness --------------------------------------------------------------------------

def boundary_layer_length(bending_stiffness, sigma, mu=1.0, sdot=0.0) -> float:
    """ell = sqrt(B/(sigma - mu s0'^2)): the length over which a bending-stiff string turns at a
    concentrated force, material passing through at s0' (B y'''' - (sigma - mu s0'^2) y'' = F delta).
    Raises where sigma - mu s0'^2 <= 0, as on a kink riding a characteristic: there the
    stationary layer does not exist."""
    b = positive("bending_stiffness", bending_stiffness, MovingStringError)
    eff = float(_finite("sigma", sigma)) - positive("mu", mu, MovingStringError) * float(_finite("sdot", sdot)) ** 2
    if not eff > 0:
        raise MovingStringError(f"sigma - mu sdot^2 must be > 0 for a stationary bending layer, got {eff!r}")
    return math.sqrt(b / eff)


def point_turn_angle(s, turn, ell) -> np.ndarray:
    """The exact tangent angle of the linear beam-string turned by ``turn`` at a point force at
    s = 0, measured from the mean direction: (turn/2) sign(s) (1 - exp(-|s|/ell))."""
    s = _finite("s", s)
    ell = positive("ell", ell, MovingStringError)
    return float(_finite("turn", turn)) / 2.0 * np.sign(s) * (1.0 - np.exp(-np.abs(s) / ell))


def half_turn_length(ell) -> float:
    """Arclength from the force within which each side completes half its turn: ell ln 2."""
    return positive("ell", ell, MovingStringError) * math.log(2.0)


def joint_bending_stiffness(joint_stiffness, link_length) -> float:
    """B = k h for links of length h joined by torsion springs of stiffness k (moment k dphi,
    curvature dphi/h)."""
    return positive("joint_stiffness", joint_stiffness, MovingStringError) * positive(
        "link_length", link_length, MovingStringError)


def discrete_layer_length(bending_stiffness, sigma, link_length, mu=1.0, sdot=0.0) -> float:
    """The decay length of the same layer on a chain of links h: the joint angles fall by
    exp(-h/ell_h) per link, 2 cosh(h/ell_h) - 2 = (h/ell)^2; ell_h -> ell as h/ell -> 0."""
    ell = boundary_layer_length(bending_stiffness, sigma, mu, sdot)
    h = positive("link_length", link_length, MovingStringError)
    return h / math.acosh(1.0 + 0.5 * (h / ell) ** 2)


def lock_turn_length(turn, link_length, lock_angle) -> float:
    """The least arclength over which a chain whose joints lock at ``lock_angle`` can turn by
    ``turn``: turn / lock_angle links (a kink sharper than the lock is spread at least this far)."""
    turn = positive("turn", turn, MovingStringError)
    lock = positive("lock_angle", lock_angle, MovingStringError)
    return math.ceil(turn / lock - 1e-12) * positive("link_length", link_length, MovingStringError)


def _airy_integral(x: np.ndarray) -> np.ndarray:
    """int_{-inf}^x Ai(w) dw (int_{-inf}^0 Ai = 2/3, int_0^inf Ai = 1/3)."""
    from scipy.special import itairy

    x = np.asarray(x, float)
    out = np.empty_like(x)
    pos = x >= 0
    out[pos] = 2.0 / 3.0 + itairy(x[pos])[0]
    out[~pos] = 2.0 / 3.0 - itairy(-x[~pos])[2]
    return out


def dispersive_width(bending_stiffness, wave_speed_, t, mu=1.0) -> float:
    """lambda = (3 B t / (2 mu a))^(1/3): the width over which a bending-stiff string spreads a
    kink riding its characteristic a for a time t (omega = a k + B k^3/(2 mu a) + ...)."""
    b = positive("bending_stiffness", bending_stiffness, MovingStringError)
    a = positive("wave_speed", wave_speed_, MovingStringError)
    t = positive("t", t, MovingStringError)
    return (3.0 * b * t / (2.0 * positive("mu", mu, MovingStringError) * a)) ** (1.0 / 3.0)


def dispersive_kink_slope(xi, t, slope_jump, bending_stiffness, wave_speed_, mu=1.0) -> np.ndarray:
    """The slope about a kink of slope ``slope_jump`` (slope -J behind, 0 ahead) released at t = 0
    on a free beam-string and carried at +a: -J int_{-inf}^{-xi/lambda} Ai, xi = s - a t (the
    Airy precursor runs ahead, lambda = :func:`dispersive_width`; valid while lambda >> sqrt(B/sigma))."""
    lam = dispersive_width(bending_stiffness, wave_speed_, t, mu)
    return -float(_finite("slope_jump", slope_jump)) * _airy_integral(-_finite("xi", xi) / lam)


def chain_dispersion(bending_stiffness, wave_speed_, link_length, mu=1.0) -> float:
    """beta in omega = a k + beta k^3 + ... for a chain of links h with bending stiffness B, at the
    wave speed a: B/(2 mu a) from the bending, -a h^2/24 from the links (a lattice of point
    masses carries omega = (2a/h) sin(kh/2)).  Negative: short waves lag, the ripples trail
    behind a kink; positive: they run ahead, into the floor side.  Zero at B = mu a^2 h^2/12."""
    b = _nonnegative("bending_stiffness", bending_stiffness)
    a = positive("wave_speed", wave_speed_, MovingStringError)
    h = _nonnegative("link_length", link_length)
    return b / (2.0 * positive("mu", mu, MovingStringError) * a) - a * h * h / 24.0


def chain_dispersive_width(bending_stiffness, wave_speed_, link_length, t, mu=1.0) -> float:
    """(3 |beta| t)^(1/3) (:func:`chain_dispersion`): the Airy width over which a chain spreads a
    kink riding its characteristic for a time t; with B = 0, (a h^2 t/8)^(1/3), which falls like
    N^(-2/3), and with h = 0, :func:`dispersive_width`.  Raises where beta = 0."""
    beta = chain_dispersion(bending_stiffness, wave_speed_, link_length, mu)
    if beta == 0:
        raise MovingStringError("the bending and the links' dispersion cancel (beta = 0): no Airy width")
    return (3.0 * abs(beta) * positive("t", t, MovingStringError)) ** (1.0 / 3.0)


def airy_step_width(low=0.1, high=0.9) -> float:
    """The arclength, in units of the Airy width lambda, over which the step int_{-inf}^x Ai rises
    from ``low`` to ``high`` on its monotone side (x > -2.338, the first zero of Ai): the 10-90 %
    width of a dispersed kink is this times lambda."""
    from scipy.optimize import brentq
    from scipy.special import ai_zeros

    lo, hi = _finite("low", low), _finite("high", high)
    if not 0 < lo < hi < 1:
        raise MovingStringError(f"low and high must satisfy 0 < low < high < 1, got {low!r}, {high!r}")
    edge = float(ai_zeros(1)[0][0])  # F is monotone from here on, rising from its least value to 1
    if not _airy_integral(np.array([edge]))[0] < lo:
        raise MovingStringError(f"the Airy step starts above low = {low!r} on its monotone side")

    def at(level):
        return brentq(lambda x: _airy_integral(np.array([x]))[0] - level, edge, 20.0, xtol=1e-13)

    return float(at(float(hi)) - at(float(lo)))
