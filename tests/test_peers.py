"""MuJoCo on the folded chain: the same start, and the same fall as this engine's RATTLE."""

import pytest

from replicate.chain_scenes import peers

mujoco = pytest.importorskip("mujoco")


def test_mujoco_and_this_engine_fall_alike():
    theirs = peers.mujoco_fall(20, 2e-4, "RK4")
    ours = peers.engine_fall(20, 2e-4, "rattle")
    assert theirs["success"]
    assert ours["success"]
    # two engines in different coordinates: the same chain falls 0.9 L in the same time
    assert theirs["t09_over_freefall"] == pytest.approx(ours["t09_over_freefall"], rel=1e-5)
    assert abs(theirs["energy_drift"]) < 1e-6  # RK4 at this step conserves energy


def test_a_first_order_step_is_visibly_worse():
    euler = peers.mujoco_fall(50, 4e-4, "Euler")
    rk4 = peers.mujoco_fall(50, 4e-4, "RK4")
    assert abs(euler["t09_over_freefall"] - rk4["t09_over_freefall"]) > 1e-3
    assert abs(euler["energy_drift"]) > 1e-2


@pytest.mark.parametrize(("kw", "name"), [({"n_links": 1}, "n_links"), ({"dt": 0.0}, "dt"),
                                          ({"integrator": "leapfrog"}, "integrator")])
def test_bad_input(kw, name):
    with pytest.raises(peers.PeerError, match=name):
        peers.mujoco_fall(**{"n_links": 10, "dt": 1e-3, "integrator": "RK4", **kw})


def test_the_benchmark_gives_the_same_table_one_run_per_core(tmp_path):
    from replicate.infra.provenance import read_csv
    from replicate.tasks.peers import benchmark

    params = {"n_values": [20], "gap": 0.01, "dt_values": [8e-4, 4e-4], "integrators": ["RK4"],
              "schemes": ["rattle", "moreau"]}
    tables = []
    for processes in (1, 2):
        out = tmp_path / f"p{processes}"
        data = benchmark({**params, "processes": processes}, out.with_suffix(".csv"), out.with_suffix(".json"))
        cols, _, _ = read_csv(out.with_suffix(".csv"))
        tables.append({(e, s, d): (t, r) for e, s, d, t, r in zip(cols["engine"], cols["scheme"], cols["dt"],
                                                                   cols["t09_over_freefall"], cols["rel_error"],
                                                                   strict=True)})
        assert data["cheapest"]["replicate_N20"]["scheme"] == "rattle"
        rss = data["rss_mb"]  # the job's memory: this process, and its MuJoCo workers at 2 processes
        assert rss["workers"] == (processes if processes > 1 else 0)
        assert data["peak_rss_mb"] >= rss["main_mb"] >= rss["main_before_workers_mb"] > 0
        if processes > 1:
            assert data["peak_rss_mb"] >= rss["main_before_workers_mb"] + 2 * rss["worker_max_mb"] > rss["main_mb"]
    assert tables[0] == tables[1]  # each run lands in its own row, whichever process ran it
    assert len({t for t, _ in tables[0].values()}) == len(tables[0])  # and no two runs alike
