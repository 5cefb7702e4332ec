"""Probes of the public functions at their extremes, as a user would call them.

Each row is a call and what it must give: the module's error with a message that names the
argument (:class:`Refused`), an exit of the command line naming it (:class:`Exits`), or a finite
answer equal to a value from an independent route (:class:`Equals`): a closed form, a series
derived by hand, or mpmath on another formula at raised precision.  Most rows failed on the
code before the checks they probe were added (a raw exception, a silent wrong value or NaN); the
rest pin a documented answer or refusal at the same extremes.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest

from replicate import cli
from replicate.chain_scenes import contact_points as cp
from replicate.chain_scenes import touchdown as td
from replicate.continuum import admissibility as ad
from replicate.continuum import folded_chain as fc
from replicate.continuum import peeling as pe
from replicate.continuum import steady_arch as sa
from replicate.infra import paper


@dataclass(frozen=True)
class Refused:
    """The call raises ``error`` whose message matches ``names`` (the argument)."""

    error: type[Exception]
    names: str


@dataclass(frozen=True)
class Exits:
    """The command line exits with ``code`` and says ``names`` on stderr."""

    code: int
    names: str


@dataclass(frozen=True)
class Equals:
    """``read(result)`` equals ``reference()`` to ``rel`` (and ``abs``; arrays elementwise, finite)."""

    read: Callable
    reference: Callable
    rel: float
    abs: float = 0.0


# ------------------------------------------------------------------------------------------
# independent references
# ------------------------------------------------------------------------------------------
def kendall_catalan(theta: float, lam: float, dps: int = 60):
    """Kendall's root as its series in 1/lambda, derived by hand: with x = 1/(2 lambda a^2),
    phi = (1/a) * 2/(1 + sqrt(1 + 4x)) = (1/a) sum_n C_n (-x)^n (C_n the Catalan numbers,
    the generating function C(z) = 2/(1 + sqrt(1 - 4z)) at z = -x); converges for 4x < 1."""
    with mp.workdps(dps):
        a = 2 * mp.sin(mp.mpf(theta) / 2) ** 2
        x = 1 / (2 * mp.mpf(lam) * a * a)
        assert 4 * x < 1
        total, term, n = mp.mpf(0), mp.mpf(1), 0
        while abs(term) > mp.mpf(10) ** (-dps - 5) * abs(total) or n == 0:
            total += term
            term *= -x * 2 * (2 * n + 1) / (n + 2)  # C_{n+1}/C_n = 2(2n + 1)/(n + 2)
            n += 1
        return total / a


def kendall_textbook(theta: float, lam: float):
    """Kendall's root in the textbook form lambda (sqrt(a^2 + 2/lambda) - a), a = 1 - cos theta,
    at a precision raised by the digits that each cancellation loses (2 log10(1/theta) in
    1 - cos theta, log10(lambda a^2) in the root)."""
    lost = 2 * max(0.0, math.log10(1 / theta)) + max(0.0, math.log10(lam))
    with mp.workdps(50 + int(lost) + 20):
        a = 1 - mp.cos(mp.mpf(theta))
        lam = mp.mpf(lam)
        return +(lam * (mp.sqrt(a * a + 2 / lam) - a))


def catenary_parameter_mp(height: float):
    """a with H = a (cosh(1/(2a)) - 1), by mpmath's root finder on ln b, b = 1/(2a)."""
    with mp.workdps(40):
        H = mp.mpf(height)
        guess = mp.log(4 * H) if H < 1 else mp.log(mp.log(4 * H) + mp.log(mp.log(4 * H)))
        lnb = mp.findroot(lambda s: mp.log(mp.sinh(mp.exp(s) / 2) ** 2) - s - mp.log(H), guess)
        return 1 / (2 * mp.exp(lnb))


def _elastic_correction(theta: float) -> Callable:
    """phi -> (1/a - phi) a, the relative gap of phi below the inextensible law, at 80 digits."""
    def read(phi):
        with mp.workdps(80):
            a = 2 * mp.sin(mp.mpf(theta) / 2) ** 2
            return (1 / a - phi) * a
    return read


def _first_term(theta: float, lam: float) -> Callable:
    """The series' first correction, x = 1/(2 lambda a^2), less its second, 2 x^2."""
    def reference():
        with mp.workdps(80):
            x = 1 / (2 * mp.mpf(lam) * (2 * mp.sin(mp.mpf(theta) / 2) ** 2) ** 2)
            return x - 2 * x * x
    return reference


# ------------------------------------------------------------------------------------------
# fixtures of the probes
# ------------------------------------------------------------------------------------------
def _line_nodes(angle: float, n: int = 11, on_floor: int = 5, h: float = 0.1) -> np.ndarray:
    """Nodes along the floor to node ``on_floor - 1``, then straight up at ``angle``."""
    x = np.zeros((n, 2))
    for k in range(1, n):
        step = (h, 0.0) if k < on_floor else (h * math.cos(angle), h * math.sin(angle))
        x[k] = x[k - 1] + step
    return x


def _bad_tex(tmp):
    p = tmp / "latin1.tex"
    p.write_bytes("\\begin{document} Caf\xe9 \\end{document}".encode("latin-1"))
    return p


def _good_tex(tmp):
    p = tmp / "paper.tex"
    p.write_text("\\begin{document}\n\\begin{equation}a=b\\label{x}\\end{equation}\n\\end{document}\n",
                 encoding="utf-8")
    return p


T16 = 1e16 + np.array([0.0, 1.0, 2.0])  # 1e16 + 1 rounds to 1e16: two of these times are one
X30 = _line_nodes(math.pi / 6)
TIMES = np.linspace(0.0, 1.0, 11)
IMP, WEIGHT = np.ones(11), np.ones(11)
_ARCH = sa.solve_arch(0.3, tol=1e-8)

P, A, S, F, T, C = pe.InadmissiblePeel, ad.InadmissibleState, sa.ArchError, fc.FoldedChainError, td.TouchdownError, \
    cp.ContactError
PP = paper.PaperError

PROBES = {
    # --- peeling: the 50-digit reference cancelled at large stiffness (8.16864 at 1e50, 0 beyond)
    "kendall_force_mp(0.5, 1e50)": (lambda tmp: pe.kendall_force_mp(0.5, 1e50),
                                    Equals(float, lambda: kendall_catalan(0.5, 1e50), 1e-15)),
    "kendall_force_mp(0.5, 1e50) to 45 digits": (lambda tmp: pe.kendall_force_mp(0.5, 1e50),
                                                 Equals(lambda v: v, lambda: kendall_catalan(0.5, 1e50), 1e-45)),
    "kendall_force_mp(0.5, 1e60)": (lambda tmp: pe.kendall_force_mp(0.5, 1e60),
                                    Equals(lambda v: v, lambda: kendall_catalan(0.5, 1e60), 1e-45)),
    "kendall_force_mp(1.0, 1e300)": (lambda tmp: pe.kendall_force_mp(1.0, 1e300),
                                     Equals(lambda v: v, lambda: kendall_catalan(1.0, 1e300), 1e-45)),
    "kendall_force_mp(1.0, 1e300) textbook": (lambda tmp: pe.kendall_force_mp(1.0, 1e300),
                                              Equals(lambda v: v, lambda: kendall_textbook(1.0, 1e300), 1e-45)),
    "kendall_force_mp(0.5, 1e50, dps=70) sees the elastic correction": (
        lambda tmp: pe.kendall_force_mp(0.5, 1e50, dps=70), Equals(_elastic_correction(0.5), _first_term(0.5, 1e50),
                                                                   1e-15)),
    "kendall_force_mp(1e-20, 1e80): small angle, large stiffness": (
        lambda tmp: pe.kendall_force_mp(1e-20, 1e80),
        Equals(lambda v: v, lambda: kendall_textbook(1e-20, 1e80), 1e-45)),
    "kendall_force_mp(1e-8, 1e12) textbook": (
        lambda tmp: pe.kendall_force_mp(1e-8, 1e12), Equals(lambda v: v, lambda: kendall_textbook(1e-8, 1e12), 1e-45)),
    "kendall_force_mp(1.0, 10.0, dps=10**7)": (lambda tmp: pe.kendall_force_mp(1.0, 10.0, 10**7), Refused(P, "dps")),
    # --- peeling: shapes that do not broadcast
    "kendall_force(3 angles, 2 stiffnesses)": (lambda tmp: pe.kendall_force(np.ones(3), np.ones(2)),
                                               Refused(P, "theta.*stiffness")),
    "kendall_gap(3 angles, 2 stiffnesses)": (lambda tmp: pe.kendall_gap(np.ones(3), np.ones(2)),
                                             Refused(P, "theta.*stiffness")),
    "inertial_force(3 angles, 2 m)": (lambda tmp: pe.inertial_force(np.ones(3), np.ones(2)), Refused(P, "theta.*m")),
    "adhesion_at_given_pull(3 angles, 2 beta)": (lambda tmp: pe.adhesion_at_given_pull(np.ones(3), np.zeros(2)),
                                                 Refused(P, "theta.*beta")),
    "kendall_force(column of angles, row of stiffnesses) broadcasts": (
        lambda tmp: pe.kendall_force(np.array([[0.5], [1.0]]), np.array([1e50, 1e300])),
        Equals(lambda v: v, lambda: 1.0 / (2.0 * np.sin(np.array([[0.5], [1.0]]) / 2) ** 2) * np.ones(2), 1e-15)),
    # --- admissibility
    "sign_map('Impact', 37)": (lambda tmp: ad.sign_map("Impact", 37), Refused(A, "kind")),
    "sign_map('slide')": (lambda tmp: ad.sign_map("slide"), Refused(A, "kind")),
    "sign_map('impact', 0)": (lambda tmp: ad.sign_map("impact", 0), Refused(A, "n must")),
    "sign_map('impact', 2.5)": (lambda tmp: ad.sign_map("impact", 2.5), Refused(A, "n must")),
    "sign_map('impact', True)": (lambda tmp: ad.sign_map("impact", True), Refused(A, "n must")),
    "sign_map('impact', 5): N.(t+ + t-) on the quarter turns": (
        lambda tmp: ad.sign_map("impact", 5),
        Equals(lambda out: out[1], lambda: np.add.outer([0, 1, 0, -1, 0], [0, 1, 0, -1, 0]), 1e-15, 1e-15)),
    "supplies(3 angles, 2 speed ratios)": (lambda tmp: ad.supplies("impact", np.full(3, 0.5), np.ones(2)),
                                           Refused(A, "theta.*speed_ratio")),
    "supplies(3 angles, 2 free-side tensions)": (
        lambda tmp: ad.supplies("impact", np.full(3, 0.5), 1.0, np.ones(2)), Refused(A, "sigma_free")),
    "supplies(2 free-side tensions): p = (mu s0'^2 - sigma_f) sin theta": (
        lambda tmp: ad.supplies("impact", 0.5, 1.3, np.array([1.0, 4.0])),
        Equals(lambda s: s["p"], lambda: 0.69 * np.array([1.0, 4.0]) * math.sin(0.5), 1e-14)),
    "impact_kinematics(3 T2, 2 V)": (lambda tmp: ad.impact_kinematics(np.ones(3), np.ones(2)), Refused(A, "T2.*V")),
    "catenary_arch_criterion(3 Froude, 2 angles)": (
        lambda tmp: ad.catenary_arch_criterion(np.full(3, 2.0), np.full(2, 0.3)), Refused(A, "froude.*theta")),
    "impact_kinematics(1e308, 1e308)": (lambda tmp: ad.impact_kinematics(1e308, 1e308), Refused(A, "T2 \\+ V")),
    "pickup_kinematics(1e308, 1e308)": (lambda tmp: ad.pickup_kinematics(1e308, 1e308), Refused(A, "T1 \\+ V")),
    "catenary_arch_criterion(froude=inf)": (lambda tmp: ad.catenary_arch_criterion(math.inf, 0.3),
                                            Refused(A, "finite froude")),
    "classify(None)": (lambda tmp: ad.classify(None), Refused(A, "supplies")),
    "classify(p a string)": (lambda tmp: ad.classify({**ad.supplies("impact", 0.5, 2.0), "p": "x"}), Refused(A, "'p'")),
    "classify(p and E of other shapes)": (
        lambda tmp: ad.classify({**ad.supplies("impact", 0.5, 2.0), "p": np.ones(3), "E": np.ones(2)}),
        Refused(A, "p \\(3,\\).*E \\(2,\\)")),
    # --- steady arches
    "solve_arch(1.0, tol=10)": (lambda tmp: sa.solve_arch(1.0, tol=10), Refused(S, "tol")),
    "solve_arch(1.0, tol=1e-20)": (lambda tmp: sa.solve_arch(1.0, tol=1e-20), Refused(S, "tol")),
    "solve_arch(1.0, nodes=300000)": (lambda tmp: sa.solve_arch(1.0, nodes=300_000), Refused(S, "nodes must")),
    "solve_arch(1.0, tol=1e-2): tau- = -(a + H)": (
        lambda tmp: sa.solve_arch(1.0, tol=1e-2),
        Equals(lambda r: r.tau_minus, lambda: -(float(catenary_parameter_mp(1.0)) + 1.0), 1e-2)),
    "solve_arch(1.0, tol=1e-2) meets its tol": (lambda tmp: sa.solve_arch(1.0, tol=1e-2),
                                                Equals(lambda r: r.catenary_error <= 1e-2, lambda: True, 0)),
    "catenary_parameter(1e300)": (lambda tmp: sa.catenary_parameter(1e300), Refused(S, "height")),
    "catenary_parameter(1e-300)": (lambda tmp: sa.catenary_parameter(1e-300), Refused(S, "height")),
    "catenary_parameter(1e-100)": (lambda tmp: sa.catenary_parameter(1e-100),
                                   Equals(lambda v: v, lambda: float(catenary_parameter_mp(1e-100)), 1e-14)),
    "catenary_parameter(1e100)": (lambda tmp: sa.catenary_parameter(1e100),
                                  Equals(lambda v: v, lambda: float(catenary_parameter_mp(1e100)), 1e-14)),
    "criterion_ratio(arch, [2.0])": (lambda tmp: sa.criterion_ratio(_ARCH, [2.0]), Refused(S, "flow_speed")),
    "minimum_flow_speed(None)": (lambda tmp: sa.minimum_flow_speed(None), Refused(S, "arch must")),
    "criterion_ratio(a dict, 2.0)": (lambda tmp: sa.criterion_ratio({"tau_minus": -1.0}, 2.0), Refused(S, "arch must")),
    "criterion_margin(None, 2.0)": (lambda tmp: sa.criterion_margin(None, 2.0), Refused(S, "arch must")),
    # --- the folded chain
    "solve(complex f)": (lambda tmp: fc.solve(np.complex128(0.5 + 1j)), Refused(F, "parameter f")),
    "solve('0.5')": (lambda tmp: fc.solve("0.5"), Refused(F, "parameter f")),
    "solve(Fraction(1, 2))": (lambda tmp: fc.solve(Fraction(1, 2)), Refused(F, "parameter f")),
    "solve([0.5])": (lambda tmp: fc.solve([0.5]), Refused(F, "parameter f")),
    "solve(float32 0.5): the fall time": (lambda tmp: fc.solve(np.float32(0.5), n_output=5, n_end=0),
                                          Equals(lambda r: r.fall_time, lambda: float(fc.fall_time_quadrature(0.5)),
                                                 1e-14)),
    "solve(t_eval from 1e16, times that round to one)": (
        lambda tmp: fc.solve(0.5, length=1e50, gravity=1e-50, t_eval=T16), Refused(F, "t_eval")),
    "solve(t_eval repeated)": (lambda tmp: fc.solve(0.5, t_eval=[0.2, 0.2]), Refused(F, "t_eval")),
    "solve(t_eval decreasing)": (lambda tmp: fc.solve(0.5, t_eval=[0.3, 0.1]), Refused(F, "t_eval")),
    "solve(t_eval of strings)": (lambda tmp: fc.solve(0.5, t_eval=["0.1"]), Refused(F, "t_eval")),
    "solve(t_eval from 1e16 s): tip drop g t^2/2": (
        lambda tmp: fc.solve(0.5, length=1e50, gravity=1e-50, t_eval=[1e16, 2e16]),
        Equals(lambda r: r.tip_drop, lambda: 0.5e-50 * np.array([1e16, 2e16]) ** 2, 1e-12)),
    "exact_at_falling_length(0.5, ['0.3'])": (lambda tmp: fc.exact_at_falling_length(0.5, ["0.3"]),
                                              Refused(F, "falling length")),
    "speed_first_integral(0.5, [0.3+0j])": (lambda tmp: fc.speed_first_integral(0.5, [0.3 + 0j]),
                                            Refused(F, "falling length")),
    "beta_parameter(2)": (lambda tmp: fc.beta_parameter(2), Refused(F, "f")),
    "beta_parameter(nan)": (lambda tmp: fc.beta_parameter(math.nan), Refused(F, "f")),
    "beta_parameter(1): free fall, a = 1": (lambda tmp: fc.beta_parameter(1), Equals(lambda v: v, lambda: 1.0, 0)),
    "output_falling_lengths(5, 0.0)": (lambda tmp: fc.output_falling_lengths(5, 0.0), Refused(F, "y_min")),
    "output_falling_lengths(5, nan)": (lambda tmp: fc.output_falling_lengths(5, math.nan), Refused(F, "y_min")),
    "output_falling_lengths(2.5, 1e-12)": (lambda tmp: fc.output_falling_lengths(2.5, 1e-12), Refused(F, "n_end")),
    "output_falling_lengths(3, 1e-12)": (lambda tmp: fc.output_falling_lengths(3, 1e-12),
                                         Equals(lambda v: v, lambda: np.array([1e-2, 1e-7, 1e-12]), 1e-14)),
    "fall_time_quadrature(0.5, dps=10**6)": (lambda tmp: fc.fall_time_quadrature(0.5, 10**6), Refused(F, "dps")),
    "history_error(None)": (lambda tmp: fc.history_error(None), Refused(F, "res must")),
    "calkin_march_error(None)": (lambda tmp: fc.calkin_march_error(None), Refused(F, "res must")),
    "free_fall_error(a dict)": (lambda tmp: fc.free_fall_error({"f": 1.0}), Refused(F, "res must")),
    # --- the touchdown line
    "catenary_line(length=nan)": (lambda tmp: td.catenary_line(4, math.nan, 1.0, 3.0), Refused(T, "length")),
    "catenary_line(length=inf)": (lambda tmp: td.catenary_line(4, math.inf, 1.0, 3.0), Refused(T, "length")),
    "catenary_line(fairlead=nan)": (lambda tmp: td.catenary_line(4, 6.0, 1.0, math.nan), Refused(T, "fairlead")),
    "catenary_line(n_links=0)": (lambda tmp: td.catenary_line(0, 6.0, 1.0, 3.0), Refused(T, "n_links")),
    "catenary_line(n_links=2.5)": (lambda tmp: td.catenary_line(2.5, 6.0, 1.0, 3.0), Refused(T, "n_links")),
    "catenary_line(a=5e-324)": (lambda tmp: td.catenary_line(4, 6.0, 1.0, 3.0, 5e-324), Refused(T, "a = ")),
    "catenary_line: the last node at the fairlead": (lambda tmp: td.catenary_line(3, 6.0, 1.5, 3.0),
                                                     Equals(lambda x: x[-1], lambda: np.array([3.0, 1.5]), 1e-14)),
    "lowering_velocity(height=0)": (lambda tmp: td.lowering_velocity(4, 6.0, 0.0, 1.0), Refused(T, "height")),
    "lowering_velocity(height=-1)": (lambda tmp: td.lowering_velocity(4, 6.0, -1.0, 1.0), Refused(T, "height")),
    "lowering_velocity(speed=nan)": (lambda tmp: td.lowering_velocity(4, 6.0, 1.0, math.nan), Refused(T, "speed")),
    "lowering_velocity(length too short)": (lambda tmp: td.lowering_velocity(4, 1.0, 2.0, 1.0), Refused(T, "reach")),
    "lowering_velocity: the fairlead moves straight down": (
        lambda tmp: td.lowering_velocity(4, 6.0, 1.5, 0.7), Equals(lambda v: v[-1], lambda: np.array([0.0, -0.7]),
                                                                   1e-14, 1e-15)),
    "lowering_path(fairlead=nan)": (lambda tmp: td.lowering_path(math.nan, 1.0, 1.0), Refused(T, "fairlead")),
    "vibration_path(fairlead=inf)": (lambda tmp: td.vibration_path(math.inf, 1.0, 0.5, 1.0, 1.0),
                                     Refused(T, "fairlead")),
    # --- contact points
    "contact_angle(h=0)": (lambda tmp: cp.contact_angle(X30, 4, 1, 0.3, 0.0), Refused(C, "h must")),
    "contact_angle(window=nan)": (lambda tmp: cp.contact_angle(X30, 4, 1, math.nan, 0.1), Refused(C, "window")),
    "contact_angle(contact=40)": (lambda tmp: cp.contact_angle(X30, 40, 1, 0.3, 0.1), Refused(C, "contact")),
    "contact_angle(contact=4.0)": (lambda tmp: cp.contact_angle(X30, 4.0, 1, 0.3, 0.1), Refused(C, "contact")),
    "contact_angle(direction=-1.0)": (lambda tmp: cp.contact_angle(X30, 4, -1.0, 0.3, 0.1), Refused(C, "direction")),
    "contact_angle(x of one column)": (lambda tmp: cp.contact_angle(X30[:, 0], 4, 1, 0.3, 0.1), Refused(C, "x must")),
    "contact_angle(x = None)": (lambda tmp: cp.contact_angle(None, 4, 1, 0.3, 0.1), Refused(C, "x must")),
    "contact_angle: a straight side at 30 degrees": (lambda tmp: cp.contact_angle(X30, 4, 1, 0.3, 0.1),
                                                     Equals(lambda v: v, lambda: math.pi / 6, 1e-14)),
    "bend_length(min_angle='x')": (lambda tmp: cp.bend_length(X30, 4, 1, 0.2, 0.1, "x"), Refused(C, "min_angle")),
    "bend_length: a kink reads h/4": (lambda tmp: cp.bend_length(X30, 4, 1, 0.2, 0.1),
                                      Equals(lambda v: v, lambda: 0.025, 1e-12)),
    "airborne_tension(tension = 2.0)": (lambda tmp: cp.airborne_tension(2.0, 4, 1, 0.3, 0.1), Refused(C, "tension")),
    "floor_reaction(interval=5e-324)": (lambda tmp: cp.floor_reaction(IMP, 5e-324, 4, 1, 0.3, 0.1, WEIGHT),
                                        Refused(C, "interval")),
    "floor_reaction(weight scalar)": (lambda tmp: cp.floor_reaction(IMP, 0.01, 4, 1, 0.3, 0.1, 1.0),
                                      Refused(C, "weight")),
    "floor_reaction(weight of another length)": (lambda tmp: cp.floor_reaction(IMP, 0.01, 4, 1, 0.3, 0.1, np.ones(3)),
                                                 Refused(C, "weight")),
    "floor_reaction: impulse less weight over the interval": (
        lambda tmp: cp.floor_reaction(IMP, 0.01, 4, 1, 0.3, 0.1, WEIGHT),
        Equals(lambda v: v, lambda: 4 * (1.0 - 0.01) / 0.01, 1e-12)),
    "material_speed(span=0)": (lambda tmp: cp.material_speed(TIMES, TIMES, span=0), Refused(C, "span")),
    "material_speed(s0 shorter than t)": (lambda tmp: cp.material_speed(TIMES, TIMES[:6]), Refused(C, "t and s0")),
    "material_speed: s0 = 2 t": (lambda tmp: cp.material_speed(TIMES, 2 * TIMES),
                                 Equals(lambda v: v, lambda: np.full(11, 2.0), 1e-12)),
    "airborne_runs('1')": (lambda tmp: cp.airborne_runs("1"), Refused(C, "y must")),
    "finite_mean([1+1j])": (lambda tmp: cp.finite_mean([1 + 1j]), Refused(C, "x must")),
    # --- the paper and its command
    "load_paper(a latin-1 file)": (lambda tmp: paper.load_paper(_bad_tex(tmp)), Refused(PP, "latin1.tex.*UTF-8")),
    "load_paper(3.0)": (lambda tmp: paper.load_paper(3.0), Refused(PP, "path")),
    "extract(bytes)": (lambda tmp: paper.extract(b"\\begin{document}"), Refused(PP, "str")),
    "parse(None)": (lambda tmp: paper.parse(None), Refused(PP, "str")),
    "prose_formulas(bytes)": (lambda tmp: paper.prose_formulas(b"x"), Refused(PP, "str")),
    "is_extract(None)": (lambda tmp: paper.is_extract(None), Refused(PP, "str")),
    "replicate paper-extract MISSING OUT": (lambda tmp: cli.main(["paper-extract", str(tmp / "no.tex"),
                                                                  str(tmp / "o.tex")]), Exits(2, "source.*no.tex")),
    "replicate paper-extract LATIN1 OUT": (lambda tmp: cli.main(["paper-extract", str(_bad_tex(tmp)),
                                                                 str(tmp / "o.tex")]), Exits(2, "source.*UTF-8")),
    "replicate paper-extract SOURCE NO-DIR/OUT": (lambda tmp: cli.main(["paper-extract", str(_good_tex(tmp)),
                                                                        str(tmp / "no" / "o.tex")]), Exits(2, "out")),
}


@pytest.mark.parametrize("probe", list(PROBES))
def test_probe(probe, tmp_path, capsys):
    call, expected = PROBES[probe]
    if isinstance(expected, Refused):
        with pytest.raises(expected.error, match=expected.names):
            call(tmp_path)
    elif isinstance(expected, Exits):
        with pytest.raises(SystemExit) as exc:
            call(tmp_path)
        assert exc.value.code == expected.code
        assert re.search(expected.names, capsys.readouterr().err)
    else:
        got, want = expected.read(call(tmp_path)), expected.reference()
        if isinstance(got, mp.mpf) or isinstance(want, mp.mpf):
            with mp.workdps(80):
                assert abs(mp.mpf(got) - want) <= expected.rel * abs(want), (got, want)
        else:
            got, want = np.asarray(got, float), np.asarray(want, float)
            assert np.all(np.isfinite(got)), got
            assert got.shape == np.broadcast_shapes(got.shape, want.shape)
            np.testing.assert_allclose(got, want, rtol=expected.rel, atol=expected.abs)
