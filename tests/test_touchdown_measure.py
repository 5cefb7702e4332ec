"""touchdown.measure reads all records at once: against the scalar contact_points functions,
record by record, on a run and on records whose windows reach the chain's end."""

import numpy as np
import pytest

from replicate.chain import ChainModel, simulate
from replicate.chain_scenes import contact_points as cp
from replicate.chain_scenes import lowering_threshold as lt
from replicate.chain_scenes import touchdown

KEYS = ("touchdown_x", "touchdown_s", "jump", "bend", "curvature", "force", "sigma")


def _one_at_a_time(m, t, x, tension, impulse, window):
    h, weight, interval = m.h, m.mass * m.gravity, float(t[1] - t[0])
    out = {k: np.full(len(t), np.nan) for k in KEYS}
    for k in range(len(t)):
        air = np.nonzero(x[k, :, 1] > 1e-9)[0]
        if air.size == 0 or air[0] == 0:
            continue
        node = int(air[0]) - 1
        out["touchdown_x"][k], out["touchdown_s"][k] = x[k, node, 0], node * h
        out["jump"][k] = cp.contact_angle(x[k], node, 1, window, h)
        out["bend"][k] = cp.bend_length_or_nan(x[k], node, 1, window, h)
        out["curvature"][k] = cp.contact_curvature(x[k], node, 1, window, h)
        out["force"][k] = cp.floor_reaction(impulse[k], interval, node, 1, window, h, weight)
        out["sigma"][k] = cp.airborne_tension(tension[k], node, 1, window, h)
    return out


def _same(a, b):
    for k in KEYS:
        assert np.array_equal(np.isnan(a[k]), np.isnan(b[k])), k
        assert np.allclose(a[k], b[k], rtol=0.0, atol=1e-12, equal_nan=True), k


@pytest.mark.parametrize(("speed", "window"), [(0.5, 0.05), (1.0, 0.1)])
def test_measure_matches_the_scalar_readings_on_a_run(speed, window):
    n = 180
    path = lt.ramped_path(2.0, 3.0, speed, 1.0)
    m = ChainModel(n, length=4.5, gravity=1.0).with_floor(0.0).with_drive(path, end=-1).with_load((-1.0, 0.0), end=0)
    x0 = touchdown.catenary_line(n, 4.5, 3.0, 2.0)
    r = simulate(m, m.state(x0, 0 * x0), 2.0, 2e-3, record_every=5)
    got = touchdown.measure(m, r.t, r.x, r.tension, r.contact_impulse, window)
    _same(got, _one_at_a_time(m, r.t, r.x, r.tension, r.contact_impulse, window))
    assert np.isfinite(got["jump"]).all()


def test_measure_falls_back_where_the_window_reaches_the_end():
    n = 90
    m = ChainModel(n, length=4.5, gravity=1.0)
    rng = np.random.default_rng(0)
    near_end = np.column_stack([np.linspace(0.0, 4.5, n + 1), np.r_[np.zeros(n - 1), 0.01, 0.03]])
    flat = near_end.copy()
    flat[:, 1] = 0.0
    x = np.stack([touchdown.catenary_line(n, 4.5, 3.0, 2.0), near_end, flat] * 3)  # material_speed needs 7
    tension, impulse = rng.random((9, n)), rng.random((9, n + 1))
    t = 0.01 * np.arange(9)
    got = touchdown.measure(m, t, x, tension, impulse, 0.2)
    _same(got, _one_at_a_time(m, t, x, tension, impulse, 0.2))
    assert np.isnan(got["bend"][1])  # no link beyond the window: no bend to read
    assert np.isnan(got["jump"][2])  # no touchdown: every node on the floor
