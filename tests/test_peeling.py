"""Appendix C: every claim about the peel laws, their limits and extremes."""

import itertools
import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from replicate.continuum import peeling as pl


@pytest.fixture(scope="module")
def derived():
    return pl.derive()


def test_inertial_peel_force_derived_from_the_energy_jump(derived):
    th, d, mu, Gam = sp.symbols("theta d mu Gamma", positive=True)
    sd = sp.Symbol("sdot", real=True, nonzero=True)
    law = mu * sd**2 + Gam / (d * (1 - sp.cos(th)))
    assert sp.simplify(derived["sigma_plus_inertial"] - law) == 0
    # quasi-static limit: Rivlin-Kendall, Gamma = (F/b)(1 - cos theta) with sigma+ = F/(b d)
    assert sp.simplify(derived["sigma_plus_quasi_static"] * d * (1 - sp.cos(th)) - Gam) == 0


def test_derivation_agrees_with_the_audit(audit):
    assert audit["kendall_comparison_equation"].verdict == "holds"
    assert audit["prose:peel_force_with_inertia"].verdict == "holds"


def test_numeric_law_matches_the_symbolic_one(derived):
    th, d, mu, Gam = sp.symbols("theta d mu Gamma", positive=True)
    sd = sp.Symbol("sdot", real=True, nonzero=True)
    f = sp.lambdify((th, d, mu, Gam, sd), derived["sigma_plus_inertial"] * d / Gam)
    for theta, m in [(0.3, 0.0), (1.0, 2.0), (3.0, 10.0)]:
        # m = rho_A V^2/Gamma with rho_A = mu d: choose d = 1, Gamma = 1, mu = m, sdot = 1
        assert pl.inertial_force(theta, m) == pytest.approx(f(theta, 1.0, m, 1.0, 1.0), rel=1e-14)


def test_kendall_tends_to_rivlin(derived):
    assert derived["kendall_inextensible_limit"] == 1 / sp.Symbol("a", positive=True)
    th = np.linspace(0.5, np.pi, 50)  # the gap is ~1/(2 lambda a^2) once lambda a^2 >> 1
    gaps = [np.max(pl.rivlin_force(th) / pl.kendall_force(th, lam) - 1) for lam in (1e4, 1e6, 1e8, 1e10)]
    assert all(g2 < g1 / 50 for g1, g2 in itertools.pairwise(gaps))
    assert np.allclose(
        pl.kendall_gap(th, 1e8), pl.rivlin_force(th) / pl.kendall_force(th, 1e8) - 1, rtol=1e-6
    )
    # the gap approaches 1/(2 lambda a^2), down to small angles
    th = np.linspace(1e-2, np.pi, 50)  # lambda a^2 >= 2.5e3 here
    a = pl.one_minus_cos(th)
    assert np.allclose(pl.kendall_gap(th, 1e12) * 2e12 * a**2, 1.0, rtol=1e-3)


@pytest.mark.parametrize(
    ("theta", "lam"),
    [(1e-8, 1e12), (1e-8, math.inf), (math.pi, 1e12), (1e-8, 1.0), (0.0, 1e12), (2.0, 1e12), (1e-6, 1e3),
     (0.5, 1e50), (0.5, 1e60), (1.0, 1e300), (1e-20, 1e80)],
)
def test_extremes_against_50_digit_mpmath(theta, lam):
    ref = pl.kendall_force_mp(theta, lam, dps=50)
    assert abs(float(pl.kendall_force(theta, lam)) - ref) / ref < 1e-12


def test_gap_at_extremes_against_mpmath():
    for theta, lam in [(1e-8, 1e12), (1.0, 1e12)]:
        with mp.workdps(50):
            ref = pl.kendall_force_mp(theta, math.inf) / pl.kendall_force_mp(theta, lam) - 1
        assert abs(float(pl.kendall_gap(theta, lam)) - ref) / ref < 1e-12


def test_zero_angle():
    # inextensible: the force diverges like 2 Gamma/theta^2 and theta = 0 is refused
    for th in (1e-3, 1e-6, 1e-8):
        assert th**2 * pl.rivlin_force(th) == pytest.approx(2.0, rel=1e-6 if th == 1e-3 else 1e-11)
    with pytest.raises(pl.InadmissiblePeel, match="zero angle"):
        pl.rivlin_force(0.0)
    # an elastic tape peels at zero angle with F/b = sqrt(2 E d Gamma)
    assert pl.kendall_force(0.0, 50.0) == pytest.approx(10.0, rel=1e-15)


def test_peeling_straight_back():
    assert pl.rivlin_force(math.pi) == 0.5
    assert pl.rivlin_angle(0.5) == pytest.approx(math.pi, rel=1e-15)
    with pytest.raises(pl.InadmissiblePeel, match="Gamma/2"):
        pl.rivlin_angle(0.4)


def test_angle_vanishes_with_the_adhesion_energy():
    phis = np.array([1e2, 1e6, 1e12])  # F/(b Gamma) with Gamma -> 0 at fixed pull
    th = pl.rivlin_angle(phis)
    assert np.all(np.diff(th) < 0)
    assert np.allclose(th, np.sqrt(2 / phis), rtol=1e-2 / phis**0.5 * 10 + 1e-12)


def test_wave_speed_limit():
    th = 1.0
    a = pl.one_minus_cos(th)
    assert pl.adhesion_at_given_pull(th, 0.0) == pytest.approx(a)
    assert pl.adhesion_at_given_pull(th, 0.999) == pytest.approx(a * (1 - 0.999**2))
    for beta in (1.0, 1.2):
        with pytest.raises(pl.InadmissiblePeel, match="wave speed"):
            pl.adhesion_at_given_pull(th, beta)
    # at given Gamma the speed ratio beta^2 = m/(m + 1/a) never reaches 1
    m = np.array([0.0, 1.0, 1e6])
    beta2 = m / pl.inertial_force(th, m)
    assert np.all(beta2 < 1)


@pytest.mark.parametrize(
    "bad",
    [
        lambda: pl.rivlin_force(-0.1),
        lambda: pl.rivlin_force(4.0),
        lambda: pl.kendall_force(1.0, -1.0),
        lambda: pl.inertial_force(1.0, -1.0),
        lambda: pl.kendall_force(float("nan"), 1.0),
    ],
)
def test_bad_input_is_refused(bad):
    with pytest.raises(pl.InadmissiblePeel):
        bad()


def test_the_controls_textbook_root_loses_what_the_stable_root_keeps():
    """The peeling claim's control: the textbook root at the extremes misses mpmath far beyond the
    claim's tolerance (cancellation at large lambda a^2, 1 - cos theta = 0 at tiny theta)."""
    from replicate.tasks.peeling import textbook_root

    ref = float(pl.kendall_force_mp(math.pi, 1e12, 40))
    assert abs(textbook_root(math.pi, 1e12) / ref - 1) > 1e-8
    assert abs(float(pl.kendall_force(math.pi, 1e12)) / ref - 1) < 1e-14
    assert math.isinf(textbook_root(1e-8, math.inf))
    assert textbook_root(1.0, 10.0) == pytest.approx(float(pl.kendall_force(1.0, 10.0)), rel=1e-12)
