"""The discrete folded chain: its start, the continuum it is compared with, and one short fall."""

import numpy as np
import pytest

from replicate.chain_scenes import folded_discrete as fd
from replicate.continuum import folded_chain as fc


@pytest.mark.parametrize(("n", "gap"), [(50, 0.01), (400, 0.01), (200, 0.002)])
def test_the_folded_start_has_every_link_at_its_rest_length(n, gap):
    x = fd.folded_positions(n, gap)
    lengths = np.hypot(*np.diff(x, axis=0).T) * n
    assert np.allclose(lengths, 1.0, atol=1e-12)
    assert x[0].tolist() == [0.0, 0.0]
    assert x[-1, 0] == pytest.approx(gap)  # the free arm runs up at the gap
    assert abs(x[-1, 1]) < 2.0 / n  # level with the pinned end, to within what the fold's chords save


def test_the_continuum_family_and_its_inverse():
    lo, hi = fd.continuum_t09_over_freefall(0.0), fd.continuum_t09_over_freefall(1.0)
    assert hi == pytest.approx(1.0, rel=1e-12)  # f = 1 is free fall
    # f = 0 from the closed form at the falling length 0.05 l, independently of the module
    t = fc.elapsed_time_quadrature(0.0, np.array([0.05]))[0]
    assert lo == pytest.approx(t / np.sqrt(1.8), rel=1e-12)
    for f in (0.0, 0.3, 1.0):
        assert fd.effective_f(fd.continuum_t09_over_freefall(f)) == pytest.approx(f, abs=1e-9)
    assert fd.effective_f(lo * 0.99) is None
    assert fd.effective_f(1.01) is None


def test_a_short_conservative_fall():
    r = fd.fall(50, 0.01, 4e-4, "rattle")
    assert r.t09_over_freefall is not None
    assert 0.0 < r.f_effective < 1.0
    assert abs(r.energy_lost_at_09) < 1e-4  # RATTLE conserves energy
    assert r.length_error < 1e-12
    assert r.f_effective_note is None


def test_a_wide_fold_falls_faster_than_f0_and_has_no_effective_f():
    # at gap 0.16 L the chain falls faster than the f = 0 continuum (by 8.0e-3 as N -> infinity)
    r = fd.fall(100, 0.16, 4e-4, "rattle")
    lo = fd.continuum_t09_over_freefall(0.0)
    assert r.t09_over_freefall == pytest.approx(lo - 7.6e-3, abs=3e-4)
    assert r.f_effective is None
    assert r.f_effective_note.startswith(f"faster than f = 0 by {lo - r.t09_over_freefall:.3g}")


def test_a_run_that_stops_after_the_measurement_says_so():
    # RATTLE at N = 400, dt = 8e-4 fails as the free end whips, after the tip has fallen 0.9 L:
    # t(0.9 L) stands, the run is not complete, and the message says why
    r = fd.fall(400, 0.01, 8e-4, "rattle", max_halvings=0)
    assert r.success
    assert r.t09_over_freefall == pytest.approx(0.8779, abs=2e-4)
    assert not r.completed
    assert r.message.startswith("t(0.9 L) measured; the run stopped later: step")


@pytest.mark.parametrize(
    ("kw", "name"),
    [({"n_links": 1}, "n_links"), ({"gap": 0.0}, "gap"), ({"gap": 0.7}, "gap"), ({"dt": -1.0}, "dt"),
     ({"scheme": "euler"}, "scheme")],
)
def test_bad_input(kw, name):
    args = {"n_links": 20, "gap": 0.01, "dt": 1e-3, "scheme": "moreau", **kw}
    with pytest.raises(fd.FoldedDiscreteError, match=name):
        fd.fall(**args)


def test_the_continuum_support_force_at_f1_is_free_fall():
    """f = 1: the falling arm is in free fall and the support carries mu g (L + 3 x)/2 at tip drop x."""
    drops = np.array(fd.SUPPORT_DROPS)
    assert fd.continuum_support(1.0, drops) == pytest.approx((1.0 + 3.0 * drops) / 2.0, rel=1e-12)


def test_the_discrete_support_force_tends_to_the_energy_conserving_continuum():
    coarse, fine = (fd.fall(n, 0.01, 1e-4, "rattle") for n in (100, 200))
    assert fine.support_rel_diff_f0 < 0.03  # 1.9 % measured at N = 200 (18 % at N = 100)
    assert fine.support_rel_diff_f0 < coarse.support_rel_diff_f0 / 4
    assert fine.frames["x"].shape[1] <= fd.FRAME_NODES + 1


def test_the_cheapest_release_within_each_tolerance():
    from replicate.tasks.folded_discrete import cheapest_within

    ref = 0.88
    rows = [{"scheme": "rattle", "N": n, "gap": 0.01, "dt": 1e-4, "success": True, "wall_time_s": w,
             "t09_over_freefall": ref * (1 + e)} for n, w, e in ((50, 0.1, 0.05), (100, 0.3, 0.004), (400, 2.0, -5e-4))]
    rows.append({**rows[0], "N": 800, "wall_time_s": 0.01, "success": False, "t09_over_freefall": None})
    out = cheapest_within(rows, ref, (1e-1, 1e-2, 1e-3, 1e-4))
    assert [r["N"] for r in out] == [50, 100, 400, None]
    assert out[1]["error"] == pytest.approx(0.004)
    assert out[3]["scheme"] is None
