"""The falling folded chain of appendix B, as a discrete chain (issue scene 1).

A chain of N links, length L, pinned at node 0, is released from rest folded in two: the pinned
arm hangs straight down, the free arm runs straight up at a horizontal gap delta from it, and the
two are joined at the bottom by a half circle of diameter delta.  The free end starts level with
the pinned one, to within what the fold's chords save on its arcs.  Every link is exactly L/N
long (the nodes are one chord apart along that line), so the start is a state of rigid links
(RATTLE) and of taut string links (Moreau-Jean) alike.  Units L = g = mu = 1.

The measured quantity is t09, the time for the free end to fall 0.9 L, over the free-fall time
sqrt(1.8 L/g); the continuum of appendix B gives it for every f in closed form
(:func:`continuum_t09_over_freefall`), and :func:`effective_f` inverts that: the f whose
continuum falls 0.9 L in the same time.
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.optimize import brentq

from replicate.chain import ChainError, ChainModel, simulate
from replicate.continuum import folded_chain
from replicate.infra.result import Result
from replicate.infra.validate import count, positive

DROP = 0.9  # the tip drop at which the fall is timed, a fraction of L
SUPPORT_DROPS = (0.25, 0.5, 0.75)  # tip drops (fractions of L) at which the support force is compared
FRAME_DT = 0.02  # time between the frames kept (sqrt(L/g))
FRAME_NODES = 200  # at most this many nodes a frame
FREEFALL_09 = math.sqrt(2.0 * DROP)  # free-fall time through 0.9 L, units sqrt(L/g)


class FoldedDiscreteError(ValueError):
    """An inadmissible parameter of the discrete folded chain."""


def _curve(s: float, gap: float, arm: float) -> tuple[float, float]:
    """The folded centre line at arc length s: down from (0, 0), a half circle of diameter
    ``gap``, then up at x = gap (continued past the free end's level as far as needed)."""
    r = gap / 2.0
    if s <= arm:
        return 0.0, -s
    if s <= arm + math.pi * r:
        phi = (s - arm) / r
        return r - r * math.cos(phi), -arm - r * math.sin(phi)
    return gap, -arm + (s - arm - math.pi * r)


def folded_positions(n_links: int, gap: float) -> np.ndarray:
    """Nodes along the folded centre line with every link exactly L/N long: each node is the point
    of the line one link length (a chord, not an arc) beyond the last.  (N+1, 2), units L = 1."""
    n = count("n_links", n_links, 2, FoldedDiscreteError)
    gap = positive("gap", gap, FoldedDiscreteError)
    h, arc = 1.0 / n, math.pi * gap / 2.0
    arm = (1.0 - arc) / 2.0
    if arm <= 0:
        raise FoldedDiscreteError(f"gap = {gap} L leaves no straight arms: the half circle alone is {arc:.3g} L")
    pts, s = [(0.0, 0.0)], 0.0
    for _ in range(n):
        px, py = pts[-1]

        def excess(t, px=px, py=py):
            qx, qy = _curve(t, gap, arm)
            return math.hypot(qx - px, qy - py) - h

        s = s + h if excess(s + h) > -1e-15 else brentq(excess, s + h, s + 4.0 * h, xtol=1e-15)
        pts.append(_curve(s, gap, arm))
    return np.array(pts)


def continuum_t09_over_freefall(f: float) -> float:
    """t(0.9 L)/t_freefall(0.9 L) of the continuum with dissipation f: the tip drop l - 2y reaches
    0.9 l at falling length y = 0.05 l (shock_governing_equation, closed form)."""
    t = folded_chain.exact_at_falling_length(f, np.array([(1.0 - DROP) / 2.0]))["t"][0]
    return float(t / FREEFALL_09)


def continuum_support(f: float, drops) -> np.ndarray:
    """The continuum's force on the support (units mu g L) where the tip has dropped ``drops``
    (fractions of L): (1 + f) u^2 + s0 at falling length (1 - drop)/2 (appendix B)."""
    y = (1.0 - np.asarray(drops, float)) / 2.0
    return folded_chain.exact_at_falling_length(f, y)["support_force"]


def effective_f(t09_over_freefall: float) -> float | None:
    """The f in [0, 1] whose continuum falls 0.9 L in the same time; None outside the family
    (faster than f = 0 or slower than free fall)."""
    lo, hi = continuum_t09_over_freefall(0.0), continuum_t09_over_freefall(1.0)
    if not lo <= t09_over_freefall <= hi:
        return None
    return float(brentq(lambda f: continuum_t09_over_freefall(f) - t09_over_freefall, 0.0, 1.0, xtol=1e-12))


def family_note(t09_over_freefall: float) -> str | None:
    """Why the effective f is None: the time lies outside the family [f = 0, f = 1] of
    :func:`continuum_t09_over_freefall` (by how much, signed); None inside it."""
    lo, hi = continuum_t09_over_freefall(0.0), continuum_t09_over_freefall(1.0)
    if t09_over_freefall < lo:
        return f"faster than f = 0 by {lo - t09_over_freefall:.3g} (t09/t_ff): outside the f-family"
    if t09_over_freefall > hi:
        return f"slower than f = 1 (free fall) by {t09_over_freefall - hi:.3g} (t09/t_ff): outside the f-family"
    return None


def release_acceleration(n_links: int, gap: float, t_fit: float = 0.004, dt: float = 1e-5) -> float:
    """The free end's acceleration at release over g, minus 1, of the discrete chain (RATTLE):
    the t^2 coefficient of a fit of the tip drop by t^2, t^3, t^4 over the first ``t_fit``
    (short beside the fold's time sqrt(gap/2g)).  The continuum's value is
    :func:`replicate.chain_scenes.folded_gap.release_pull`; Calkin and March's is 0."""
    x0 = folded_positions(n_links, gap)
    t_fit, dt = positive("t_fit", t_fit, FoldedDiscreteError), positive("dt", dt, FoldedDiscreteError)
    if t_fit < 10 * dt:
        raise FoldedDiscreteError(f"t_fit = {t_fit} must hold at least 10 steps of dt = {dt}")
    model = ChainModel(n_links, links="rigid").with_pin(0)
    r = simulate(model, model.state(x0), t_fit, dt, method="rattle")
    if not r.success:
        raise FoldedDiscreteError(f"the release did not step to t_fit = {t_fit}: {r.message}")
    t, drop = r.t, x0[-1, 1] - r.x[:, -1, 1]
    coef = np.linalg.lstsq(np.stack([t**2, t**3, t**4], axis=1), drop, rcond=None)[0]
    return float(2.0 * coef[0] / model.gravity - 1.0)


class FallResult(Result):
    """Result of :func:`fall`: ``t``, ``tip_drop`` (fraction of L), ``energy_lost`` (fraction of
    the potential energy released so far); ``t09_over_freefall`` and ``f_effective`` (None if the
    tip never fell 0.9 L, or outside the family: ``f_effective_note`` says why); ``success`` (t09
    was measured), ``completed`` (the run reached its end;
    the chain whips as the tip reaches the bottom), ``message``, ``steps``, ``substepped_pieces``,
    ``wall_time_s``, ``length_error`` (worst); ``support_force`` at the records (the pinned
    link's tension and the pinned node's weight, units mu g L), ``support_at_drops`` (at
    SUPPORT_DROPS) and its relative difference from the continuum at f = 0 and at the effective
    f; ``frames`` (t, x, y at every FRAME_DT, at most FRAME_NODES nodes)."""


SCHEMES = {"moreau": "string", "moreau-rigid": "rigid", "rattle": "rigid"}  # scheme: links


def _at_drops(tip: np.ndarray, values: np.ndarray, window: float = 0.02) -> np.ndarray | None:
    """The mean of ``values`` over the records where the tip drop is within ``window`` of each of
    SUPPORT_DROPS (the discrete force rings at the link frequency), while the tip first falls (not
    as it rebounds after the whip); None if the tip never got there."""
    reached = np.nonzero(tip >= DROP)[0]
    falling = np.arange(tip.size) < (reached[0] if reached.size else tip.size)
    out = []
    for d in SUPPORT_DROPS:
        sel = falling & (np.abs(tip - d) <= window)
        if not sel.any():
            return None
        out.append(float(np.mean(values[sel])))
    return np.array(out)


def fall(n_links: int, gap: float, dt: float, scheme: str = "moreau", max_halvings: int = 3) -> FallResult:
    """Release the folded chain and follow it for 1.2 times the free fall of its length (or until
    the run stops).  ``scheme``: ``moreau`` (string links), ``moreau-rigid`` or ``rattle``."""
    if scheme not in SCHEMES:
        raise FoldedDiscreteError(f"scheme must be one of {sorted(SCHEMES)}, got {scheme!r}")
    x0 = folded_positions(n_links, gap)
    model = ChainModel(n_links, links=SCHEMES[scheme]).with_pin(0)
    try:
        state = model.state(x0)
    except ChainError as exc:
        raise FoldedDiscreteError(f"the folded start is not a state of {scheme} links: {exc}") from exc
    start = time.perf_counter()
    t_end = 1.2 * math.sqrt(2.0)  # longer than the free fall of the whole length
    steps = round(t_end / positive("dt", dt, FoldedDiscreteError))
    method = "rattle" if scheme == "rattle" else "moreau"
    _, pe0 = model.energies(x0, np.zeros_like(x0))
    # in pieces, keeping only what is measured: the records of a whole run at N = 800 would
    # take a gigabyte
    every = max(1, round(FRAME_DT / dt))
    stride = max(1, n_links // FRAME_NODES)
    support0 = model.mass[0] * model.gravity

    def keep(p):
        return {"tip": x0[-1, 1] - p.x[:, -1, 1], "ke": p.kinetic_energy, "pe": p.potential_energy,
                "support": p.tension[:, 0] + support0, "frame_t": p.t[every - 1 :: every],
                "frame_x": p.x[every - 1 :: every, ::stride, 0], "frame_y": p.x[every - 1 :: every, ::stride, 1]}

    r = simulate(model, state, steps * dt, dt, method=method, max_halvings=max_halvings, keep=keep)
    ok, message, done, substepped = r.success, r.message, r.steps, r.substepped_pieces
    worst = float(r.length_error.max(initial=0.0))
    t, tip, ke, pe = r.t, r.tip, r.ke, r.pe
    released = pe0 - pe
    lost = np.where(released > 1e-12, 1.0 - ke / np.maximum(released, 1e-300), 0.0)
    reached = np.nonzero(tip >= DROP)[0]
    t09 = None
    if reached.size:
        i = int(reached[0])
        t_prev, d_prev = (t[i - 1], tip[i - 1]) if i > 0 else (0.0, 0.0)
        t09 = float(t_prev + (DROP - d_prev) * (t[i] - t_prev) / (tip[i] - d_prev))
    ratio = None if t09 is None else t09 / FREEFALL_09
    f_eff = None if ratio is None else effective_f(ratio)
    note = "the tip never fell 0.9 L" if ratio is None else family_note(ratio)
    support_at = _at_drops(tip, r.support) if t09 is not None else None
    rel = {}
    for name, f in (("f0", 0.0), ("f_effective", f_eff)):
        known = support_at is not None and f is not None
        rel[name] = float(np.max(np.abs(support_at / continuum_support(f, SUPPORT_DROPS) - 1))) if known else None
    if t09 is None:
        message = f"the tip never fell {DROP} L ({message})"
    elif not ok:
        message = f"t(0.9 L) measured; the run stopped later: {message}"
    return FallResult(
        t=t,
        tip_drop=tip,
        energy_lost=lost,
        t09_over_freefall=ratio,
        f_effective=f_eff,
        f_effective_note=note,
        support_force=r.support,
        support_at_drops=None if support_at is None else support_at.tolist(),
        support_rel_diff_f0=rel["f0"],
        support_rel_diff_f_effective=rel["f_effective"],
        frames={"t": r.frame_t, "x": r.frame_x, "y": r.frame_y},
        energy_lost_at_09=None if t09 is None else float(np.interp(t09, t, lost)),
        success=t09 is not None,  # the measurement: the tip fell 0.9 L
        completed=ok,  # the whole run, to 1.2 times the free fall of the length
        message=message,
        steps=done,
        substepped_pieces=substepped,
        wall_time_s=time.perf_counter() - start,
        length_error=worst,
    )
